#pragma once
// Child processes for crash tests: start a program (or a function in a forked copy of this test),
// kill it with SIGKILL, and learn how it ended.
#include <fcntl.h>
#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <string>
#include <vector>

namespace tactus::test {

class ChildProcess {
 public:
  // Runs `argv[0]` with `argv`; stdout and stderr go to `log_path` (appended).
  static ChildProcess exec(const std::vector<std::string>& argv, const std::string& log_path) {
    ChildProcess c;
    c.pid_ = ::fork();
    if (c.pid_ == 0) {
      const int fd = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
      if (fd >= 0) {
        ::dup2(fd, 1);
        ::dup2(fd, 2);
      }
      std::vector<char*> args;
      for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    return c;
  }

  // Runs `body` in a forked copy of this process; the child ends with _exit(body()).
  template <class F>
  static ChildProcess fork(F&& body) {
    ChildProcess c;
    c.pid_ = ::fork();
    if (c.pid_ == 0) ::_exit(body());
    return c;
  }

  ChildProcess(ChildProcess&& o) noexcept : pid_(o.pid_), status_(o.status_) { o.pid_ = -1; }
  ChildProcess& operator=(ChildProcess&&) = delete;
  ~ChildProcess() {
    if (pid_ > 0 && !waited_) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }

  [[nodiscard]] bool started() const { return pid_ > 0; }
  [[nodiscard]] pid_t pid() const { return pid_; }

  // True while the child runs (does not reap it).
  [[nodiscard]] bool running() {
    if (waited_) return false;
    int st = 0;
    const pid_t r = ::waitpid(pid_, &st, WNOHANG);
    if (r == pid_) {
      waited_ = true;
      status_ = st;
      return false;
    }
    return true;
  }

  void kill_now() {
    if (!waited_) ::kill(pid_, SIGKILL);
  }

  int wait() {
    if (!waited_) {
      while (::waitpid(pid_, &status_, 0) < 0 && errno == EINTR) {
      }
      waited_ = true;
    }
    return status_;
  }

  [[nodiscard]] bool killed_by_sigkill() { return WIFSIGNALED(wait()) && WTERMSIG(status_) == SIGKILL; }
  [[nodiscard]] int exit_code() { return WIFEXITED(wait()) ? WEXITSTATUS(status_) : -1; }

 private:
  ChildProcess() = default;
  pid_t pid_ = -1;
  int status_ = 0;
  bool waited_ = false;
};

}  // namespace tactus::test
