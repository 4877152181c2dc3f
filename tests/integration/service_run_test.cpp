// The packaged firmware (no simulator) as systemd runs it: a Type=notify
// service with WatchdogSec. The test binds the notify socket itself, starts
// the firmware with NOTIFY_SOCKET and WATCHDOG_USEC, and reads what it says:
// READY=1 once its HAL is open, WATCHDOG=1 from the loop at half the period,
// STOPPING=1 on the way out, in that order.
#include <gtest/gtest.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "support/child_process.hpp"
#include "support/footage_robot.hpp"

namespace autochroma {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

struct Datagram {
  std::string text;
  std::chrono::steady_clock::time_point at;
};

TEST(FirmwareService, SaysReadyThenPingsTheWatchdogFromTheLoopThenStopping) {
  const fs::path dir = testing::footageRobot("service-run", "REALTIME", "loop { watchdog_timeout_s: 1 }\n");
  const fs::path socket_path = dir / "notify.sock";
  const int fd = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  socket_path.string().copy(addr.sun_path, sizeof addr.sun_path - 1);
  ASSERT_EQ(bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);

  // WatchdogSec=1 s: pings every ~0.5 s of a 3 s run (the description's
  // loop.watchdog_timeout_s is 1 s too, so the firmware also warns).
  setenv("NOTIFY_SOCKET", socket_path.c_str(), 1);
  setenv("WATCHDOG_USEC", "1000000", 1);
  testing::ChildProcess child({AUTOCHROMA_NOSIM_BINARY, "run", "--robot",
                               (dir / "robot.textproto").string(), "--world",
                               AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto", "--max-time", "3",
                               "--out", (dir / "out").string()});
  unsetenv("NOTIFY_SOCKET");
  unsetenv("WATCHDOG_USEC");
  ASSERT_TRUE(child.started());

  std::vector<Datagram> got;
  const auto deadline = std::chrono::steady_clock::now() + 60s;
  while (std::chrono::steady_clock::now() < deadline &&
         (got.empty() || got.back().text.rfind("STOPPING=1", 0) != 0)) {
    pollfd p{fd, POLLIN, 0};
    if (poll(&p, 1, 1000) <= 0) continue;
    char buf[512];
    const ssize_t n = recv(fd, buf, sizeof buf, 0);
    if (n > 0)
      got.push_back({std::string(buf, static_cast<size_t>(n)), std::chrono::steady_clock::now()});
  }
  const int status = child.wait();
  close(fd);
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << child.output();
  EXPECT_NE(child.output().find("service: supervised, watchdog 1.0 s"), std::string::npos)
      << child.output();
  EXPECT_NE(child.output().find("is not above loop.watchdog_timeout_s 1.0 s"), std::string::npos)
      << child.output();

  ASSERT_FALSE(got.empty());
  EXPECT_EQ(got.front().text, "READY=1\nSTATUS=learning the colours of lab");
  EXPECT_EQ(got.back().text, "STOPPING=1\nSTATUS=run over, saving");
  int pings = 0;
  std::chrono::steady_clock::time_point last = got.front().at;
  double longest_gap_s = 0;
  for (size_t i = 1; i + 1 < got.size(); ++i) {
    if (got[i].text != "WATCHDOG=1") {
      EXPECT_EQ(got[i].text.rfind("STATUS=", 0), 0u) << got[i].text;
      continue;
    }
    ++pings;
    longest_gap_s =
        std::max(longest_gap_s, std::chrono::duration<double>(got[i].at - last).count());
    last = got[i].at;
  }
  // 3 s of robot time at one ping per 0.5 s; the loop is paced by the
  // footage's 30 Hz, so robot time is wall time here.
  EXPECT_GE(pings, 4) << child.output();
  EXPECT_LE(pings, 7);
  EXPECT_LT(longest_gap_s, 1.0) << "a ping came later than WatchdogSec";
}

}  // namespace
}  // namespace autochroma
