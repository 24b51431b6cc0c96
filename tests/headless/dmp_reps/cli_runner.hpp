#pragma once
// Runs the tactus-headless binary in a scratch directory and captures exit status, stdout, stderr.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace tactus::test {

struct CliResult {
  int status = -1;
  std::string out;
  std::string err;
};

class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("tactus_dmp_reps_" + std::to_string(::getpid()) + "_" + info->test_suite_name() + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }
  void write(const std::string& name, const std::string& text) const { std::ofstream(path_ / name) << text; }
  [[nodiscard]] std::string read(const std::string& name) const {
    std::ifstream in(path_ / name);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  [[nodiscard]] bool exists(const std::string& name) const { return std::filesystem::exists(path_ / name); }
  // Files in the directory (to check that a failed save left nothing behind).
  [[nodiscard]] int count_files() const {
    int n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path_)) ++n;
    return n;
  }

  // Runs `tactus-headless ARGS` with the working directory set to the scratch directory.
  [[nodiscard]] CliResult run(const std::string& args) const {
    const std::string out = file(".stdout"), err = file(".stderr");
    const std::string cmd = "cd '" + path_.string() + "' && '" + std::string(TACTUS_HEADLESS_BIN) + "' " + args +
                            " > '" + out + "' 2> '" + err + "'";
    const int raw = std::system(cmd.c_str());
    CliResult r;
    r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
    r.out = read(".stdout");
    r.err = read(".stderr");
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace tactus::test
