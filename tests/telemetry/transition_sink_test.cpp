// Telemetry hears of state changes through its own TransitionSink: each one
// becomes a Transition envelope with the names the app gave, and the
// HEARTBEAT's custom_mode follows the new state.
#include <gtest/gtest.h>

#include "telemetry/streamer.hpp"
#include "telemetry_test_support.hpp"

namespace autochroma::telemetry {
namespace {

TEST(TransitionSink, PublishesEveryTransitionWithItsNamesAndFollowsTheState) {
  testing::LoopbackPair pair;
  hal::ManualClock clock(2'500'000);
  Telemetry robot(pair.robot(), clock, {});
  testing::Station station;
  robot.setStateId(1, true);
  robot.transitions().onTransition({.from_state = 1,
                                    .to_state = 7,
                                    .event = 3,
                                    .from_name = "Idle",
                                    .to_name = "Searching",
                                    .event_name = "Start",
                                    .to_path = "Learning > Searching"});
  telemetry::StateTransition unnamed;
  unnamed.from_state = 7;
  unnamed.to_state = 9;
  unnamed.event = 4;
  robot.transitions().onTransition(unnamed);
  robot.sendHeartbeatNow();
  robot.poll();
  station.drain(pair.station());
  std::vector<Transition> got;
  for (const Envelope& e : station.envelopes)
    if (e.has_transition()) got.push_back(e.transition());
  ASSERT_EQ(got.size(), 2U);
  EXPECT_EQ(got[0].from_state(), 1U);
  EXPECT_EQ(got[0].to_state(), 7U);
  EXPECT_EQ(got[0].event(), 3U);
  EXPECT_EQ(got[0].from_name(), "Idle");
  EXPECT_EQ(got[0].to_name(), "Searching");
  EXPECT_EQ(got[0].event_name(), "Start");
  EXPECT_EQ(got[0].to_path(), "Learning > Searching");
  EXPECT_DOUBLE_EQ(got[0].time_s(), 2.5);
  EXPECT_EQ(got[1].to_state(), 9U);
  EXPECT_TRUE(got[1].to_name().empty());
  const auto hbs = station.messages<link::Heartbeat>();
  ASSERT_FALSE(hbs.empty());
  EXPECT_EQ(hbs.back().custom_mode, 9U);
}

}  // namespace
}  // namespace autochroma::telemetry
