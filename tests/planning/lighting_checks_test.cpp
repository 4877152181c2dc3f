// sim.lighting_schedule's checks: a malformed schedule is refused with one
// line that names the event and its field; good schedules load.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "world/world_file.hpp"

namespace autochroma::planning {
namespace {

using ::testing::HasSubstr;

// Two lamps, so that a lamp index and "every lamp" mean different things.
constexpr const char* kLit = R"(name: "lit"
colors: "green"
field { x_min_m: -1 x_max_m: 1 y_min_m: -1 y_max_m: 1 }
objects { label: "carpet" color: "green" geometry: PLANE width_m: 2 height_m: 2 }
sim {
  ambient: 0.5
  lights { position { x_m: -0.5 z_m: 2 } intensity: 0.4 }
  lights { position { x_m: 0.5 z_m: 2 } intensity: 0.4 }
)";

std::string errorOf(const std::string& schedule, const std::string& extra = "") {
  const std::string text = std::string(kLit) + schedule + "\n}\n" + extra;
  const auto w = parseWorld(text, "lit.textproto");
  return w ? "" : w.error();
}

TEST(LightingChecks, GoodSchedulesLoad) {
  EXPECT_EQ(errorOf(""), "");
  EXPECT_EQ(errorOf("lighting_schedule { at_s: 2 target: LAMP lamp: 1 factor: 0 }"
                    "lighting_schedule { at_s: 2 target: LAMP lamp: 0 factor: 0.5 ramp_s: 3 }"
                    "lighting_schedule { at_s: 4 target: ALL_LIGHT factor: 1.3 ramp_s: 60 }"
                    "lighting_schedule { at_s: 4 target: AMBIENT factor: 0.2 }"
                    "lighting_schedule { at_s: 5 illuminant_gain { r: 1.2 b: 0.8 } ramp_s: 9 }"
                    "lighting_schedule { at_s: 5 target: ALL_LAMPS factor: 1"
                    "                    illuminant_gain { g: 0.9 } }"),
            "");
}

struct Bad {
  std::string schedule;
  std::string message;
  std::string extra = "";
};

TEST(LightingChecks, MalformedEventsAreRefusedNamingTheEventAndField) {
  const std::string wheeled =
      "wheeled { omni { viewpoint_height_m: 0.8 } body_radius_m: 0.2 body_height_m: 0.3 }";
  const std::vector<Bad> cases = {
      {"lighting_schedule { at_s: -1 target: AMBIENT factor: 0.5 }",
       "lit.textproto: sim.lighting_schedule[0].at_s: must be >= 0"},
      {"lighting_schedule { at_s: nan target: AMBIENT factor: 0.5 }",
       "sim.lighting_schedule[0].at_s: must be a finite number"},
      {"lighting_schedule { at_s: 1 target: AMBIENT factor: 0.5 ramp_s: -2 }",
       "sim.lighting_schedule[0].ramp_s: must be >= 0"},
      {"lighting_schedule { at_s: 1 target: AMBIENT factor: 0.5 }"
       "lighting_schedule { at_s: 1 target: LAMP lamp: 1 factor: -0.1 }",
       "sim.lighting_schedule[1].factor: must be in [0, 10]"},
      {"lighting_schedule { at_s: 1 target: LAMP factor: nan }",
       "sim.lighting_schedule[0].factor: must be a finite number"},
      {"lighting_schedule { at_s: 1 illuminant_gain { g: -1 } }",
       "sim.lighting_schedule[0].illuminant_gain.g: must be in [0, 10]"},
      {"lighting_schedule { at_s: 1 illuminant_gain { b: inf } }",
       "sim.lighting_schedule[0].illuminant_gain.b: must be a finite number"},
      {"lighting_schedule { at_s: 1 target: LAMP lamp: 2 factor: 0 }",
       "sim.lighting_schedule[0].lamp: 2 is not a lamp (sim.lights has 2)"},
      {"lighting_schedule { at_s: 1 target: LAMP lamp: -1 factor: 0 }",
       "sim.lighting_schedule[0].lamp: -1 is not a lamp"},
      {"lighting_schedule { at_s: 1 target: AMBIENT lamp: 1 factor: 0 }",
       "sim.lighting_schedule[0].lamp: only a LAMP target names a lamp"},
      {"lighting_schedule { at_s: 1 factor: 0 }",
       "sim.lighting_schedule[0].target: a factor needs a target"},
      {"lighting_schedule { at_s: 1 target: ALL_LAMPS }",
       "sim.lighting_schedule[0].factor: missing"},
      {"lighting_schedule { at_s: 1 }", "sim.lighting_schedule[0]: changes nothing"},
      {"lighting_schedule { at_s: 1 target: 9 factor: 1 }",
       "sim.lighting_schedule[0].target: 9 is unknown"},
      // Out of order for one light: a lamp, the lamps through ALL_LAMPS, the
      // ambient through ALL_LIGHT, the colour.
      {"lighting_schedule { at_s: 5 target: LAMP lamp: 1 factor: 0 }"
       "lighting_schedule { at_s: 9 target: LAMP lamp: 0 factor: 0 }"
       "lighting_schedule { at_s: 3 target: LAMP lamp: 1 factor: 1 }",
       "sim.lighting_schedule[2].at_s: 3 s is before sim.lighting_schedule[0] (5 s) for "
       "sim.lights[1]; list each light's events in time order"},
      {"lighting_schedule { at_s: 5 target: LAMP lamp: 1 factor: 0 }"
       "lighting_schedule { at_s: 4 target: ALL_LAMPS factor: 1 }",
       "sim.lighting_schedule[1].at_s: 4 s is before sim.lighting_schedule[0] (5 s) for "
       "sim.lights[1]"},
      {"lighting_schedule { at_s: 5 target: ALL_LIGHT factor: 0.5 }"
       "lighting_schedule { at_s: 1 target: AMBIENT factor: 1 }",
       "sim.lighting_schedule[1].at_s: 1 s is before sim.lighting_schedule[0] (5 s) for "
       "sim.ambient"},
      {"lighting_schedule { at_s: 5 illuminant_gain { r: 1.2 } }"
       "lighting_schedule { at_s: 2 target: ALL_LIGHT factor: 1 illuminant_gain { r: 1 } }",
       "sim.lighting_schedule[1].at_s: 2 s is before sim.lighting_schedule[0] (5 s) for "
       "sim.illuminant_gain"},
  };
  for (const Bad& c : cases) {
    const std::string error = errorOf(c.schedule, c.extra);
    EXPECT_THAT(error, HasSubstr(c.message)) << c.schedule;
    EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << c.schedule;
  }
  // Different lights may be listed in any order among themselves, and a
  // wheeled world may dim its lamps.
  EXPECT_EQ(errorOf("lighting_schedule { at_s: 5 target: LAMP lamp: 1 factor: 0 }"
                    "lighting_schedule { at_s: 2 target: LAMP lamp: 0 factor: 0 }"
                    "lighting_schedule { at_s: 1 target: AMBIENT factor: 0.5 }"),
            "");
  EXPECT_EQ(errorOf("lighting_schedule { at_s: 1 target: ALL_LIGHT factor: 0.5 }", wheeled), "");
  // The omnidirectional camera renders the light's colour too (issue 28).
  EXPECT_EQ(errorOf("lighting_schedule { at_s: 1 illuminant_gain { r: 1.2 b: 0.8 } }", wheeled),
            "");
}

}  // namespace
}  // namespace autochroma::planning
