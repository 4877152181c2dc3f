// World and config files: bad files are refused with one-line errors that say
// where (file:line:column, or the field and object), and configs move objects
// with their parts. The shipped worlds are tested in worlds_test.cpp.
#include "world/world_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace autochroma::planning {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

// A small valid world to break in the tests below.
constexpr const char* kSmall = R"(name: "small"
colors: "green"
colors: "orange"
field { x_min_m: -1 x_max_m: 1 y_min_m: -1 y_max_m: 1 }
objects {
  label: "carpet" color: "green" geometry: PLANE
  width_m: 2 height_m: 2
}
objects {
  label: "ball" color: "orange" geometry: SPHERE
  width_m: 0.08 depth_m: 0.08 height_m: 0.08
  position { x_m: 0.5 z_m: 0.04 }
  needs: "green"
}
)";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string errorOf(const std::string& text) {
  const auto w = parseWorld(text, "w.textproto");
  return w ? "" : w.error();
}

TEST(WorldFile, SmallWorldLoadsWithDefaults) {
  const auto w = parseWorld(kSmall, "small");
  ASSERT_TRUE(w) << w.error();
  EXPECT_EQ(cameraIntrinsics(w.value()).height_px, 160);  // ERS-7 default
  EXPECT_DOUBLE_EQ(startPose(w.value()).x_m, 0.0);
  EXPECT_EQ(toWorldModel(w.value()).regions[1].needs, std::vector<ColorIndex>{0});
}

TEST(WorldFile, SyntaxErrorsNameFileLineAndColumn) {
  // Line 5 is the first objects {; break the label's quoting on line 6.
  const std::string broken = with(kSmall, "label: \"carpet\"", "label: carpet\"");
  EXPECT_THAT(errorOf(broken), StartsWith("w.textproto:6:"));
  EXPECT_THAT(errorOf(with(kSmall, "width_m: 2 height_m: 2", "width_m: 2 heigth_m: 2")),
              AllOf(StartsWith("w.textproto:7:"), HasSubstr("heigth_m")));
  EXPECT_THAT(errorOf(with(kSmall, "width_m: 2 ", "width_m: two ")), StartsWith("w.textproto:7:"));
  // protobuf reports an unknown enum value at the token after it (line 7).
  EXPECT_THAT(errorOf(with(kSmall, "geometry: PLANE", "geometry: DISC")),
              AllOf(StartsWith("w.textproto:7:"), HasSubstr("DISC")));
  EXPECT_THAT(errorOf(std::string(kSmall) + "objects {"), StartsWith("w.textproto:"));
}

TEST(WorldFile, SemanticErrorsNameTheField) {
  EXPECT_THAT(errorOf(with(kSmall, "color: \"orange\"", "color: \"orang\"")),
              AllOf(StartsWith("w.textproto: objects[1] \"ball\""), HasSubstr("\"orang\"")));
  EXPECT_THAT(errorOf(with(kSmall, "label: \"ball\"", "label: \"carpet\"")),
              HasSubstr("objects[1] \"carpet\": label repeated"));
  EXPECT_THAT(errorOf(with(kSmall, "needs: \"green\"", "needs: \"grey\"")),
              HasSubstr("needs \"grey\""));
  EXPECT_THAT(errorOf(with(kSmall, "needs: \"green\"", "needs: \"orange\"")),
              HasSubstr("needs its own colour"));
  EXPECT_THAT(errorOf(with(kSmall, " geometry: SPHERE", "")), HasSubstr("geometry is missing"));
  EXPECT_THAT(errorOf(with(kSmall, "width_m: 0.08 ", "width_m: -0.08 ")),
              HasSubstr("objects[1] \"ball\": width_m"));
  EXPECT_THAT(errorOf(with(kSmall, "x_max_m: 1 ", "x_max_m: -2 ")), HasSubstr("field:"));
  EXPECT_THAT(errorOf(std::string(kSmall) + "start { x_m: 5 }\n"), HasSubstr("start: outside"));
  EXPECT_THAT(errorOf(with(kSmall, "colors: \"orange\"", "colors: \"green\"")),
              HasSubstr("colors[1] \"green\": repeated"));
  EXPECT_THAT(errorOf(with(kSmall, "colors: \"orange\"", "colors: \"Orange\"")),
              HasSubstr("colors[1] \"Orange\""));
  EXPECT_THAT(errorOf(std::string(kSmall) + "camera { fov_horizontal_deg: 200 }\n"),
              HasSubstr("camera:"));
  EXPECT_THAT(errorOf(std::string(kSmall) + "sim { appearance { object: \"goal\" } }\n"),
              HasSubstr("sim.appearance[0]: object \"goal\""));
  EXPECT_THAT(errorOf("name: \"empty\"\n"), HasSubstr("colors:"));
}

