// systemctl for the flash test: the commands the flash tool and the
// package's maintainer scripts use, on units installed in a root made for
// the test, with no systemd (docs/flash.md, "The test").
//
//   fake_systemctl --fake-root DIR [options] COMMAND [UNIT]
//
// start/restart block until READY=1 (Type=notify) or the service's end, as
// systemd's start job does, and fail as it does; stop sends SIGTERM and
// waits; is-active prints the state and exits 0 only when active; enable,
// disable, is-enabled and daemon-reload do what a test can see of them;
// status prints the state and the end of the service's log. The test's
// `systemctl` shim calls this with --fake-root; --root=DIR (as postinst
// passes it) and the usual quiet/blocking flags are accepted and ignored.
#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "fake_unit.hpp"
#include "service_supervisor.hpp"

namespace autochroma::flash_test {
namespace {
namespace fs = std::filesystem;

struct Options {
  fs::path root;
  bool quiet = false;
  std::string command;
  std::string unit;
};

std::string unitName(std::string name) {
  if (name.ends_with(".service")) name.resize(name.size() - 8);
  return name;
}

// The lock's descriptor if no supervisor holds it (we then hold it), else -1.
int takeLockIfFree(const RuntimeFiles& files) {
  const int fd = ::open(files.lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return -1;
  if (::flock(fd, LOCK_EX | LOCK_NB) == 0) return fd;
  ::close(fd);
  return -1;
}

bool supervisorRunning(const RuntimeFiles& files) {
  const int fd = takeLockIfFree(files);
  if (fd < 0) return true;
  ::close(fd);
  return false;
}

std::string currentState(const RuntimeFiles& files) {
  const std::string recorded = readFileOr(files.state, "inactive");
  if (supervisorRunning(files)) return recorded;
  // A supervisor killed outright left "active" behind: it is not.
  return recorded == "failed" ? "failed" : (recorded == "inactive" ? "inactive" : "failed");
}

// The last `lines` lines of the service's log written after byte `from`.
std::string logTail(const RuntimeFiles& files, size_t lines, std::streamoff from = 0) {
  std::ifstream in(files.log);
  in.seekg(from);
  std::vector<std::string> all;
  for (std::string l; std::getline(in, l);)
    all.push_back(l);
  std::string out;
  for (size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i)
    out += "  " + all[i] + "\n";
  return out;
}

// Blocks until the supervisor is gone (its lock free), up to `timeout_s`.
bool waitForSupervisorExit(const RuntimeFiles& files, double timeout_s) {
  const int fd = ::open(files.lock.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0) return false;
  struct sigaction quiet {};
  quiet.sa_handler = [](int) {};
  ::sigaction(SIGALRM, &quiet, nullptr);  // no SA_RESTART: the alarm interrupts flock
  ::alarm(static_cast<unsigned>(timeout_s) + 1);
  const bool gone = ::flock(fd, LOCK_EX) == 0;
  ::alarm(0);
  ::close(fd);
  return gone;
}

int stopUnit(const Options& o, const RuntimeFiles& files, double stop_timeout_s) {
  if (!supervisorRunning(files)) return 0;
  const pid_t supervisor = std::atoi(readFileOr(files.supervisor_pid, "0").c_str());
  if (supervisor > 0) ::kill(supervisor, SIGTERM);
  if (waitForSupervisorExit(files, stop_timeout_s + 5)) return 0;
  // What systemd does when the stop itself hangs: kill everything.
  const pid_t main = std::atoi(readFileOr(files.main_pid, "0").c_str());
  if (main > 0) ::kill(-main, SIGKILL);
  if (supervisor > 0) ::kill(supervisor, SIGKILL);
  waitForSupervisorExit(files, 5);
  std::fprintf(stderr, "Failed to stop %s.service: timed out; killed\n", o.unit.c_str());
  return 1;
}

int startUnit(const Options& o, const RuntimeFiles& files) {
  const UnitOrError loaded = loadServiceUnit(o.root, o.unit);
  if (!loaded.unit) {
    std::fprintf(stderr, "Failed to start %s.service: %s\n", o.unit.c_str(), loaded.error.c_str());
    return 5;
  }
  const ServiceUnit& unit = *loaded.unit;
  const int lock_fd = takeLockIfFree(files);
  if (lock_fd < 0) return 0;  // already running: start is a no-op, as in systemd
  ::unlink(files.result.c_str());
  std::error_code ec;
  const auto log_start = static_cast<std::streamoff>(fs::file_size(files.log, ec));
  int report[2];
  if (::pipe2(report, O_CLOEXEC) != 0) return 1;
  const pid_t supervisor = ::fork();
  if (supervisor == 0) {
    ::close(report[0]);
    superviseService(unit, files, report[1], lock_fd);
  }
  ::close(report[1]);
  ::close(lock_fd);
  char answer = 0;
  const ssize_t n = ::read(report[0], &answer, 1);
  ::close(report[0]);
  if (n == 1 && answer == 'R') return 0;
  ::waitpid(supervisor, nullptr, 0);
  std::fprintf(stderr,
               "Job for %s.service failed because the control process exited with error code "
               "(%s).\nSee \"systemctl status %s.service\" for details.\n%s",
               o.unit.c_str(), readFileOr(files.result, "no result").c_str(), o.unit.c_str(),
               logTail(files, 5, ec ? 0 : log_start).c_str());
  return 1;
}

double stopTimeout(const Options& o) {
  const UnitOrError loaded = loadServiceUnit(o.root, o.unit);
  return loaded.unit && loaded.unit->stop_timeout_s > 0 ? loaded.unit->stop_timeout_s : 90;
}

int run(const Options& o) {
  const RuntimeFiles files(o.root, o.unit);
  if (o.command == "daemon-reload") return 0;
  if (o.unit.empty()) {
    std::fprintf(stderr, "fake systemctl: %s needs a unit\n", o.command.c_str());
    return 1;
  }
  fs::create_directories(files.dir);
  if (o.command == "start") return startUnit(o, files);
  if (o.command == "stop") return stopUnit(o, files, stopTimeout(o));
  if (o.command == "restart") {
    if (const int rc = stopUnit(o, files, stopTimeout(o)); rc != 0) return rc;
    return startUnit(o, files);
  }
  if (o.command == "is-active") {
    const std::string state = currentState(files);
    if (!o.quiet) std::printf("%s\n", state.c_str());
    return state == "active" ? 0 : 3;
  }
  if (o.command == "enable") {
    std::ofstream(files.enabled) << "enabled\n";
    return 0;
  }
  if (o.command == "disable") {
    fs::remove(files.enabled);
    return 0;
  }
  if (o.command == "is-enabled") {
    const bool on = fs::exists(files.enabled);
    if (!o.quiet) std::printf("%s\n", on ? "enabled" : "disabled");
    return on ? 0 : 1;
  }
  if (o.command == "status") {
    const std::string state = currentState(files);
    std::printf("%s.service: %s (%s)\n%s", o.unit.c_str(), state.c_str(),
                readFileOr(files.result, "running").c_str(), logTail(files, 10).c_str());
    return state == "active" ? 0 : 3;
  }
  std::fprintf(stderr, "fake systemctl: unknown command %s\n", o.command.c_str());
  return 1;
}

}  // namespace
}  // namespace autochroma::flash_test

int main(int argc, char** argv) {
  using autochroma::flash_test::Options;
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--fake-root" && i + 1 < argc) {
      o.root = argv[++i];
    } else if (a == "-q" || a == "--quiet") {
      o.quiet = true;
    } else if (a.rfind("--root=", 0) == 0 || a == "--system" || a == "--no-block" ||
               a == "--no-pager" || a == "--no-ask-password") {
    } else if (a.rfind("-", 0) == 0) {
      std::fprintf(stderr, "fake systemctl: unknown option %s\n", a.c_str());
      return 1;
    } else if (o.command.empty()) {
      o.command = a;
    } else if (o.unit.empty()) {
      o.unit = autochroma::flash_test::unitName(a);
    } else {
      std::fprintf(stderr, "fake systemctl: one unit at a time\n");
      return 1;
    }
  }
  if (o.root.empty() || o.command.empty()) {
    std::fprintf(stderr, "usage: fake_systemctl --fake-root DIR COMMAND [UNIT]\n");
    return 1;
  }
  return autochroma::flash_test::run(o);
}
