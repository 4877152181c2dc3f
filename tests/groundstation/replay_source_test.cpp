// Replay on the tlog's timestamps under a manual clock: speed, pause, and a
// seek back that restarts the aggregate from the first record.
#include "groundstation/replay_source.hpp"

#include <gtest/gtest.h>

#include "link/sender.hpp"

namespace autochroma::groundstation {
namespace {

// Ten heartbeats, one per second of log time, custom_mode = their number.
link::TlogContents tenSeconds() {
  link::Sender sender(1, 1);
  std::vector<uint8_t> bytes;
  for (uint32_t i = 0; i < 10; ++i) {
    const auto f = sender.encode(link::Heartbeat{.custom_mode = i});
    link::appendTlogRecord(bytes, 1'700'000'000'000'000 + i * 1'000'000ULL, f.bytes());
  }
  return link::parseTlog(bytes, "test").value();
}

TEST(ReplaySource, RecordsComeOutOnTheirTimestampsTimesTheSpeed) {
  hal::ManualClock wall;
  ReplaySource replay(tenSeconds(), "t.tlog", wall);
  VehicleState state;
  TelemetryDecoder decoder(state);
  replay.pump(decoder);
  EXPECT_EQ(state.heartbeats, 1u);  // the first, at position 0
  wall.advanceSeconds(2.5);
  replay.pump(decoder);
  EXPECT_EQ(state.state_id, 2u);
  replay.setSpeed(2.0);
  wall.advanceSeconds(2.0);  // 4 s of log
  replay.pump(decoder);
  EXPECT_EQ(state.state_id, 6u);
  replay.setSpeed(50);  // clamped to x10
  EXPECT_EQ(replay.speed(), ReplaySource::kMaxSpeed);
  wall.advanceSeconds(10);
  replay.pump(decoder);
  EXPECT_EQ(state.state_id, 9u);
  EXPECT_TRUE(replay.finished());
}

TEST(ReplaySource, PauseHoldsThePosition) {
  hal::ManualClock wall;
  ReplaySource replay(tenSeconds(), "t.tlog", wall);
  VehicleState state;
  TelemetryDecoder decoder(state);
  replay.setPaused(true);
  wall.advanceSeconds(5);
  replay.pump(decoder);
  EXPECT_EQ(replay.positionUs(), 0);
  replay.setPaused(false);
  wall.advanceSeconds(1);
  replay.pump(decoder);
  EXPECT_EQ(state.state_id, 1u);
}

TEST(ReplaySource, SeekingBackAsksForARestartAndReplaysFromTheStart) {
  hal::ManualClock wall;
  ReplaySource replay(tenSeconds(), "t.tlog", wall);
  auto state = std::make_unique<VehicleState>();
  auto decoder = std::make_unique<TelemetryDecoder>(*state);
  replay.seek(6'000'000);
  replay.pump(*decoder);
  EXPECT_EQ(state->state_id, 6u);
  EXPECT_FALSE(replay.needsRestart());
  replay.seek(-4'000'000);
  ASSERT_TRUE(replay.needsRestart());
  state = std::make_unique<VehicleState>();
  decoder = std::make_unique<TelemetryDecoder>(*state);
  replay.restarted();
  replay.pump(*decoder);
  EXPECT_EQ(state->state_id, 2u);
  EXPECT_EQ(state->heartbeats, 3u);
}

}  // namespace
}  // namespace autochroma::groundstation