TEST(WorldFile, MissingFileNamesThePath) {
  const auto w = loadWorld("/nonexistent/world.textproto");
  ASSERT_FALSE(w);
  EXPECT_THAT(w.error(), HasSubstr("/nonexistent/world.textproto"));
}

TEST(WorldFile, HorizonAndLocalizationColoursHaveDefaults) {
  const auto w = parseWorld(std::string(kSmall) + "localization_colors: \"green\"\n", "small");
  ASSERT_TRUE(w) << w.error();
  EXPECT_DOUBLE_EQ(horizonHeight(w.value()), 0.6);
  EXPECT_EQ(w.value().localization_colors_size(), 1);
}

// One mutation of the small world each, and the message it must give.
struct BadField {
  std::string from;  // replaced by `to`; empty: `to` is appended
  std::string to;
  std::string message;
};

TEST(WorldFile, NewFieldsAreValidatedWithTheirNames) {
  const std::vector<BadField> cases = {
      {"",
       "sim { lights { position { z_m: 2 } intensity: 1 } lights { intensity: 1 }"
       " lights { intensity: -1 } }",
       "w.textproto: sim.lights[2].intensity: must be >= 0"},
      {"", "localization_colors: \"green\" localization_colors: \"pnk\"",
       "w.textproto: localization_colors[1] \"pnk\": not one of colors"},
      {"", "localization_colors: \"green\" localization_colors: \"green\"",
       "localization_colors[1] \"green\": repeated"},
      {"", "sim { appearance { object: \"ball\" shininess: -1 } }",
       "sim.appearance[0].shininess: must be in [0, 10000]"},
      {"", "sim { appearance { object: \"ball\" contrast: 1.5 } }",
       "sim.appearance[0].contrast: must be in [0, 1]"},
      {"", "sim { appearance { object: \"ball\" shades: 100 } }",
       "sim.appearance[0].shades: must be in [0, 64]"},
      {"", "sim { appearance { object: \"ball\" specular: 2 } }",
       "sim.appearance[0].specular: must be in [0, 1]"},
      {"", "sim { appearance { object: \"ball\" texture_scale_m: -0.1 } }",
       "sim.appearance[0].texture_scale_m: must be in [0, 100]"},
      {"", "sim { appearance { object: \"ball\" albedo { r: 300 } } }",
       "sim.appearance[0].albedo.r: must be in [0, 255]"},
      {"", "sim { appearance { object: \"ball\" texture_albedo { b: -1 } } }",
       "sim.appearance[0].texture_albedo.b: must be in [0, 255]"},
      {"", "sim { appearance { object: \"ball\" } appearance { object: \"ball\" } }",
       "sim.appearance[1]: object \"ball\" already has sim.appearance[0]"},
      {"", "sim { floor { object: \"carpet\" } }", "sim.floor.object: must be empty"},
      {"", "sim { room { contrast: -1 } }", "sim.room.contrast: must be in [0, 1]"},
      {"", "sim { ambient: -0.1 }", "sim.ambient: must be >= 0"},
      {"", "sim { exposure: -1 }", "sim.exposure: must be >= 0"},
      {"", "sim { noise_sigma: -3 }", "sim.noise_sigma: must be >= 0"},
      {"", "sim { slippage: 1.5 }", "sim.slippage: must be in [0, 1]"},
      {"", "sim { vignetting: -0.1 }", "sim.vignetting: must be in [0, 1]"},
      {"", "sim { odometry_noise: -1 }", "sim.odometry_noise: must be >= 0"},
      {"", "sim { head_jitter_deg: -1 }", "sim.head_jitter_deg: must be >= 0"},
      {"", "sim { ambient: nan }", "sim.ambient: must be a finite number"},
      {"", "sim { room_height_m: -1 }", "sim.room_height_m: must be >= 0"},
      {"", "sim { room_bounds { x_min_m: -0.5 x_max_m: 2 y_min_m: -2 y_max_m: 2 } }",
       "sim.room_bounds: must contain the field"},
      {"", "sim { room_bounds { x_min_m: 2 x_max_m: -2 } }", "sim.room_bounds: finite x_min_m"},
      {"", "sim { lights { position { z_m: 3 } intensity: 1 } }",
       "sim.lights[0].position: outside the room"},
      {"", "sim { lights { kind: TUBE intensity: 1 } }",
       "sim.lights[0].length_m: a TUBE needs a length > 0"},
      {"", "sim { lights { falloff_m: -1 } }", "sim.lights[0].falloff_m: must be >= 0"},
      {"", "horizon_m: -0.1", "w.textproto: horizon_m: must be >= 0"},
      {"", "test_views { x_m: 5 }", "w.textproto: test_views[0]: outside the field at (5, 0)"},
      {"", "test_views { } test_points { x_m: 0.5 }",
       "w.textproto: test_points[0]: inside objects[1] \"ball\" at (0.5, 0)"},
      {"", "start { x_m: 0.51 y_m: 0.01 }", "start: inside objects[1] \"ball\" at (0.51, 0.01)"},
      {"", "start { theta_deg: inf }", "start.theta_deg: must be a finite number"},
      {"x_m: 0.5 z_m: 0.04", "x_m: 1.97 z_m: 0.04", "objects[1] \"ball\": outside the room"},
      {"x_m: 0.5 z_m: 0.04", "x_m: 0.5 z_m: 0.03", "objects[1] \"ball\": reaches below the floor"},
      {"x_m: 0.5 z_m: 0.04", "x_m: 0.5 z_m: 3", "objects[1] \"ball\": above the room's ceiling"},
      {"x_m: 0.5 z_m: 0.04", "x_m: inf z_m: 0.04",
       "objects[1] \"ball\": position.x_m: must be a finite number"},
      {"width_m: 2 height_m: 2", "width_m: 2 height_m: 2 position { z_m: 0.1 }",
       "objects[0] \"carpet\": a PLANE lies on the floor, position.z_m must be 0"},
      {"needs: \"green\"", "part_of: \"pole\"",
       "objects[1] \"ball\": part_of \"pole\" is not an object"},
      {"needs: \"green\"", "part_of: \"ball\"", "objects[1] \"ball\": part_of itself"},
      {"needs: \"green\"",
       "part_of: \"carpet\" } objects { label: \"line\" color: \"green\""
       " geometry: PLANE width_m: 1 height_m: 1 part_of: \"ball\"",
       "objects[2] \"line\": part_of \"ball\", which is itself part of \"carpet\""},
  };
  for (const BadField& c : cases) {
    const std::string text =
        c.from.empty() ? std::string(kSmall) + c.to + "\n" : with(kSmall, c.from, c.to);
    EXPECT_THAT(errorOf(text), HasSubstr(c.message)) << c.to;
    EXPECT_EQ(errorOf(text).find('\n'), std::string::npos) << "one line: " << c.to;
  }
}

