// A world's lighting schedule evaluated at times of the sim clock: steps,
// ramps from the value in force, ramps cut short, ALL_LIGHT, the colour; the
// world under the light at t (lightingAt); schedules moved in time.
#include "sim/lighting_schedule.hpp"

#include <gtest/gtest.h>

#include <string>

#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

constexpr const char* kWorld = R"(name: "lit"
colors: "green"
field { x_min_m: -1 x_max_m: 1 y_min_m: -1 y_max_m: 1 }
objects { label: "carpet" color: "green" geometry: PLANE width_m: 2 height_m: 2 }
sim {
  ambient: 0.5
  lights { position { x_m: -0.5 z_m: 2 } intensity: 0.4 }
  lights { position { x_m: 0.5 z_m: 2 } intensity: 0.8 }
  SCHEDULE
}
)";

world::World worldWith(const std::string& schedule) {
  std::string text = kWorld;
  text.replace(text.find("SCHEDULE"), 8, schedule);
  auto w = planning::parseWorld(text, "lit");
  EXPECT_TRUE(w) << w.error();
  return w ? std::move(w).value() : world::World{};
}

// Lamp 1 off at 2 s; the colour warms over 4 s from 4 s; from 10 s every
// lamp and the ambient light fade to half over 10 s, but at 15 s the
// ambient light steps back to its own.
constexpr const char* kSchedule = R"(
  lighting_schedule { at_s: 2 target: LAMP lamp: 1 factor: 0 }
  lighting_schedule { at_s: 4 ramp_s: 4 illuminant_gain { r: 1.2 b: 0.8 } }
  lighting_schedule { at_s: 10 target: ALL_LIGHT factor: 0.5 ramp_s: 10 }
  lighting_schedule { at_s: 15 target: AMBIENT factor: 1 }
)";

TEST(LightingSchedule, StepsRampsAndTheColourAtTimesOfTheSimClock) {
  const LightingSchedule schedule(worldWith(kSchedule));
  ASSERT_FALSE(schedule.empty());
  const LightingState start = schedule.at(0);
  EXPECT_EQ(start.lamps, (std::vector<float>{1, 1}));
  EXPECT_TRUE(start.unchanged());
  EXPECT_EQ(schedule.at(1.999).lamp(1), 1.0F);
  EXPECT_EQ(schedule.at(2.0).lamp(1), 0.0F);
  EXPECT_EQ(schedule.at(2.0).lamp(0), 1.0F);

  const LightingState warming = schedule.at(6);
  EXPECT_FLOAT_EQ(warming.illuminant[0], 1.1F);
  EXPECT_FLOAT_EQ(warming.illuminant[1], 1.0F);  // an absent channel: the world's own
  EXPECT_FLOAT_EQ(warming.illuminant[2], 0.9F);
  EXPECT_FLOAT_EQ(schedule.at(8).illuminant[0], 1.2F);
  EXPECT_FLOAT_EQ(schedule.at(100).illuminant[2], 0.8F);

  // Halfway through the fade each light is halfway from where it was.
  const LightingState fading = schedule.at(14);
  EXPECT_FLOAT_EQ(fading.lamp(0), 1.0F - 0.5F * 0.4F);
  EXPECT_FLOAT_EQ(fading.lamp(1), 0.0F + 0.5F * 0.4F);  // from off, up to half
  EXPECT_FLOAT_EQ(fading.ambient, 0.8F);
  EXPECT_FLOAT_EQ(schedule.at(15).ambient, 1.0F);
  const LightingState after = schedule.at(25);
  EXPECT_FLOAT_EQ(after.lamp(0), 0.5F);
  EXPECT_FLOAT_EQ(after.lamp(1), 0.5F);
  EXPECT_FLOAT_EQ(after.ambient, 1.0F);
}

