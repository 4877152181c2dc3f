// The ground station's side of issue 27 on constructed frames: a MapHealth
// envelope reaches the vehicle state (the newest replaces the last), the
// pane's text (heading, alarm, rows), the headless JSON, and the "relearn
// changed" command as the firmware's handler receives it (param1 -1).
#include <gtest/gtest.h>

#include <cmath>

#include "groundstation/command_sender.hpp"
#include "groundstation/decoder.hpp"
#include "groundstation/json_output.hpp"
#include "groundstation/map_health_view.hpp"
#include "link/sender.hpp"
#include "link/tunnel_chunks.hpp"
#include "telemetry/command_handler.hpp"
#include "telemetry_test_support.hpp"
#include "wire/commands.hpp"

namespace autochroma::groundstation {
namespace {

using telemetry::MapHealth;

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

MapHealth sample(bool yellow_failed, bool global = false) {
  MapHealth h;
  *h.add_colors() = color("pink", MapHealth::HEALTHY, 0.93f, 0.95f, 0.41f);
  *h.add_colors() = yellow_failed ? color("yellow", MapHealth::FAILED, 0.42f, 0.91f, 0.0f)
                                  : color("yellow", MapHealth::SUSPECT, 0.88f, 0.91f, 0.002f);
  *h.add_colors() = color("blue", MapHealth::UNKNOWN, NAN, NAN, 1.0f);
  h.set_global_change(global);
  h.set_auto_relearn(!yellow_failed);
  h.set_relearn_count(yellow_failed ? 0 : 2);
  return h;
}

void send(TelemetryDecoder& decoder, const telemetry::Envelope& e, int64_t now_us) {
  static link::Sender sender(1, 1);
  static link::ChunkSplitter splitter(0, 0);
  std::string bytes;
  e.SerializeToString(&bytes);
  auto chunks = splitter.split(
      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()));
  for (const link::Tunnel& t : chunks.value())
    decoder.feed(sender.encode(t).bytes(), now_us);
}

TEST(MapHealthState, TheNewestEnvelopeReplacesTheLast) {
  VehicleState state;
  TelemetryDecoder decoder(state);
  EXPECT_FALSE(state.map_health) << "none before the robot sends one";
  telemetry::Envelope e;
  *e.mutable_map_health() = sample(true);
  send(decoder, e, 1000);
  ASSERT_TRUE(state.map_health);
  ASSERT_EQ(state.map_health->colors_size(), 3);
  EXPECT_EQ(state.map_health->colors(1).state(), MapHealth::FAILED);
  EXPECT_FALSE(state.map_health->auto_relearn());
  *e.mutable_map_health() = sample(false);
  send(decoder, e, 2000);
  EXPECT_EQ(state.map_health->colors(1).state(), MapHealth::SUSPECT);
  EXPECT_EQ(state.map_health->relearn_count(), 2U);
  EXPECT_EQ(state.envelopes, 2U);
}

TEST(MapHealthView, AnAlarmWhileAColourFailsOrTheLightChangedEverywhere) {
  EXPECT_FALSE(mapHealthAlarm(sample(false))) << "suspect is no alarm";
  EXPECT_EQ(mapHealthAlarm(sample(true)).value_or(""),
            "ALARM: yellow failed (share 0.42, baseline 0.91)");
  EXPECT_EQ(mapHealthAlarm(sample(true, true)).value_or(""),
            "ALARM: light changed everywhere; yellow failed");
  EXPECT_EQ(mapHealthAlarm(sample(false, true)).value_or(""), "ALARM: light changed everywhere");
  MapHealth two = sample(true);
  two.mutable_colors(0)->set_state(MapHealth::FAILED);
  EXPECT_EQ(mapHealthAlarm(two).value_or(""), "ALARM: pink, yellow failed");
  EXPECT_EQ(mapHealthLines(sample(true)), 5);
  EXPECT_EQ(mapHealthLines(sample(false)), 4);
}

TEST(MapHealthView, HeadingAndRowsSayStateShareBaselineAndP) {
  EXPECT_EQ(mapHealthHeading(sample(false)), "Map health  auto relearn on  relearnings 2");
  EXPECT_EQ(mapHealthHeading(sample(true)), "Map health  auto relearn OFF  relearnings 0");
  const MapHealth h = sample(true);
  EXPECT_EQ(mapHealthRow(h.colors(0)), "pink       healthy  share 0.93 / 0.95  p 0.41");
  EXPECT_EQ(mapHealthRow(h.colors(1)), "yellow     FAILED   share 0.42 / 0.91  p 0.00");
  EXPECT_EQ(mapHealthRow(h.colors(2)), "blue       unknown  share n/a / n/a  p 1.00");
}

TEST(MapHealthJson, TheVehicleCarriesItsLastMapHealth) {
  VehicleState state;
  EXPECT_EQ(vehicleJson(state).find("map_health"), std::string::npos);
  state.map_health = sample(true, true);
  const std::string json = vehicleJson(state);
  EXPECT_NE(json.find(R"("map_health":{"colors":[{"name":"pink","state":"HEALTHY","share":0.9)"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"({"name":"yellow","state":"FAILED","share":0.4)"), std::string::npos)
      << json;
  EXPECT_NE(json.find(R"({"name":"blue","state":"UNKNOWN","share":null,"baseline_share":null)"),
            std::string::npos)
      << json;
  EXPECT_NE(json.find(R"("global_change":true,"auto_relearn":false,"relearn_count":0})"),
            std::string::npos)
      << json;
  // Each envelope as it comes, by its body's name.
  Decoded d;
  telemetry::Envelope e;
  *e.mutable_map_health() = sample(false);
  d.message = e;
  EXPECT_NE(decodedJson(d).find(R"("msg":"MAP_HEALTH")"), std::string::npos) << decodedJson(d);
}

// What the firmware's own handler makes of the ground station's command.
struct ChangedSink final : telemetry::CommandSink {
  wire::CommandResult start() override { return wire::CommandResult::kDenied; }
  wire::CommandResult pause() override { return wire::CommandResult::kDenied; }
  wire::CommandResult resume() override { return wire::CommandResult::kDenied; }
  wire::CommandResult abort() override { return wire::CommandResult::kDenied; }
  wire::CommandResult relearnColor(int c) override {
    colors.push_back(c);
    return wire::CommandResult::kAccepted;
  }
  wire::CommandResult saveMap() override { return wire::CommandResult::kDenied; }
  std::vector<int> colors;
};

TEST(MapHealthCommand, RelearnChangedIsTheRelearnCommandWithMinusOne) {
  telemetry::testing::LoopbackPair pair;
  LinkFrameOut out(&pair.station());
  link::Sender ours(255, 190);
  CommandSender commands(ours, out);
  commands.send(Command::kRelearnChanged, 0);
  ASSERT_EQ(commands.history().size(), 1U);
  EXPECT_EQ(commands.history().back().label, "relearn changed");
  EXPECT_EQ(commands.history().back().id, wire::kCmdRelearnColor);
  EXPECT_EQ(commands.history().back().params[0], -1.0f);

  telemetry::CommandHandler handler(1, 1);
  ChangedSink sink;
  handler.setSink(&sink);
  link::FrameParser parser;
  std::array<uint8_t, 1024> buf;
  const size_t n = pair.robot().read(buf);
  std::optional<link::CommandAck> ack;
  parser.feed(std::span<const uint8_t>(buf.data(), n),
              [&](const link::FrameView& f) { ack = handler.handle(f); });
  ASSERT_TRUE(ack);
  EXPECT_EQ(ack->result, static_cast<uint8_t>(wire::CommandResult::kAccepted));
  EXPECT_EQ(sink.colors, (std::vector<int>{wire::kRelearnChanged}));
}

}  // namespace
}  // namespace autochroma::groundstation
