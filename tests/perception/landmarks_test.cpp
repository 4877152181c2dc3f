// The landmark table comes from the shapes and places of the world model's
// regions, not from their names.
#include "perception/landmarks.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "support/default_field.hpp"
#include "world/world_file.hpp"

namespace autochroma::perception {
namespace {

using autochroma::testing::defaultField;
using autochroma::testing::kBlue;
using autochroma::testing::kOrange;
using autochroma::testing::kPink;
using autochroma::testing::kYellow;

int landmarkIndex(const LandmarkTable& table, const std::string& name) {
  for (std::size_t i = 0; i < table.landmarks.size(); ++i) {
    if (table.landmarks[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

TEST(LandmarkTable, DefaultFieldHasFourBeaconsTwoGoalsAndTheBall) {
  const LandmarkTable table = buildLandmarkTable(defaultField());
  ASSERT_EQ(table.beacons.size(), 4U);
  ASSERT_EQ(table.goals.size(), 2U);
  ASSERT_EQ(table.balls.size(), 1U);
  ASSERT_EQ(table.landmarks.size(), 6U);

  // Pink over yellow stands at (-1.35, 1.95); yellow over pink at (-1.35, -1.95).
  const int py = landmarkIndex(table, "beacon_pink_yellow");
  const int yp = landmarkIndex(table, "beacon_yellow_pink");
  const int pb = landmarkIndex(table, "beacon_pink_blue");
  const int bp = landmarkIndex(table, "beacon_blue_pink");
  ASSERT_GE(py, 0);
  ASSERT_GE(yp, 0);
  ASSERT_GE(pb, 0);
  ASSERT_GE(bp, 0);
  EXPECT_DOUBLE_EQ(table.landmarks[static_cast<std::size_t>(py)].x_m, -1.35);
  EXPECT_DOUBLE_EQ(table.landmarks[static_cast<std::size_t>(py)].y_m, 1.95);
  EXPECT_DOUBLE_EQ(table.landmarks[static_cast<std::size_t>(yp)].y_m, -1.95);
  EXPECT_DOUBLE_EQ(table.landmarks[static_cast<std::size_t>(pb)].x_m, 1.35);
  EXPECT_DOUBLE_EQ(table.landmarks[static_cast<std::size_t>(bp)].y_m, -1.95);

  for (const BeaconSpec& b : table.beacons) {
    const auto& l = table.landmarks[static_cast<std::size_t>(b.landmark)];
    EXPECT_EQ(l.name.rfind("beacon_", 0), 0U) << l.name;
    EXPECT_DOUBLE_EQ(b.topZ(), 0.4);
    EXPECT_DOUBLE_EQ(b.boundaryZ(), 0.3);
    EXPECT_DOUBLE_EQ(b.bottomZ(), 0.2);
    EXPECT_DOUBLE_EQ(b.width_m, 0.1);
  }
  const BeaconSpec& spec_py = *std::find_if(table.beacons.begin(), table.beacons.end(),
                                            [&](const auto& b) { return b.landmark == py; });
  EXPECT_EQ(spec_py.top_color, kPink);
  EXPECT_EQ(spec_py.bottom_color, kYellow);

  const int goal_blue = landmarkIndex(table, "goal_blue");
  ASSERT_GE(goal_blue, 0);
  EXPECT_DOUBLE_EQ(table.landmarks[static_cast<std::size_t>(goal_blue)].x_m, 3.0);
  for (const GoalSpec& g : table.goals) {
    EXPECT_DOUBLE_EQ(g.width_m, 0.8);
    EXPECT_DOUBLE_EQ(g.height_m, 0.3);
  }
  EXPECT_EQ(table.balls[0].color, kOrange);
  EXPECT_DOUBLE_EQ(table.balls[0].diameter_m, 0.08);

  // Robots, lines, carpet and the shadow are left out, each with a reason.
  EXPECT_EQ(table.ignored.size(), 5U);
}

TEST(LandmarkTable, NamesDoNotMatterShapesDo) {
  planning::WorldModel w = defaultField();
  for (std::size_t i = 0; i < w.regions.size(); ++i)
    w.regions[i].object = "thing" + std::to_string(i);
  const LandmarkTable table = buildLandmarkTable(w);
  EXPECT_EQ(table.beacons.size(), 4U);
  EXPECT_EQ(table.goals.size(), 2U);
  EXPECT_EQ(table.balls.size(), 1U);
}

TEST(LandmarkTable, BandsThatDoNotTouchOrShareAColourAreNoBeacon) {
  planning::WorldModel w;
  w.colors = {"pink", "yellow", "blue"};
  w.regions = {
      {"a_top", kPink, 0.0, 1.0, 0.45, 0.1, 0.1, {}},  // 5 cm above its partner
      {"a_bottom", kYellow, 0.0, 1.0, 0.25, 0.1, 0.1, {}},
      {"b_top", kPink, 1.0, 1.0, 0.35, 0.1, 0.1, {}},  // one colour twice
      {"b_bottom", kPink, 1.0, 1.0, 0.25, 0.1, 0.1, {}},
      {"c_top", kPink, -1.0, 1.0, 0.35, 0.1, 0.1, {}},  // one band twice as wide
      {"c_bottom", kBlue, -1.0, 1.0, 0.25, 0.3, 0.1, {}},
  };
  const LandmarkTable table = buildLandmarkTable(w);
  EXPECT_TRUE(table.beacons.empty());
  EXPECT_TRUE(table.landmarks.empty());
  EXPECT_EQ(table.ignored.size(), 3U);
}

TEST(LandmarkTable, AmbiguousBeaconsAndGoalsAreDropped) {
  planning::WorldModel w = defaultField();
  // A second pink-over-yellow beacon and a second blue goal.
  w.regions.push_back({"x_top", kPink, 0.0, 1.95, 0.35, 0.1, 0.1, {}});
  w.regions.push_back({"x_bottom", kYellow, 0.0, 1.95, 0.25, 0.1, 0.1, {}});
  w.regions.push_back({"x_goal", kBlue, 3.0, 1.5, 0.15, 0.8, 0.3, {}});
  const LandmarkTable table = buildLandmarkTable(w);
  EXPECT_EQ(table.beacons.size(), 3U);
  EXPECT_EQ(table.goals.size(), 1U);
  EXPECT_EQ(landmarkIndex(table, "beacon_pink_yellow"), -1);
  EXPECT_EQ(landmarkIndex(table, "goal_blue"), -1);
  EXPECT_GE(landmarkIndex(table, "beacon_yellow_pink"), 0);
  EXPECT_GE(landmarkIndex(table, "goal_yellow"), 0);
  // Indices stay dense and consistent after the drop.
  for (const BeaconSpec& b : table.beacons)
    EXPECT_LT(b.landmark, static_cast<int>(table.landmarks.size()));
  for (const GoalSpec& g : table.goals)
    EXPECT_LT(g.landmark, static_cast<int>(table.landmarks.size()));
}

TEST(LandmarkTable, TheTopTwoRegionsOfAStackAreTheBands) {
  // Seed 000's beacons stand on a white pole: three regions in one place.
  planning::WorldModel w;
  w.colors = {"pink", "yellow", "blue", "white"};
  w.regions = {
      {"pole", 3, 0.0, 1.0, 0.1, 0.1, 0.2, {}},
      {"top", kPink, 0.0, 1.0, 0.35, 0.1, 0.1, {}},
      {"middle", kYellow, 0.0, 1.0, 0.25, 0.1, 0.1, {}},
      // Two bands that do not touch on a pole: no beacon.
      {"pole2", 3, 1.0, 1.0, 0.1, 0.1, 0.2, {}},
      {"top2", kPink, 1.0, 1.0, 0.45, 0.1, 0.1, {}},
      {"middle2", kBlue, 1.0, 1.0, 0.25, 0.1, 0.1, {}},
  };
  const LandmarkTable table = buildLandmarkTable(w);
  ASSERT_EQ(table.beacons.size(), 1U);
  EXPECT_EQ(table.beacons[0].top_color, kPink);
  EXPECT_EQ(table.beacons[0].bottom_color, kYellow);
  EXPECT_DOUBLE_EQ(table.beacons[0].bottomZ(), 0.2);
  EXPECT_EQ(landmarkIndex(table, "beacon_pink_yellow"), 0);
  EXPECT_EQ(table.ignored.size(), 2U);  // the first pole, and the second stack
}

TEST(LandmarkTable, FloorColoursAreCollected) {
  const LandmarkTable table = buildLandmarkTable(defaultField());
  // White lines, the green carpet and the black shadow lie on the floor.
  EXPECT_EQ(table.floor_colors.size(), 3U);
  for (const int c :
       {autochroma::testing::kWhite, autochroma::testing::kGreen, autochroma::testing::kBlack}) {
    EXPECT_NE(std::find(table.floor_colors.begin(), table.floor_colors.end(), c),
              table.floor_colors.end());
  }
}

TEST(LandmarkTable, LabWorldFileGivesTheSameTable) {
  const auto world = planning::loadWorld(AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto");
  // Whether the file parses is the world file tests' business.
  if (!world) GTEST_SKIP() << world.error();
  const LandmarkTable table = buildLandmarkTable(planning::toWorldModel(world.value()));
  EXPECT_EQ(table.beacons.size(), 4U);
  EXPECT_EQ(table.goals.size(), 2U);
  EXPECT_EQ(table.balls.size(), 1U);
  EXPECT_GE(landmarkIndex(table, "beacon_pink_yellow"), 0);
  EXPECT_GE(landmarkIndex(table, "goal_yellow"), 0);
}

}  // namespace
}  // namespace autochroma::perception
