// The fleet on the dashboard: two simulated robots (--sysid 1 and 2) send to
// one udp-listen port; the vehicle list must show both, `2` must select the
// second (the header names it), `p` must pause robot 2 alone (its ACK on the
// bottom line), and Tab must go on to the next. Every wait is a
// wait-for-text loop with a deadline.
#include <gtest/gtest.h>

#include <memory>

#include "child_process.hpp"
#include "process_test_support.hpp"
#include "tmux_session.hpp"

namespace autochroma::groundstation::testing {
namespace {

TEST(Dashboard, TheVehicleListSelectsWhichRobotTheKeysCommand) {
  if (!Tmux::available()) GTEST_SKIP() << "tmux is not installed";
  const std::string dir = tempDir("fleet_ui");
  const std::string world = writeSmallWorld(dir);
  Tmux tmux("fleet_ui");
  std::string screen;
  const std::string port =
      startListeningGroundStation(tmux, AUTOCHROMA_GS_BINARY, "--exit-after 60", false, screen);
  ASSERT_FALSE(port.empty()) << screen;
  std::vector<std::unique_ptr<ChildProcess>> robots;
  for (const char* id : {"1", "2"}) {
    robots.push_back(std::make_unique<ChildProcess>(
        std::vector<std::string>{AUTOCHROMA_BINARY, "run", "--sysid", id, "--world", world,
                                 "--max-time", "14", "--realtime", "--skip-localization", "--out",
                                 dir + "/out" + id, "--telemetry", "udp://127.0.0.1:" + port},
        dir + "/fw" + id + ".err"));
  }
  screen = tmux.waitFor(
      [](const std::string& s) {
        return has(s, "Vehicles (Tab") && has(s, "1 sys 1") && has(s, "2 sys 2") &&
               has(s, "State: Learning");
      },
      30);
  ASSERT_TRUE(has(screen, "2 sys 2")) << screen;
  EXPECT_TRUE(has(screen, "vehicle 1 (comp")) << screen;

  ASSERT_EQ(tmux.run("send-keys -t gs 2"), 0);
  screen = tmux.waitFor([](const std::string& s) { return has(s, "vehicle 2 (comp"); }, 10);
  ASSERT_TRUE(has(screen, "vehicle 2 (comp")) << screen;
  ASSERT_EQ(tmux.run("send-keys -t gs p"), 0);
  screen = tmux.waitFor([](const std::string& s) { return has(s, "pause: ACK"); }, 15);
  EXPECT_TRUE(has(screen, "pause: ACK ACCEPTED")) << screen;
  ASSERT_EQ(tmux.run("send-keys -t gs Tab"), 0);
  screen = tmux.waitFor([](const std::string& s) { return has(s, "vehicle 1 (comp"); }, 10);
  EXPECT_TRUE(has(screen, "vehicle 1 (comp")) << screen;

  for (size_t i = 0; i < robots.size(); ++i) {
    std::string out;
    for (const std::string& line : robots[i]->readAll(60))
      out += line + "\n";
    EXPECT_EQ(has(out, "Paused"), i == 1) << "robot " << i + 1 << ":\n" << out;
  }
  ASSERT_EQ(tmux.run("send-keys -t gs q"), 0);
  EXPECT_TRUE(tmux.waitGone(20)) << "q did not quit";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::groundstation::testing
