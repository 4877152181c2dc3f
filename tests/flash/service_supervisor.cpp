#include "service_supervisor.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/signalfd.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace autochroma::flash_test {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

RuntimeFiles::RuntimeFiles(const fs::path& root, const std::string& unit)
    : dir(root / "run/fake-systemd" / unit),
      state(dir / "state"),
      result(dir / "result"),
      lock(dir / "lock"),
      notify(dir / "notify"),
      log(dir / "log"),
      supervisor_pid(dir / "supervisor-pid"),
      main_pid(dir / "main-pid"),
      enabled(dir / "enabled") {}

void writeFileAtomically(const fs::path& file, const std::string& text) {
  const fs::path tmp = file.string() + ".new";
  std::ofstream(tmp, std::ios::trunc) << text;
  fs::rename(tmp, file);
}

std::string readFileOr(const fs::path& file, const std::string& otherwise) {
  std::ifstream in(file);
  if (!in) return otherwise;
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  while (!text.empty() && text.back() == '\n')
    text.pop_back();
  return text;
}

namespace {

// Everything but what the supervisor keeps: the ssh session's descriptors
// must not stay open in a process that outlives the session.
void closeInheritedDescriptors(int keep_a, int keep_b) {
  std::vector<int> fds;
  for (const auto& e : fs::directory_iterator("/proc/self/fd")) {
    const int fd = std::stoi(e.path().filename().string());
    if (fd > 2 && fd != keep_a && fd != keep_b) fds.push_back(fd);
  }
  for (const int fd : fds)
    ::close(fd);
}

void redirectStandardStreams(const fs::path& log) {
  const int null = ::open("/dev/null", O_RDONLY);
  const int out = ::open(log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  ::dup2(null, STDIN_FILENO);
  ::dup2(out, STDOUT_FILENO);
  ::dup2(out, STDERR_FILENO);
  ::close(null);
  ::close(out);
}

int bindNotifySocket(const fs::path& path, std::string& error) {
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  if (path.string().size() >= sizeof addr.sun_path) {
    error = "notify socket path too long: " + path.string();
    return -1;
  }
  std::strcpy(addr.sun_path, path.c_str());
  ::unlink(path.c_str());
  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
  if (fd < 0 || ::bind(fd, reinterpret_cast<const sockaddr*>(&addr), sizeof addr) != 0) {
    error = "notify socket " + path.string() + ": " + std::strerror(errno);
    return -1;
  }
  return fd;
}

// In the forked child: becomes the service. Reports an exec failure's errno
// through `exec_report` (closed on a successful exec).
[[noreturn]] void execService(const ServiceUnit& unit, const RuntimeFiles& files,
                              const sigset_t& old_mask, int exec_report) {
  ::setpgid(0, 0);
  ::signal(SIGPIPE, SIG_DFL);
  ::sigprocmask(SIG_SETMASK, &old_mask, nullptr);
  const fs::path dir = unit.working_dir.empty() ? fs::path("/") : unit.working_dir;
  if (::chdir(dir.c_str()) != 0) {
    const int e = errno;
    [[maybe_unused]] const auto n = ::write(exec_report, &e, sizeof e);
    ::_exit(200);  // systemd's EXIT_CHDIR
  }
  ::setenv("NOTIFY_SOCKET", files.notify.c_str(), 1);
  if (unit.watchdog_s > 0) {
    ::setenv("WATCHDOG_USEC", std::to_string(static_cast<int64_t>(unit.watchdog_s * 1e6)).c_str(),
             1);
    ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);
  }
  if (!unit.state_dirs.empty()) ::setenv("STATE_DIRECTORY", unit.state_dirs[0].c_str(), 1);
  for (const std::string& kv : unit.environment)
    ::putenv(const_cast<char*>(kv.c_str()));
  std::vector<char*> args;
  for (const std::string& a : unit.argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  ::execv(args[0], args.data());
  const int e = errno;
  [[maybe_unused]] const auto n = ::write(exec_report, &e, sizeof e);
  ::_exit(203);  // systemd's EXIT_EXEC
}

class Supervisor {
 public:
  Supervisor(const ServiceUnit& unit, const RuntimeFiles& files, int report_fd)
      : unit_(unit), files_(files), report_fd_(report_fd) {}

  [[noreturn]] void run() {
    writeFileAtomically(files_.supervisor_pid, std::to_string(::getpid()));
    setState("activating");
    for (const fs::path& d : unit_.state_dirs)
      fs::create_directories(d);
    std::string error;
    notify_fd_ = bindNotifySocket(files_.notify, error);
    if (notify_fd_ < 0) finish("failed", "resources: " + error);

    sigset_t mask, old_mask;
    sigemptyset(&mask);
    sigaddset(&mask, SIGCHLD);
    sigaddset(&mask, SIGTERM);
    sigaddset(&mask, SIGINT);
    ::sigprocmask(SIG_BLOCK, &mask, &old_mask);
    signal_fd_ = ::signalfd(-1, &mask, SFD_CLOEXEC | SFD_NONBLOCK);

    int exec_pipe[2];
    if (::pipe2(exec_pipe, O_CLOEXEC) != 0) finish("failed", "resources: pipe");
    main_pid_ = ::fork();
    if (main_pid_ == 0) execService(unit_, files_, old_mask, exec_pipe[1]);
    ::close(exec_pipe[1]);
    ::setpgid(main_pid_, main_pid_);  // also here, so a signal to the group never misses
    writeFileAtomically(files_.main_pid, std::to_string(main_pid_));
    int exec_errno = 0;
    if (::read(exec_pipe[0], &exec_errno, sizeof exec_errno) == sizeof exec_errno) {
      exec_error_ = unit_.argv[0] + ": " + std::strerror(exec_errno);
    }
    ::close(exec_pipe[0]);

    started_ = Clock::now();
    last_ping_ = started_;
    loop();
  }

 private:
  enum class Phase { kActivating, kActive, kStopping };

  void setState(const std::string& s) { writeFileAtomically(files_.state, s); }

  void report(char c) {
    if (report_fd_ < 0) return;
    [[maybe_unused]] const auto n = ::write(report_fd_, &c, 1);
    ::close(report_fd_);
    report_fd_ = -1;
  }

  void becomeActive() {
    phase_ = Phase::kActive;
    last_ping_ = Clock::now();
    setState("active");
    report('R');
  }

  void beginStop(int signo, const std::string& why) {
    if (phase_ == Phase::kActivating) report('F');
    if (!why.empty() && stop_reason_.empty()) stop_reason_ = why;
    phase_ = Phase::kStopping;
    setState("deactivating");
    ::kill(-main_pid_, signo);
    const double t = unit_.stop_timeout_s > 0 ? unit_.stop_timeout_s : 90;
    stop_deadline_ = Clock::now() +
                     std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t));
  }