// A base for configs: a pole with a band and a cap on it, and the ball.
constexpr const char* kPoles = R"(name: "poles"
colors: "white"
colors: "pink"
colors: "orange"
field { x_min_m: -2 x_max_m: 2 y_min_m: -1 y_max_m: 1 }
objects {
  label: "pole" color: "white" geometry: CYLINDER
  width_m: 0.1 height_m: 0.2 position { x_m: 1 y_m: 0.5 z_m: 0.1 }
}
objects {
  label: "band" color: "pink" geometry: CYLINDER part_of: "pole"
  width_m: 0.1 height_m: 0.1 position { x_m: 1 y_m: 0.5 z_m: 0.25 }
}
objects {
  label: "flag" color: "pink" geometry: BOX part_of: "pole"
  width_m: 0.1 depth_m: 0.02 height_m: 0.05 position { x_m: 1.1 y_m: 0.5 z_m: 0.325 }
}
objects {
  label: "ball" color: "orange" geometry: SPHERE
  width_m: 0.08 height_m: 0.08 position { x_m: 0.5 z_m: 0.04 }
}
)";

world::World poles() {
  auto w = parseWorld(kPoles, "poles.textproto");
  EXPECT_TRUE(w) << w.error();
  return w ? w.value() : world::World{};
}

