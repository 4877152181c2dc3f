// The map-health pane in a real terminal (issue 27): tmux runs autochroma-gs
// at 100x30, and a fake robot in this test (the firmware's own Telemetry over
// UDP on 127.0.0.1, on a steady clock) streams HEARTBEAT and MapHealth with
// yellow failed and AUTO_RELEARN off. capture-pane must show the pane and its
// highlighted ALARM; the L key must reach the robot's command sink as relearn
// -1 and be acknowledged; the robot's next MapHealth (relearning, no colour
// failed) must clear the alarm. Every wait is a wait-for-text loop with a
// deadline.
#include <gtest/gtest.h>

#include <cmath>

#include "groundstation/source.hpp"
#include "linux/link_url.hpp"
#include "telemetry/streamer.hpp"
#include "tmux_session.hpp"
#include "wire/commands.hpp"

namespace autochroma::groundstation::testing {
namespace {

using telemetry::MapHealth;

struct RelearnSink final : telemetry::CommandSink {
  wire::CommandResult start() override { return wire::CommandResult::kDenied; }
  wire::CommandResult pause() override { return wire::CommandResult::kDenied; }
  wire::CommandResult resume() override { return wire::CommandResult::kDenied; }
  wire::CommandResult abort() override { return wire::CommandResult::kDenied; }
  wire::CommandResult relearnColor(int color) override {
    colors.push_back(color);
    return wire::CommandResult::kAccepted;
  }
  wire::CommandResult saveMap() override { return wire::CommandResult::kDenied; }
  std::vector<int> colors;
};

MapHealth::Color color(const std::string& name, MapHealth::State state, float share, float baseline,
                       float p) {
  MapHealth::Color c;
  c.set_name(name);
  c.set_state(state);
  c.set_share(share);
  c.set_baseline_share(baseline);
  c.set_p_value(p);
  return c;
}

// The robot's loop: its MapHealth once a second (as RunTelemetry sends it),
// and whatever has arrived answered.
class FakeRobot {
 public:
  explicit FakeRobot(std::unique_ptr<hal::ByteLink> link)
      : link_(std::move(link)), telemetry_(*link_, clock_, {}) {
    telemetry_.setCommandSink(&sink);
    telemetry_.setStateId(20, true);
  }
  void step() {
    if (telemetry_.due(telemetry::TrafficKind::kMapHealth)) telemetry_.publishMapHealth(health);
    telemetry_.poll();
  }
  void publishNow() { telemetry_.publishMapHealth(health); }
  MapHealth health;
  RelearnSink sink;

 private:
  std::unique_ptr<hal::ByteLink> link_;
  SteadyClock clock_;
  telemetry::Telemetry telemetry_;
};

TEST(Dashboard, TheMapHealthPaneRaisesAnAlarmAndLRelearnsWhatTheLightBroke) {
  if (!Tmux::available()) GTEST_SKIP() << "tmux is not installed";
  Tmux tmux("map_health");
  std::string screen;
  const std::string port =
      startListeningGroundStation(tmux, AUTOCHROMA_GS_BINARY, "--exit-after 60", false, screen);
  ASSERT_FALSE(port.empty()) << screen;
  auto link = hal::linux_links::openByteLink("udp://127.0.0.1:" + port);
  ASSERT_TRUE(link.ok()) << link.error();
  FakeRobot robot(std::move(link).value());
  *robot.health.add_colors() = color("pink", MapHealth::HEALTHY, 0.93f, 0.95f, 0.41f);
  *robot.health.add_colors() = color("yellow", MapHealth::FAILED, 0.42f, 0.91f, 0.0f);
  *robot.health.add_colors() = color("blue", MapHealth::SUSPECT, 0.9f, 0.92f, 0.003f);
  robot.health.set_auto_relearn(false);
  auto step = [&robot] { robot.step(); };

  screen = tmux.waitFor([](const std::string& s) { return has(s, "vehicle 1") && has(s, "ALARM"); },
                        30, step);
  EXPECT_TRUE(has(screen, "Map health  auto relearn OFF  relearnings 0")) << screen;
  EXPECT_TRUE(has(screen, "ALARM: yellow failed (share 0.42, baseline 0.91)")) << screen;
  EXPECT_TRUE(has(screen, "pink       healthy  share 0.93 / 0.95  p 0.41")) << screen;
  EXPECT_TRUE(has(screen, "yellow     FAILED   share 0.42 / 0.91  p 0.00")) << screen;
  EXPECT_TRUE(has(screen, "blue       suspect")) << screen;
  EXPECT_TRUE(has(screen, "l/L relearn")) << "the key is on the bottom line\n" << screen;
  std::string styled;
  const std::string with_attributes = tmux.capture(true);
  for (size_t at = 0, end; at < with_attributes.size(); at = end + 1) {
    end = with_attributes.find('\n', at);
    if (end == std::string::npos) end = with_attributes.size();
    if (has(with_attributes.substr(at, end - at), "ALARM"))
      styled = with_attributes.substr(at, end - at);
  }
  // Highlighted as the LINK LOST banner is: on red (SGR 41), before its text.
  const size_t red = styled.find("41m");
  EXPECT_TRUE(red != std::string::npos && red < styled.find("ALARM"))
      << "the ALARM line is not on red: " << styled;

  ASSERT_EQ(tmux.run("send-keys -t gs L"), 0);
  screen =
      tmux.waitFor([](const std::string& s) { return has(s, "relearn changed: ACK"); }, 30, step);
  EXPECT_TRUE(has(screen, "relearn changed: ACK ACCEPTED")) << screen;
  EXPECT_EQ(robot.sink.colors, (std::vector<int>{wire::kRelearnChanged}));

  // The robot relearns yellow: no colour failed, one relearning, no alarm.
  robot.health.mutable_colors(1)->set_state(MapHealth::UNKNOWN);
  robot.health.mutable_colors(1)->set_share(NAN);
  robot.health.set_relearn_count(1);
  robot.publishNow();
  screen = tmux.waitFor([](const std::string& s) { return has(s, "relearnings 1"); }, 30, step);
  EXPECT_TRUE(has(screen, "relearnings 1")) << screen;
  EXPECT_FALSE(has(screen, "ALARM")) << screen;
  EXPECT_TRUE(has(screen, "yellow     unknown  share n/a / 0.91")) << screen;

  ASSERT_EQ(tmux.run("send-keys -t gs q"), 0);
  EXPECT_TRUE(tmux.waitGone(20)) << "q did not quit";
}

}  // namespace
}  // namespace autochroma::groundstation::testing