  void readNotifications() {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(notify_fd_, buf, sizeof buf, 0);
      if (n <= 0) return;
      std::istringstream lines(std::string(buf, static_cast<size_t>(n)));
      std::string line;
      while (std::getline(lines, line)) {
        if (line == "READY=1" && phase_ == Phase::kActivating) becomeActive();
        if (line == "WATCHDOG=1") {
          last_ping_ = Clock::now();
          writeFileAtomically(files_.dir / "watchdog-pings", std::to_string(++pings_));
        }
        if (line.rfind("STATUS=", 0) == 0)
          writeFileAtomically(files_.dir / "status", line.substr(7));
      }
    }
  }

  // The service has exited: how, and the unit's final state.
  [[noreturn]] void serviceEnded(int status) {
    std::string how;
    bool clean = false;
    if (WIFEXITED(status)) {
      how = "exit-code " + std::to_string(WEXITSTATUS(status));
      clean = WEXITSTATUS(status) == 0;
    } else {
      how = std::string("signal ") + ::sigabbrev_np(WTERMSIG(status));
      clean = WTERMSIG(status) == SIGTERM && phase_ == Phase::kStopping;
    }
    if (!exec_error_.empty()) how = "exec: " + exec_error_;
    if (!stop_reason_.empty()) how = stop_reason_ + " (" + how + ")";
    report('F');
    finish(clean && stop_reason_.empty() ? "inactive" : "failed", how);
  }

  [[noreturn]] void finish(const std::string& state, const std::string& result) {
    writeFileAtomically(files_.result, result);
    ::unlink(files_.notify.c_str());
    ::unlink(files_.main_pid.c_str());
    ::unlink(files_.supervisor_pid.c_str());
    setState(state);
    report('F');
    ::_exit(0);
  }

  std::optional<Clock::time_point> nextDeadline() const {
    auto span = [](double s) {
      return std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
    };
    if (phase_ == Phase::kStopping) return stop_deadline_;
    if (phase_ == Phase::kActivating && unit_.start_timeout_s > 0)
      return started_ + span(unit_.start_timeout_s);
    if (phase_ == Phase::kActive && unit_.watchdog_s > 0)
      return last_ping_ + span(unit_.watchdog_s);
    return std::nullopt;
  }

  void deadlinePassed() {
    if (phase_ == Phase::kStopping) {
      ::kill(-main_pid_, SIGKILL);
      stop_deadline_ = Clock::now() + std::chrono::hours(1);
    } else if (phase_ == Phase::kActivating) {
      beginStop(SIGTERM, "timeout: no READY=1 within TimeoutStartSec");
    } else {
      beginStop(SIGABRT, "watchdog: no WATCHDOG=1 within WatchdogSec");
    }
  }

  [[noreturn]] void loop() {
    for (;;) {
      int timeout_ms = -1;
      if (const auto d = nextDeadline()) {
        const auto left =
            std::chrono::duration_cast<std::chrono::milliseconds>(*d - Clock::now()).count();
        timeout_ms = static_cast<int>(std::max<int64_t>(0, left));
      }
      pollfd fds[2] = {{notify_fd_, POLLIN, 0}, {signal_fd_, POLLIN, 0}};
      const int ready = ::poll(fds, 2, timeout_ms);
      if (ready == 0) {
        deadlinePassed();
        continue;
      }
      if (fds[0].revents & POLLIN) readNotifications();
      if (!(fds[1].revents & POLLIN)) continue;
      signalfd_siginfo si{};
      while (::read(signal_fd_, &si, sizeof si) == sizeof si) {
        if (si.ssi_signo == SIGTERM || si.ssi_signo == SIGINT) {
          if (phase_ != Phase::kStopping) beginStop(SIGTERM, "");
        }
      }
      int status = 0;
      if (::waitpid(main_pid_, &status, WNOHANG) == main_pid_) {
        readNotifications();  // a READY=1 sent just before it exited still counts
        serviceEnded(status);
      }
    }
  }

  const ServiceUnit& unit_;
  const RuntimeFiles& files_;
  int report_fd_;
  int notify_fd_ = -1;
  int signal_fd_ = -1;
  pid_t main_pid_ = -1;
  Phase phase_ = Phase::kActivating;
  std::string exec_error_;
  std::string stop_reason_;
  int64_t pings_ = 0;
  Clock::time_point started_{};
  Clock::time_point last_ping_{};
  Clock::time_point stop_deadline_{};
};

}  // namespace

void superviseService(const ServiceUnit& unit, const RuntimeFiles& files, int report_fd,
                      int lock_fd) {
  ::setsid();
  closeInheritedDescriptors(report_fd, lock_fd);
  redirectStandardStreams(files.log);
  Supervisor(unit, files, report_fd).run();
}

}  // namespace autochroma::flash_test