std::string configErrorOf(const std::string& text) {
  const auto c = parseConfig(text, "c.textproto");
  if (!c) return c.error();
  const auto w = applyConfig(poles(), c.value(), "c.textproto");
  return w ? "" : w.error();
}

const world::Object& object(const world::World& w, const std::string& label) {
  for (const world::Object& o : w.objects()) {
    if (o.label() == label) return o;
  }
  ADD_FAILURE() << label;
  return w.objects(0);
}

TEST(ConfigFile, PlacementsMoveObjectsWithTheirParts) {
  const auto c = parseConfig(R"(name: "moved" base: "poles.textproto"
start { x_m: -1.5 y_m: 0.5 theta_deg: 90 }
placements { object: "pole" position { x_m: -1 y_m: -0.5 z_m: 0.1 } yaw_deg: 90 }
placements { object: "ball" position { x_m: 1.5 z_m: 0.04 } }
why: "a test")",
                             "c.textproto");
  ASSERT_TRUE(c) << c.error();
  const auto w = applyConfig(poles(), c.value(), "c.textproto");
  ASSERT_TRUE(w) << w.error();
  EXPECT_EQ(w.value().name(), "moved");
  EXPECT_DOUBLE_EQ(w.value().start().x_m(), -1.5);
  EXPECT_DOUBLE_EQ(w.value().start().theta_deg(), 90);
  EXPECT_DOUBLE_EQ(object(w.value(), "ball").position().x_m(), 1.5);
  const world::Object& band = object(w.value(), "band");
  EXPECT_NEAR(band.position().x_m(), -1, 1e-12);
  EXPECT_NEAR(band.position().y_m(), -0.5, 1e-12);
  EXPECT_NEAR(band.position().z_m(), 0.25, 1e-12);
  // The flag, 10 cm along +x of the pole, turns with it to 10 cm along +y.
  const world::Object& flag = object(w.value(), "flag");
  EXPECT_NEAR(flag.position().x_m(), -1, 1e-12);
  EXPECT_NEAR(flag.position().y_m(), -0.4, 1e-12);
  EXPECT_NEAR(flag.yaw_deg(), 90, 1e-12);
  // A part placed on its own moves alone; no start keeps the base's.
  const auto alone = applyConfig(poles(),
                                 parseConfig(R"(name: "alone" base: "b"
placements { object: "band" position { y_m: -0.5 z_m: 0.05 } })",
                                             "c.textproto")
                                     .value(),
                                 "c.textproto");
  ASSERT_TRUE(alone) << alone.error();
  EXPECT_DOUBLE_EQ(object(alone.value(), "pole").position().x_m(), 1);
  EXPECT_DOUBLE_EQ(object(alone.value(), "band").position().x_m(), 0);
  EXPECT_DOUBLE_EQ(alone.value().start().x_m(), 0);
}

