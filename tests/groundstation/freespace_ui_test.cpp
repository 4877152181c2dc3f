// The free-space pane in a real terminal: tmux runs autochroma-gs, a laser
// robot learns free space in the normal maze and streams to it over UDP on
// 127.0.0.1, and the pane must go from "(no map)" to the fused map; the
// picture exported at exit must show free floor, walls and the robot.
// Every wait is a wait-for-text loop with a deadline.
#include <gtest/gtest.h>

#include <filesystem>

#include "child_process.hpp"
#include "hal/ycbcr.hpp"
#include "process_test_support.hpp"
#include "tmux_session.hpp"
#include "vision/image_io.hpp"

namespace autochroma::groundstation::testing {
namespace {

TEST(Dashboard, TheFreeSpacePaneDrawsTheFusedMapALaserRobotSends) {
  if (!Tmux::available()) GTEST_SKIP() << "tmux is not installed";
  const std::string dir = tempDir("fs_ui");
  Tmux tmux;
  std::string screen;
  const std::string port = startListeningGroundStation(
      tmux, AUTOCHROMA_GS_BINARY, "--exit-after 180 --export " + dir + "/export", true, screen);
  ASSERT_FALSE(port.empty()) << screen;

  ChildProcess fw(
      {AUTOCHROMA_BINARY, "freespace", "--world", AUTOCHROMA_WORLDS_DIR "/maze-normal.textproto",
       "--out", dir + "/out", "--telemetry", "udp://127.0.0.1:" + port},
      dir + "/fw.err");
  screen = tmux.waitFor([](const std::string& s) { return has(s, "vehicle 1"); }, 60);
  ASSERT_TRUE(has(screen, "(no map)")) << "a map before any was learnt:\n" << screen;
  screen = tmux.waitFor(
      [](const std::string& s) { return has(s, "Free space") && !has(s, "(no map)"); }, 120);
  ASSERT_FALSE(has(screen, "(no map)")) << screen;
  // The pane draws in half blocks.
  EXPECT_TRUE(has(screen, "\u2580") || has(screen, "\u2584")) << screen;
  fw.readAll(120);

  ASSERT_EQ(tmux.run("send-keys -t gs q"), 0);
  ASSERT_TRUE(tmux.waitGone(20)) << "q did not quit";
  auto picture = vision::readImageAsFrame(dir + "/export/freespace.png");
  ASSERT_TRUE(picture.ok()) << picture.error();
  const hal::Frame& f = picture.value();
  int free = 0, obstacle = 0, robot = 0;
  for (int y = 0; y < f.height_px; ++y) {
    for (int x = 0; x < f.width_px; ++x) {
      const uint8_t* p = f.pixel(x, y);
      const auto rgb = hal::ycbcrToRgbExact(p[0], p[1], p[2]);
      if (rgb[1] > 150 && rgb[0] < 110) ++free;
      if (rgb[0] > 150 && rgb[1] < 110) ++obstacle;
      if (rgb[0] > 220 && rgb[1] > 190 && rgb[2] < 60) ++robot;
    }
  }
  const int cells = f.width_px * f.height_px;
  EXPECT_GT(free, cells / 50) << "free floor";
  EXPECT_GT(obstacle, cells / 20) << "walls";
  EXPECT_GE(robot, 9) << "the robot's mark";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::groundstation::testing
