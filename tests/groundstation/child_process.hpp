// Runs a program for a test: stdout through a pipe read line by line with a
// deadline (poll(), no sleeps), stderr to a file, and a bounded wait for the
// exit. The destructor kills what is still running, so a failed test leaves
// no process behind.
#pragma once

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace autochroma::groundstation::testing {

class ChildProcess {
 public:
  // With `pipe_stdin`, writeLine() feeds the child's standard input.
  ChildProcess(const std::vector<std::string>& argv, const std::string& stderr_path,
               bool pipe_stdin = false) {
    int fds[2];
    if (::pipe(fds) != 0) return;
    int in[2] = {-1, -1};
    if (pipe_stdin && ::pipe(in) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      if (pipe_stdin) {
        ::dup2(in[0], STDIN_FILENO);
        ::close(in[0]);
        ::close(in[1]);
      }
      ::dup2(fds[1], STDOUT_FILENO);
      const int err = ::open(stderr_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (err >= 0) ::dup2(err, STDERR_FILENO);
      ::close(fds[0]);
      ::close(fds[1]);
      std::vector<char*> args;
      for (const std::string& a : argv)
        args.push_back(const_cast<char*>(a.c_str()));
      args.push_back(nullptr);
      ::execv(args[0], args.data());
      ::_exit(127);
    }
    ::close(fds[1]);
    out_fd_ = fds[0];
    if (pipe_stdin) {
      ::close(in[0]);
      in_fd_ = in[1];
    }
  }
  ChildProcess(const ChildProcess&) = delete;
  ChildProcess& operator=(const ChildProcess&) = delete;
  ~ChildProcess() {
    if (pid_ > 0 && !exit_code_) {
      ::kill(pid_, SIGKILL);
      ::waitpid(pid_, nullptr, 0);
    }
    if (out_fd_ >= 0) ::close(out_fd_);
    if (in_fd_ >= 0) ::close(in_fd_);
  }

  bool started() const { return pid_ > 0; }
  // Stdout has ended (the child closed it or exited).
  bool atEof() const { return eof_ && buffer_.find('\n') == std::string::npos; }

  // A line to the child's standard input (pipe_stdin); false if it would not take it.
  bool writeLine(const std::string& line) {
    if (in_fd_ < 0) return false;
    const std::string text = line + "\n";
    return ::write(in_fd_, text.data(), text.size()) == static_cast<ssize_t>(text.size());
  }

  // The next line of stdout, or nullopt at end of file or after `timeout_s`.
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
      char chunk[65536];
      const ssize_t n = ::read(out_fd_, chunk, sizeof chunk);
      if (n <= 0) {
        eof_ = true;
        return std::nullopt;
      }
      buffer_.append(chunk, static_cast<size_t>(n));
    }
  }

  // Every remaining line until end of file or the deadline.
  std::vector<std::string> readAll(double timeout_s) {
    std::vector<std::string> lines;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < deadline) {
      const double left =
          std::chrono::duration<double>(deadline - std::chrono::steady_clock::now()).count();
      auto line = readLine(left);
      if (!line) break;
      lines.push_back(*line);
    }
    return lines;
  }

  // The exit status, or nullopt if still running after `timeout_s`.
  std::optional<int> wait(double timeout_s) {
    if (exit_code_) return exit_code_;
    const auto deadline =
        std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (true) {
      int status = 0;
      const pid_t r = ::waitpid(pid_, &status, WNOHANG);
      if (r == pid_) {
        exit_code_ = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
        return exit_code_;
      }
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
      // Child exit has no descriptor to poll here; a short bounded poll on
      // nothing paces the check without sleeping past the deadline.
      ::poll(nullptr, 0, 10);
    }
  }

 private:
  pid_t pid_ = -1;
  int out_fd_ = -1;
  int in_fd_ = -1;
  bool eof_ = false;
  std::string buffer_;
  std::optional<int> exit_code_;
};

}  // namespace autochroma::groundstation::testing