TEST(ConfigFile, BadConfigsNameTheFileAndThePlacement) {
  EXPECT_THAT(configErrorOf("name: \"c\"\nbase: \"b\"\nplacements { object: ball }\n"),
              StartsWith("c.textproto:3:"));
  EXPECT_THAT(configErrorOf("name: \"c\"\nbase: \"b\"\nstart { x_m: 1 }\nwhy: 3 4\n"),
              StartsWith("c.textproto:4:"));
  EXPECT_THAT(configErrorOf("name: \"c\" base: \"b\" placement { }"),
              AllOf(StartsWith("c.textproto:1:"), HasSubstr("placement")));
  EXPECT_EQ(configErrorOf("base: \"b\""), "c.textproto: name \"\": not a name of [a-z0-9_-]");
  EXPECT_EQ(configErrorOf("name: \"c\""), "c.textproto: base: the world file is missing");
  EXPECT_EQ(configErrorOf("name: \"c\" base: \"b\" placements { }"),
            "c.textproto: placements[0]: object is missing");
  EXPECT_EQ(configErrorOf("name: \"c\" base: \"b\" placements { object: \"ball\" }"
                          " placements { object: \"bal\" }"),
            "c.textproto: placements[1]: object \"bal\" is not in the base world");
  EXPECT_EQ(configErrorOf("name: \"c\" base: \"b\" placements { object: \"ball\" }"
                          " placements { object: \"ball\" }"),
            "c.textproto: placements[1]: object \"ball\" is placed already by placements[0]");
  EXPECT_THAT(configErrorOf("name: \"c\" base: \"b\""
                            " placements { object: \"ball\" position { x_m: nan } }"),
              HasSubstr("c.textproto: placements[0].position.x_m: must be a finite number"));
  // The world is checked again with the placements applied.
  EXPECT_THAT(
      configErrorOf("name: \"c\" base: \"b\" placements { object: \"pole\""
                    " position { x_m: 2.99 y_m: 0.5 z_m: 0.1 } }"),
      StartsWith("c.textproto: with its placements, objects[0] \"pole\": outside the room"));
  EXPECT_THAT(configErrorOf("name: \"c\" base: \"b\" placements { object: \"pole\""
                            " position { x_m: 1 y_m: 0.5 } }"),
              HasSubstr("objects[0] \"pole\": reaches below the floor"));
  EXPECT_EQ(configErrorOf("name: \"c\" base: \"b\" start { x_m: 3 }"),
            "c.textproto: with its placements, start: outside the field at (3, 0)");
  EXPECT_THAT(configErrorOf("name: \"c\" base: \"b\" start { x_m: 0.5 }"),
              HasSubstr("start: inside objects[3] \"ball\""));
}

// Writes `text` to `path`, making its directory.
void write(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::create_directories(path.parent_path());
  std::ofstream(path) << text;
}

TEST(ConfigFile, LoadsItsBaseRelativeToItsOwnDirectory) {
  const std::filesystem::path dir =
      std::filesystem::path(::testing::TempDir()) / "autochroma_config_test";
  std::filesystem::remove_all(dir);
  write(dir / "worlds" / "poles.textproto", kPoles);
  const std::string config = (dir / "worlds" / "configs" / "c.textproto").string();
  write(config,
        "name: \"ball-moved\"\nbase: \"../poles.textproto\"\n"
        "placements { object: \"ball\" position { x_m: -1 z_m: 0.04 } }\n");
  const auto w = loadConfig(config);
  ASSERT_TRUE(w) << w.error();
  EXPECT_EQ(w.value().name(), "ball-moved");
  EXPECT_DOUBLE_EQ(object(w.value(), "ball").position().x_m(), -1);

  write(config, "name: \"c\"\nbase: \"../nowhere.textproto\"\n");
  const auto missing = loadConfig(config);
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error(), AllOf(StartsWith(config + ": base \"../nowhere.textproto\": "),
                                     HasSubstr((dir / "worlds" / "nowhere.textproto").string())));

  write(dir / "worlds" / "broken.textproto", "name: \"broken\"\ncolors: pink\n");
  write(config, "name: \"c\"\nbase: \"../broken.textproto\"\n");
  const auto broken = loadConfig(config);
  ASSERT_FALSE(broken);
  EXPECT_THAT(broken.error(), HasSubstr((dir / "worlds" / "broken.textproto").string() + ":2:"));

  write(config, "name: \"c\"\nbase: \"../poles.textproto\"\nplacements { object: \"cap\" }\n");
  const auto unknown = loadConfig(config);
  ASSERT_FALSE(unknown);
  EXPECT_EQ(unknown.error(), config + ": placements[0]: object \"cap\" is not in the base world");
  EXPECT_THAT(loadConfig((dir / "none.textproto").string()).error(), HasSubstr("none.textproto"));
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma::planning
