// A child process for the kill test: stdout read line by line through a
// pipe (poll() with a deadline, no sleeps), stderr to a file, one extra
// environment variable, and the means to stop it (SIGSTOP) and kill it
// (SIGKILL) at a moment the test chooses. The destructor kills what is left.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace autochroma::testing {

class KillableChild {
 public:
  // `env` is NAME=VALUE, or empty for none.
  KillableChild(const std::vector<std::string>& argv, const std::string& env,
                const std::string& stderr_path) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fds[1], STDOUT_FILENO);
      const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (err >= 0) ::dup2(err, STDERR_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      if (!env.empty()) ::putenv(const_cast<char*>(env.c_str()));
      std::vector<char*> args;
      for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_fd_ = fds[0];
  }
  KillableChild(const KillableChild&) = delete;
  KillableChild& operator=(const KillableChild&) = delete;
  ~KillableChild() {
    if (pid_ > 0 && !status_) killAndWait();
    if (out_fd_ >= 0) ::close(out_fd_);
  }

  bool started() const { return pid_ > 0; }

  // The next line of stdout; nothing at end of file or after `timeout_s`.
  std::optional<std::string> readLine(double timeout_s) {
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      const size_t nl = buffer_.find('\n');
      if (nl != std::string::npos) {
        std::string line = buffer_.substr(0, nl);
        buffer_.erase(0, nl + 1);
        return line;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
                            deadline - std::chrono::steady_clock::now())
                            .count();
      if (left <= 0) return std::nullopt;
      pollfd p{out_fd_, POLLIN, 0};
      if (::poll(&p, 1, static_cast<int>(left)) <= 0) continue;
      char chunk[4096];
      const ssize_t n = ::read(out_fd_, chunk, sizeof chunk);
      if (n <= 0) return std::nullopt;
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }

  // Freezes the child where it is, so that what it has written can be read
  // whole before it is killed.
  void stop() { ::kill(pid_, SIGSTOP); }

  // SIGKILL and the exit status (128 + signal, or the exit code if it had
  // exited already).
  int killAndWait() {
    if (status_) return *status_;
    ::kill(pid_, SIGKILL);
    return waitForExit();
  }

  // Blocks until the child ends (after its stdout reached end of file).
  int waitForExit() {
    if (status_) return *status_;
    int status = 0;
    pid_t r = -1;
    do {
      r = ::waitpid(pid_, &status, 0);
    } while (r < 0 && errno == EINTR);
    if (r < 0) return *(status_ = -1);
    status_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    return *status_;
  }

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  std::string buffer_;
  std::optional<int> status_;
};

}  // namespace autochroma::testing
