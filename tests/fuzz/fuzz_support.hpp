#pragma once
// What every fuzz target of a loader checks (tests/fuzz/README in docs/hardening.md):
//   - the loader either accepts the input or rejects it with tactus::InputError whose message names
//     the input (the file name given to the loader, usually with a line or field);
//   - nothing else escapes: another exception type (std::out_of_range from nlohmann, bad_alloc,
//     invalid_argument without the file name) is a finding, and so is a crash, a hang or a sanitizer
//     report (libFuzzer and the sanitizers catch those).
// A finding aborts with "fuzz finding: ..." on stderr, so libFuzzer saves the input as a crash.
#include <cxxabi.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <memory>
#include <string>
#include <string_view>
#include <typeinfo>

#include "algorithms/common/error.hpp"

namespace tactus::fuzz {

inline std::string text_of(const std::uint8_t* data, std::size_t size) {
  return std::string(reinterpret_cast<const char*>(data), size);
}

[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::fflush(stderr);
  std::abort();
}

// An invariant of an accepted input (say, a round trip); a violation is a finding.
inline void check(bool ok, const std::string& what) {
  if (!ok) finding("invariant violated: " + what);
}

inline std::string type_name(const std::exception& e) {
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> n(abi::__cxa_demangle(typeid(e).name(), nullptr, nullptr, &status), std::free);
  return status == 0 && n ? std::string(n.get()) : std::string(typeid(e).name());
}

// Runs `load` (which calls the loader with `source` as the file name). Returns true if the input was
// accepted, false if it was rejected properly; aborts on anything else.
template <class F>
bool expect_clean(const std::string& source, F&& load) {
  try {
    load();
    return true;
  } catch (const InputError& e) {
    if (std::string_view(e.what()).find(source) == std::string_view::npos) {
      finding("InputError whose message does not name the input '" + source + "': " + e.what());
    }
    return false;
  } catch (const std::exception& e) {
    finding("the loader threw " + type_name(e) + " instead of tactus::InputError: " + e.what());
  }
}

// A step that must succeed on an accepted input (writing it back, reading that again): an
// InputError there is a finding too.
template <class F>
auto must_accept(const std::string& what, F&& step) {
  try {
    return step();
  } catch (const InputError& e) {
    finding(what + " failed on an accepted input: " + e.what());
  }
}

// For loaders that take a path: the input is written to a file of this process first
// ($TMPDIR/tactus-fuzz-PID/input.EXT), which is removed when the program ends.
class InputFile {
 public:
  explicit InputFile(const std::string& extension) {
    dir_ = std::filesystem::temp_directory_path() / ("tactus-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    path_ = dir_ / ("input" + extension);
  }
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }
  InputFile(const InputFile&) = delete;
  InputFile& operator=(const InputFile&) = delete;

  const std::filesystem::path& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) finding("cannot write the fuzz input file " + path_.string());
    return path_;
  }
  [[nodiscard]] const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path dir_;
  std::filesystem::path path_;
};

}  // namespace tactus::fuzz
