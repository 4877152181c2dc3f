// A walk that has lost its pose turns to look at two known landmarks in turn
// (Algorithm 1 line 7, "monitored using visual input and localization").
#include "perception/relocalisation.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "support/default_field.hpp"

namespace autochroma::perception {
namespace {

using autochroma::testing::kBlue;
using autochroma::testing::kPink;
using autochroma::testing::kYellow;

constexpr int64_t kMs = 1000;

localization::PoseEstimate lost(double x, double y, double theta, double spread) {
  localization::PoseEstimate e;
  e.pose = {x, y, theta};
  e.spread_m = spread;
  return e;
}

TEST(Relocalisation, OnlyLandmarksOfKnownColoursCount) {
  const perception::LandmarkTable table =
      perception::buildLandmarkTable(autochroma::testing::defaultField());
  std::array<bool, 9> known{};
  std::vector<localization::Landmark> seen = {{"stale", 0.0, 0.0}};
  knownLandmarks(table, known, seen);
  EXPECT_TRUE(seen.empty());
  known[kYellow] = true;
  knownLandmarks(table, known, seen);
  ASSERT_EQ(seen.size(), 1U) << "the yellow goal; a beacon needs both its bands";
  EXPECT_EQ(seen[0].name, "goal_yellow");
  known[kPink] = known[kBlue] = true;
  knownLandmarks(table, known, seen);
  EXPECT_EQ(seen.size(), 6U) << "four beacons and two goals";
}

TEST(Relocalisation, ALostWalkLooksAtTheNearestLandmarkThenASecondApart) {
  RelocaliseParams params;
  Relocaliser r(params);
  const std::vector<localization::Landmark> landmarks = {
      {"near", 1.0, 0.0}, {"beside_near", 1.2, 0.1}, {"left", 0.0, 2.0}, {"far", 9.0, 0.0}};
  hal::WalkCommand turn;
  // Well localised: it walks on.
  EXPECT_FALSE(r.update(lost(0, 0, 0, 0.1), landmarks, 0, &turn));
  // Lost, facing the nearest already: it stands and looks.
  ASSERT_TRUE(r.update(lost(0, 0, 0, 0.4), landmarks, 1 * kMs, &turn));
  EXPECT_DOUBLE_EQ(turn.omega_radps, 0.0);
  EXPECT_DOUBLE_EQ(turn.vx_mps, 0.0);
  // Looked long enough, it turns left to the landmark 90 degrees apart, not
  // to the one beside the first.
  const int64_t looked = 1 * kMs + static_cast<int64_t>(params.look_s * 1e6) + kMs;
  ASSERT_TRUE(r.update(lost(0, 0, 0, 0.4), landmarks, looked, &turn));
  EXPECT_DOUBLE_EQ(turn.omega_radps, params.max_turn_radps);
  // Found again: it walks on, and the time it turned is owed to Time[Color].
  EXPECT_FALSE(
      r.update(lost(0, 0, std::numbers::pi / 2, 0.1), landmarks, looked + 500 * kMs, &turn));
  EXPECT_NEAR(r.takeSpentS(), (looked + 500 * kMs - 1 * kMs) * 1e-6, 1e-9);
  EXPECT_DOUBLE_EQ(r.takeSpentS(), 0.0) << "taken once";
  // Lost again at once, it does not turn again before the cooldown.
  EXPECT_FALSE(r.update(lost(0, 0, 0, 0.4), landmarks, looked + 600 * kMs, &turn));
}

TEST(Relocalisation, ItGivesUpWhenTheLandmarksDoNotShow) {
  RelocaliseParams params;
  Relocaliser r(params);
  const std::vector<localization::Landmark> landmarks = {{"behind", -2.0, 0.0}, {"left", 0.0, 2.0}};
  hal::WalkCommand turn;
  ASSERT_TRUE(r.update(lost(0, 0, 0, 0.5), landmarks, 0, &turn));
  EXPECT_GT(std::abs(turn.omega_radps), 0.0) << "it turns toward the landmark behind";
  const auto timeout = static_cast<int64_t>(params.max_turn_s * 1e6);
  EXPECT_TRUE(r.update(lost(0, 0, 0.5, 0.5), landmarks, timeout - kMs, &turn));
  EXPECT_FALSE(r.update(lost(0, 0, 0.5, 0.5), landmarks, timeout, &turn));
  EXPECT_FALSE(r.active());
}

TEST(Relocalisation, NoLandmarkInReachMeansWalkingOn) {
  Relocaliser r;
  hal::WalkCommand turn;
  const std::vector<localization::Landmark> too_far = {{"far", 9.0, 0.0}, {"at_feet", 0.2, 0.0}};
  EXPECT_FALSE(r.update(lost(0, 0, 0, 0.5), too_far, 0, &turn));
  EXPECT_FALSE(r.update(lost(0, 0, 0, 0.5), {}, 0, &turn));
  // Nor does one landmark alone, or two seen along one line: neither fixes
  // the pose. With only the yellow goal known, the walk to the blue one
  // turned back to it every few steps.
  const std::vector<localization::Landmark> one = {{"goal", -2.0, 0.0}};
  EXPECT_FALSE(r.update(lost(0, 0, 0, 0.5), one, 0, &turn));
  const std::vector<localization::Landmark> in_line = {{"a", 1.0, 0.0}, {"b", 2.0, 0.1}};
  EXPECT_FALSE(r.update(lost(0, 0, 0, 0.5), in_line, 0, &turn));
}

}  // namespace
}  // namespace autochroma::perception
