// An OpenSSH server for one flash test, on 127.0.0.1 and a free port, with
// a host key and a user key made for it, its own sshd_config and nothing of
// the machine's: no PAM, keys only, the authorized key in the test's
// directory. Every command a session runs goes through a wrapper that puts
// the test's shims first on PATH (whatever the login shell's rc files do),
// so the "robot" reached over ssh is the test's root. The client side gets
// an ssh_config that trusts only this host key. Stopped by the destructor.
#pragma once

#include <sys/types.h>

#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>

namespace autochroma::flash_test {

class TestSshd {
 public:
  // "" when this machine can run one, else why not (for GTEST_SKIP).
  static std::string unavailableReason();

  // Keys and configuration in `dir`; sessions get `shim_dir` first on PATH.
  TestSshd(const std::filesystem::path& dir, const std::filesystem::path& shim_dir);
  ~TestSshd();
  TestSshd(const TestSshd&) = delete;
  TestSshd& operator=(const TestSshd&) = delete;

  // Starts sshd and waits until it listens; false with error() set if not.
  bool start();
  void stop();
  const std::string& error() const { return error_; }

  int port() const { return port_; }
  std::filesystem::path identity() const { return dir_ / "user_ed25519"; }
  std::filesystem::path clientConfig() const { return dir_ / "ssh_config"; }
  // sshd's own log (-e), for a failure's message.
  std::string log() const;

 private:
  bool makeKeys();
  void writeConfig();
  bool spawn();
  // Reads sshd's log as it comes, so that a full pipe never blocks it.
  void drain(int fd);

  std::filesystem::path dir_;
  std::filesystem::path shim_dir_;
  int port_ = 0;
  pid_t pid_ = -1;
  std::thread reader_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;
  std::string log_;
  bool log_closed_ = false;
  std::string error_;
};

}  // namespace autochroma::flash_test
