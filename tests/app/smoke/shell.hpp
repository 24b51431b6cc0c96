// What the studio's smoke tests share: the checkout's folder, running a shell command, and
// whether a program is installed (Xvfb, the screenshot tools).
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace tactus::smoke {

inline const std::filesystem::path kSource =
    std::filesystem::path(TACTUS_TEST_DATA_DIR).parent_path().parent_path();  // tests/data -> repo

// The command's exit status, or -1 when it did not exit (a signal).
inline int shell(const std::string& cmd) {
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}

inline bool have(const char* program) { return shell(std::string("command -v ") + program + " > /dev/null 2>&1") == 0; }

}  // namespace tactus::smoke
