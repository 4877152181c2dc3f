// ServiceNotifier against a socket bound here as systemd's NOTIFY_SOCKET:
// the datagrams libsystemd sends, the watchdog's rate, and silence when no
// service manager started the process.
#include "app/service_notify.hpp"

#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace autochroma::app {
namespace {

using std::chrono::milliseconds;

// A datagram socket at a temporary path, set as NOTIFY_SOCKET (and
// WATCHDOG_USEC when given) for the test's lifetime.
class FakeManager {
 public:
  explicit FakeManager(const char* watchdog_usec) {
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("notify-" + std::to_string(getpid()) + ".sock");
    std::filesystem::remove(path_);
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path_.string().copy(addr.sun_path, sizeof addr.sun_path - 1);
    bound_ = bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0;
    setenv("NOTIFY_SOCKET", path_.c_str(), 1);
    if (watchdog_usec != nullptr) setenv("WATCHDOG_USEC", watchdog_usec, 1);
  }
  ~FakeManager() {
    unsetenv("NOTIFY_SOCKET");
    unsetenv("WATCHDOG_USEC");
    unsetenv("WATCHDOG_PID");
    close(fd_);
    std::filesystem::remove(path_);
  }
  bool bound() const { return bound_; }
  // Every datagram received so far, joined by '|'.
  std::string received() {
    std::string all;
    char buf[512];
    for (;;) {
      const ssize_t n = recv(fd_, buf, sizeof buf, 0);
      if (n < 0) break;
      all += (all.empty() ? "" : "|") + std::string(buf, static_cast<size_t>(n));
    }
    return all;
  }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  bool bound_ = false;
};

struct StepClock {
  std::chrono::steady_clock::time_point now{};
  ServiceNotifier::Clock fn() {
    return [this] { return now; };
  }
};

TEST(ServiceNotifier, TellsTheManagerItIsReadyWithAStatusAndThatItStops) {
  FakeManager manager(nullptr);
  ASSERT_TRUE(manager.bound());
  ServiceNotifier service;
  EXPECT_TRUE(service.supervised());
  EXPECT_EQ(service.watchdogUs(), 0);
  service.ready("learning the colours of lab");
  service.status("Learning/Search orange [##---] 2/5");
  service.stopping("run over, saving");
  EXPECT_EQ(manager.received(),
            "READY=1\nSTATUS=learning the colours of lab|STATUS=Learning/Search orange [##---] "
            "2/5|STOPPING=1\nSTATUS=run over, saving");
  EXPECT_EQ(service.sent(), 3);
  EXPECT_EQ(service.failed(), 0);
}

TEST(ServiceNotifier, PingsTheWatchdogAtHalfItsPeriodFromTheLoop) {
  FakeManager manager("1000000");  // WatchdogSec=1
  StepClock clock;
  ServiceNotifier service(clock.fn());
  EXPECT_EQ(service.watchdogUs(), 1'000'000);
  service.ready("up");
  EXPECT_EQ(manager.received(), "READY=1\nSTATUS=up");
  // A 30 Hz loop: one ping each half second, not one each cycle.
  int pings = 0;
  for (int cycle = 1; cycle <= 90; ++cycle) {  // 3 s
    clock.now += milliseconds(33) + std::chrono::microseconds(333);
    service.loopAlive();
    const std::string got = manager.received();
    if (!got.empty()) {
      EXPECT_EQ(got, "WATCHDOG=1") << "cycle " << cycle;
      ++pings;
    }
  }
  EXPECT_EQ(pings, 5);  // about every 0.53 s: the first cycle past each half period
}

TEST(ServiceNotifier, AWatchdogMeantForAnotherProcessIsNotOurs) {
  FakeManager manager("1000000");
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);
  ServiceNotifier service;
  EXPECT_EQ(service.watchdogUs(), 0);
}

TEST(ServiceNotifier, FromAShellItSendsNothing) {
  unsetenv("NOTIFY_SOCKET");
  ServiceNotifier service;
  EXPECT_FALSE(service.supervised());
  service.ready("up");
  service.loopAlive();
  service.stopping("down");
  EXPECT_EQ(service.sent(), 0);
  EXPECT_EQ(service.failed(), 0);
}

TEST(ServiceNotifier, AManagerThatWentAwayIsCountedNotFatal) {
  setenv("NOTIFY_SOCKET", (::testing::TempDir() + "/no-such-manager.sock").c_str(), 1);
  ServiceNotifier service;
  service.ready("up");
  EXPECT_EQ(service.sent(), 0);
  EXPECT_EQ(service.failed(), 1);
  unsetenv("NOTIFY_SOCKET");
}

}  // namespace
}  // namespace autochroma::app
