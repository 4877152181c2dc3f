// The dashboard in a real terminal: tmux runs autochroma-gs at 100x30, the
// firmware streams a run to it over UDP on 127.0.0.1, and capture-pane must
// show the state and the colours; the 'p' key must send a pause that the
// firmware acknowledges (ACCEPTED on the bottom line, Paused in its output).
// Every wait is a wait-for-text loop with a deadline.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <functional>

#include "child_process.hpp"
#include "process_test_support.hpp"
#include "tmux_session.hpp"

namespace autochroma::groundstation::testing {
namespace {

TEST(Dashboard, ShowsStateAndColoursAndAPauseKeyIsAcknowledged) {
  if (!Tmux::available()) GTEST_SKIP() << "tmux is not installed";
  const std::string dir = tempDir("ui");
  Tmux tmux;
  std::string screen;
  const std::string port =
      startListeningGroundStation(tmux, AUTOCHROMA_GS_BINARY, "--exit-after 180", true, screen);
  ASSERT_FALSE(port.empty()) << screen;
  EXPECT_TRUE(has(screen, "waiting for a vehicle")) << screen;

  // The lab world: long enough a run that it is still learning when the key comes.
  ChildProcess fw({AUTOCHROMA_BINARY, "run", "--world", AUTOCHROMA_WORLDS_DIR "/lab.textproto",
                   "--max-time", "60", "--skip-localization", "--out", dir + "/out", "--telemetry",
                   "udp://127.0.0.1:" + port},
                  dir + "/fw.err");
  screen = tmux.waitFor(
      [](const std::string& s) {
        return has(s, "vehicle 1") && has(s, "State: Learning") && has(s, "pink") &&
               has(s, "yellow");
      },
      60);
  ASSERT_TRUE(has(screen, "State: Learning")) << screen;
  EXPECT_TRUE(has(screen, "colour")) << screen;
  EXPECT_TRUE(has(screen, "Link ok")) << screen;

  ASSERT_EQ(tmux.run("send-keys -t gs p"), 0);
  screen = tmux.waitFor([](const std::string& s) { return has(s, "pause: ACK"); }, 30);
  EXPECT_TRUE(has(screen, "pause: ACK ACCEPTED")) << screen;
  screen = tmux.waitFor([](const std::string& s) { return has(s, "State: Paused"); }, 30);
  EXPECT_TRUE(has(screen, "State: Paused")) << screen;
  std::ofstream(dir + "/../autochroma_gs_ui_capture.txt") << screen;

  // The firmware saw the pause: its own log names the Paused state.
  std::string fw_out;
  for (const std::string& line : fw.readAll(120))
    fw_out += line + "\n";
  EXPECT_TRUE(has(fw_out, "Paused")) << fw_out;

  ASSERT_EQ(tmux.run("send-keys -t gs q"), 0);
  EXPECT_TRUE(tmux.waitGone(20)) << "q did not quit";
  std::filesystem::remove_all(dir);
}

TEST(Dashboard, SaysSoBelow80x24) {
  if (!Tmux::available()) GTEST_SKIP() << "tmux is not installed";
  Tmux tmux;
  const std::string command = "env TERM=tmux-256color LANG=C.UTF-8 " +
                              std::string(AUTOCHROMA_GS_BINARY) +
                              " udp-listen://127.0.0.1:0 --exit-after 60";
  ASSERT_EQ(tmux.run("new-session -d -s gs -x 70 -y 20 '" + command + "'"), 0);
  const std::string screen =
      tmux.waitFor([](const std::string& s) { return has(s, "needs at least 80x24"); }, 30);
  EXPECT_TRUE(has(screen, "needs at least 80x24")) << screen;
}

}  // namespace
}  // namespace autochroma::groundstation::testing
