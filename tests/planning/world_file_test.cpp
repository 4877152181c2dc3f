// World files: the lab world is the default field, and bad files are refused
// with errors that say where.
#include "planning/world_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "support/default_field.hpp"

namespace autochroma::planning {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::string kLab = std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/lab.textproto";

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

TEST(WorldFile, LabIsTheDefaultField) {
  const auto lab = loadWorld(kLab);
  ASSERT_TRUE(lab) << lab.error();
  const WorldModel loaded = toWorldModel(lab.value());
  const WorldModel expected = autochroma::testing::defaultField();
  EXPECT_EQ(loaded.colors, expected.colors);
  ASSERT_EQ(loaded.regions.size(), expected.regions.size());
  for (size_t i = 0; i < expected.regions.size(); ++i) {
    const CandidateRegion& a = loaded.regions[i];
    const CandidateRegion& b = expected.regions[i];
    EXPECT_EQ(a.object, b.object);
    EXPECT_EQ(a.color, b.color) << a.object;
    EXPECT_DOUBLE_EQ(a.x_m, b.x_m) << a.object;
    EXPECT_DOUBLE_EQ(a.z_m, b.z_m) << a.object;
    EXPECT_DOUBLE_EQ(a.width_m, b.width_m) << a.object;
    EXPECT_DOUBLE_EQ(a.height_m, b.height_m) << a.object;
    EXPECT_EQ(a.needs, b.needs) << a.object;
  }
  EXPECT_DOUBLE_EQ(loaded.bounds.x_max_m, 3.0);
  const hal::CameraIntrinsics camera = cameraIntrinsics(lab.value());
  EXPECT_EQ(camera.width_px, 208);
  EXPECT_NEAR(camera.fov_horizontal_rad, 56.9 * std::acos(-1.0) / 180, 1e-12);
  EXPECT_DOUBLE_EQ(cameraHeight(lab.value()), 0.18);
  EXPECT_EQ(lab.value().sim().appearance_size(), lab.value().objects_size());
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

}  // namespace
}  // namespace autochroma::planning
