#include "test_sshd.hpp"

#include <fcntl.h>
#include <netinet/in.h>
#include <pwd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <fstream>
#include <sstream>

#include "run_command.hpp"
#include "test_support.hpp"

namespace autochroma::flash_test {
namespace fs = std::filesystem;
using namespace std::chrono_literals;

namespace {

constexpr const char* kSshd = "/usr/sbin/sshd";
constexpr const char* kKeygen = "/usr/bin/ssh-keygen";

std::string userName() {
  const passwd* pw = ::getpwuid(::geteuid());
  return pw != nullptr ? pw->pw_name : "root";
}

}  // namespace

std::string TestSshd::unavailableReason() {
  for (const char* tool : {kSshd, kKeygen, "/usr/bin/ssh"}) {
    if (::access(tool, X_OK) != 0) {
      return std::string(tool) + " is missing (apt-get install openssh-server openssh-client)";
    }
  }
  // As root, sshd insists on its privilege separation directory, which the
  // ssh service's unit would make (RuntimeDirectory=sshd).
  if (::geteuid() == 0 && !fs::exists("/run/sshd")) {
    std::error_code ec;
    fs::create_directory("/run/sshd", ec);
    if (ec) return "cannot create /run/sshd for sshd: " + ec.message();
    ::chmod("/run/sshd", 0755);
  }
  return "";
}

TestSshd::TestSshd(const fs::path& dir, const fs::path& shim_dir) : dir_(dir), shim_dir_(shim_dir) {
  fs::create_directories(dir_);
}

TestSshd::~TestSshd() {
  stop();
}

bool TestSshd::makeKeys() {
  for (const char* key : {"host_ed25519", "user_ed25519"}) {
    const CommandResult r = runCommand(
        {kKeygen, "-q", "-t", "ed25519", "-N", "", "-C", key, "-f", (dir_ / key).string()});
    if (r.exit_code != 0) {
      error_ = "ssh-keygen " + std::string(key) + ": " + r.output;
      return false;
    }
  }
  fs::copy_file(dir_ / "user_ed25519.pub", dir_ / "authorized_keys",
                fs::copy_options::overwrite_existing);
  return true;
}

void TestSshd::writeConfig() {
  // Not SetEnv: the login shell's rc files run after it and may put their
  // own directories first (root's .bashrc does here); the forced command
  // runs after them.
  std::ofstream(dir_ / "session.sh")
      << "#!/bin/sh\n"
      << "PATH=" << shim_dir_.string()
      << ":/usr/local/sbin:/usr/local/bin:/usr/sbin:/usr/bin:/sbin:/bin\n"
      << "export PATH\n"
      << "exec /bin/sh -c \"$SSH_ORIGINAL_COMMAND\"\n";
  fs::permissions(dir_ / "session.sh", fs::perms::owner_all | fs::perms::group_read |
                                           fs::perms::group_exec | fs::perms::others_read |
                                           fs::perms::others_exec);
  std::ofstream(dir_ / "sshd_config")
      << "Port " << port_ << "\nListenAddress 127.0.0.1\nAddressFamily inet\n"
      << "HostKey " << (dir_ / "host_ed25519").string() << "\n"
      << "PidFile none\n"
      << "AuthorizedKeysFile " << (dir_ / "authorized_keys").string() << "\n"
      << "StrictModes no\nUsePAM no\nPubkeyAuthentication yes\nPasswordAuthentication no\n"
      << "KbdInteractiveAuthentication no\nPermitRootLogin prohibit-password\n"
      << "AllowUsers " << userName() << "\n"
      << "ForceCommand " << (dir_ / "session.sh").string() << "\n"
      << "PrintMotd no\nX11Forwarding no\nAllowTcpForwarding no\nLogLevel INFO\n"
      // bash sources ~/.bashrc for a command run by sshd only at shell
      // level 1: the host user's rc files (seconds of pyenv here) stay out.
      << "SetEnv SHLVL=1\n";
  std::string host_key = readText(dir_ / "host_ed25519.pub");
  std::ofstream(dir_ / "known_hosts") << "[127.0.0.1]:" << port_ << " " << host_key;
  std::ofstream(dir_ / "ssh_config")
      << "Host *\n"
      << "  UserKnownHostsFile " << (dir_ / "known_hosts").string() << "\n"
      << "  GlobalKnownHostsFile /dev/null\n  StrictHostKeyChecking yes\n"
      << "  IdentitiesOnly yes\n  PasswordAuthentication no\n  LogLevel ERROR\n";
}

bool TestSshd::spawn() {
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return false;
  const std::string config = (dir_ / "sshd_config").string();
  pid_ = ::fork();
  if (pid_ == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::dup2(fds[1], STDERR_FILENO);
    ::execl(kSshd, kSshd, "-D", "-e", "-f", config.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  if (pid_ < 0) {
    ::close(fds[0]);
    return false;
  }
  {
    std::lock_guard lock(mutex_);
    log_.clear();
    log_closed_ = false;
  }
  reader_ = std::thread([this, fd = fds[0]] { drain(fd); });
  return true;
}

void TestSshd::drain(int fd) {
  char chunk[4096];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    std::lock_guard lock(mutex_);
    if (n <= 0) {
      log_closed_ = true;
      changed_.notify_all();
      break;
    }
    log_.append(chunk, static_cast<size_t>(n));
    changed_.notify_all();
  }
  ::close(fd);
}

bool TestSshd::start() {
  if (!makeKeys()) return false;
  for (int attempt = 0; attempt < 3; ++attempt) {
    port_ = freeLoopbackPort(SOCK_STREAM);
    writeConfig();
    if (!spawn()) {
      error_ = "could not start sshd";
      return false;
    }
    const std::string listening = "Server listening on 127.0.0.1 port " + std::to_string(port_);
    std::unique_lock lock(mutex_);
    const bool up = changed_.wait_for(
        lock, 10s, [&] { return log_.find(listening) != std::string::npos || log_closed_; });
    if (up && !log_closed_) return true;
    error_ = "sshd did not listen on port " + std::to_string(port_) + ": " + log_;
    lock.unlock();
    stop();
  }
  return false;
}

void TestSshd::stop() {
  if (pid_ <= 0) return;
  ::kill(pid_, SIGTERM);
  ::waitpid(pid_, nullptr, 0);
  pid_ = -1;
  if (reader_.joinable()) reader_.join();
}

std::string TestSshd::log() const {
  std::lock_guard lock(mutex_);
  return log_;
}

}  // namespace autochroma::flash_test
