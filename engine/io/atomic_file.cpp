#include "engine/io/atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "algorithms/common/error.hpp"

namespace tactus::io {

namespace {
std::string errno_text() { return std::strerror(errno); }
}  // namespace

bool injected_write_failure(const std::filesystem::path& path) {
  const char* name = std::getenv("TACTUS_FAIL_WRITE");
  return name != nullptr && *name != '\0' && path.filename().string().find(name) != std::string::npos;
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  const std::filesystem::path dir = path.has_parent_path() ? path.parent_path() : ".";
  if (!std::filesystem::is_directory(dir)) {
    throw InputError("cannot write '" + path.string() + "': directory '" + dir.string() +
                     "' does not exist");
  }
  // A save replaces a regular file (or creates one). Renaming over anything else would replace a
  // device, pipe or socket by a file (as root, `--out /dev/null` would destroy /dev/null).
  std::error_code ec;
  const auto st = std::filesystem::status(path, ec);
  if (std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw InputError("cannot write '" + path.string() + "': it exists and is not a regular file (" +
                     (std::filesystem::is_directory(st) ? "a directory" : "a device, pipe or socket") +
                     "); saves replace regular files only");
  }
  std::string tmpl = (dir / ("." + path.filename().string() + ".tmp.XXXXXX")).string();
  const int fd = ::mkstemp(tmpl.data());
  if (fd < 0) throw InputError("cannot write '" + path.string() + "': " + errno_text());
  const char* p = content.data();
  std::size_t left = content.size();
  while (left > 0) {
    const ssize_t n = injected_write_failure(path) ? (errno = ENOSPC, -1) : ::write(fd, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      const std::string why = errno_text();
      ::close(fd);
      ::unlink(tmpl.c_str());
      throw InputError("cannot write '" + path.string() + "': " + why);
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
  ::fchmod(fd, 0644);
  if (::fsync(fd) != 0 || ::close(fd) != 0) {
    const std::string why = errno_text();
    ::unlink(tmpl.c_str());
    throw InputError("cannot write '" + path.string() + "': " + why);
  }
  if (::rename(tmpl.c_str(), path.c_str()) != 0) {
    const std::string why = errno_text();
    ::unlink(tmpl.c_str());
    throw InputError("cannot write '" + path.string() + "': " + why);
  }
}

std::string read_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) {
    throw InputError("cannot read '" + path.string() + "': no such file");
  }
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError("cannot read '" + path.string() + "': it is a directory, expected a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError("cannot read '" + path.string() + "': " + errno_text());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace tactus::io