TEST(LightingSchedule, ALaterEventCutsARampShortAndStartsWhereItHadGot) {
  const LightingSchedule schedule(
      worldWith("lighting_schedule { at_s: 0 target: LAMP lamp: 0 factor: 0 ramp_s: 10 }"
                "lighting_schedule { at_s: 4 target: LAMP lamp: 0 factor: 1 ramp_s: 2 }"));
  EXPECT_FLOAT_EQ(schedule.at(2).lamp(0), 0.8F);
  EXPECT_FLOAT_EQ(schedule.at(4).lamp(0), 0.6F);
  EXPECT_FLOAT_EQ(schedule.at(5).lamp(0), 0.8F);
  EXPECT_FLOAT_EQ(schedule.at(6).lamp(0), 1.0F);
  EXPECT_FLOAT_EQ(schedule.at(9).lamp(0), 1.0F);
  // At equal times the later event in the file applies last.
  const LightingSchedule same_time(
      worldWith("lighting_schedule { at_s: 3 target: ALL_LAMPS factor: 0.5 }"
                "lighting_schedule { at_s: 3 target: LAMP lamp: 1 factor: 0 }"));
  EXPECT_EQ(same_time.at(3).lamps, (std::vector<float>{0.5F, 0.0F}));
  EXPECT_TRUE(LightingSchedule(worldWith("")).empty());
  EXPECT_TRUE(LightingSchedule(worldWith("")).at(5).unchanged());
}

TEST(LightingAt, TheWorldUnderTheLightInForceWithoutItsSchedule) {
  const world::World w = worldWith(kSchedule);
  const world::World dusk = lightingAt(w, 14);
  EXPECT_EQ(dusk.sim().lighting_schedule_size(), 0);
  EXPECT_DOUBLE_EQ(dusk.sim().lights(0).intensity(), 0.4 * 0.8);
  EXPECT_DOUBLE_EQ(dusk.sim().lights(1).intensity(), 0.8 * 0.2);
  EXPECT_DOUBLE_EQ(dusk.sim().ambient(), 0.5 * 0.8);
  EXPECT_DOUBLE_EQ(dusk.sim().illuminant_gain().r(), 1.2);
  EXPECT_FALSE(dusk.sim().illuminant_gain().has_g());  // unchanged: left absent
  EXPECT_DOUBLE_EQ(dusk.sim().illuminant_gain().b(), 0.8);
  EXPECT_EQ(dusk.name(), w.name());
  EXPECT_EQ(dusk.objects_size(), w.objects_size());

  // Before the first event: the world itself, but for the schedule.
  world::World own = w;
  own.mutable_sim()->clear_lighting_schedule();
  EXPECT_EQ(lightingAt(w, 1).SerializeAsString(), own.SerializeAsString());
}

TEST(LightingAt, SchedulesMoveInTimeKeepingTheirGaps) {
  const world::World w = worldWith(kSchedule);
  EXPECT_EQ(scheduleStart(w), 2.0);
  EXPECT_FALSE(scheduleStart(worldWith("")).has_value());
  const world::World later = withScheduleShifted(w, 100);
  EXPECT_EQ(scheduleStart(later), 102.0);
  EXPECT_DOUBLE_EQ(later.sim().lighting_schedule(3).at_s(), 115.0);
  EXPECT_EQ(LightingSchedule(later).at(114).lamps, LightingSchedule(w).at(14).lamps);
  const world::World at_50 = withScheduleStartingAt(w, 50);
  EXPECT_DOUBLE_EQ(at_50.sim().lighting_schedule(0).at_s(), 50.0);
  EXPECT_DOUBLE_EQ(at_50.sim().lighting_schedule(2).at_s(), 58.0);
  // The shifted world is still a valid world file.
  EXPECT_TRUE(planning::parseWorld(at_50.DebugString(), "shifted"));
  const world::World none = worldWith("");
  EXPECT_EQ(withScheduleStartingAt(none, 50).SerializeAsString(), none.SerializeAsString());
}

}  // namespace
}  // namespace autochroma::sim
