// Odometry corrected scan by scan against the local map of the scans before
// (SLAM-lite), on a synthetic room: odometry that overstates every step by
// 4 % and turns 6 % too far drifts by decimetres; the corrected pose stays
// within two centimetres, and the map's size stays bounded.
#include "freespace/scan_match_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "freespace/synthetic_scans.hpp"

namespace autochroma::freespace {
namespace {

using testing::castScan;
using testing::roomWithCorners;

// The odometry of the step from `a` to `b`, as the robot's own frame at `a` sees it.
hal::Odometry stepBetween(const hal::Pose2D& a, const hal::Pose2D& b) {
  const double c = std::cos(a.theta_rad), s = std::sin(a.theta_rad);
  const double dx = b.x_m - a.x_m, dy = b.y_m - a.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, hal::wrapAngle(b.theta_rad - a.theta_rad)};
}

TEST(LocalScanMap, CorrectsBiasedOdometryAlongADrive) {
  const auto walls = roomWithCorners();
  const std::vector<hal::Pose2D> path = testing::driveThroughRoom();

  LocalScanMap map;
  hal::Pose2D estimate = path.front(), dead_reckoning = path.front();
  double travelled = 0, worst = 0, worst_heading = 0, drift = 0;
  for (size_t i = 0; i < path.size(); ++i) {
    if (i > 0) {
      hal::Odometry o = stepBetween(path[i - 1], path[i]);
      o.dx_m *= 1.04;
      o.dy_m *= 1.04;
      o.dtheta_rad *= 1.06;
      estimate = hal::compose(estimate, o);
      dead_reckoning = hal::compose(dead_reckoning, o);
      travelled += std::hypot(o.dx_m, o.dy_m);
    }
    const ScanMatch m = map.correct(castScan(walls, path[i], 0.01, i + 1), estimate, travelled);
    estimate = m.pose;
    worst = std::max(worst, std::hypot(estimate.x_m - path[i].x_m, estimate.y_m - path[i].y_m));
    drift = std::max(
        drift, std::hypot(dead_reckoning.x_m - path[i].x_m, dead_reckoning.y_m - path[i].y_m));
    worst_heading =
        std::max(worst_heading, std::abs(hal::wrapAngle(estimate.theta_rad - path[i].theta_rad)));
  }
  EXPECT_GT(drift, 0.07);
  EXPECT_LT(worst, 0.015);
  EXPECT_LT(worst_heading, 0.5 * std::numbers::pi / 180);
  // The first scan had no map; every other matched.
  EXPECT_EQ(map.counts().refused, 1);
  EXPECT_EQ(map.counts().matched + map.counts().partial, static_cast<int>(path.size()) - 1);
  EXPECT_LE(map.keyScans(), map.params().max_key_scans);
  EXPECT_GT(map.keyScans(), 5U);
}

TEST(LocalScanMap, KeepsOnlyTheLastWindowOfDriving) {
  LocalScanMapParams params;
  params.window_m = 0.5;
  params.key_distance_m = 0.1;
  LocalScanMap map(params);
  const auto walls = roomWithCorners();
  for (int i = 0; i <= 30; ++i) {
    const hal::Pose2D p{-2.0 + 0.05 * i, 1.0, 0.0};
    (void)map.correct(castScan(walls, p), p, 0.05 * i);
  }
  // 1.5 m driven, a key scan about every 0.1 m, the last 0.5 m kept.
  EXPECT_GE(map.keyScans(), 4U);
  EXPECT_LE(map.keyScans(), 7U);
}

TEST(LocalScanMap, ARefusedScanStaysOutOfTheMapAndManyInARowStartANewOne) {
  LocalScanMap map;
  const auto room = roomWithCorners();
  for (int i = 0; i <= 10; ++i) {
    const hal::Pose2D p{-2.0 + 0.05 * i, 1.0, 0.0};
    (void)map.correct(castScan(room, p), p, 0.05 * i);
  }
  const size_t keys = map.keyScans();
  ASSERT_GT(keys, 3U);
  // Somewhere the map does not describe: every scan there is refused, and
  // none of them joins the map, until ten in a row let it go.
  const std::vector<testing::Segment> elsewhere{{-1, 2.5, 4, 2.3}, {3.5, -3, 3.5, 3}};
  const int limit = map.params().reset_after_refusals;
  for (int i = 0; i < limit - 1; ++i) {
    const hal::Pose2D p{0.0, 0.05 * i, 0.0};
    EXPECT_EQ(map.correct(castScan(elsewhere, p), p, 1.0 + 0.05 * i).status, MatchStatus::kRefused);
  }
  EXPECT_EQ(map.keyScans(), keys);
  EXPECT_EQ(map.resets(), 0);
  const hal::Pose2D here{0.0, 0.5, 0.0};
  (void)map.correct(castScan(elsewhere, here), here, 1.5);
  EXPECT_EQ(map.resets(), 1);
  EXPECT_EQ(map.keyScans(), 1U);  // the new map's first scan
  // The new map matches the new place.
  const hal::Pose2D next{0.05, 0.5, 0.0};
  const ScanMatch m = map.correct(castScan(elsewhere, next), {0.08, 0.48, 0.01}, 1.55);
  EXPECT_TRUE(m.corrected()) << m.reason;
  EXPECT_NEAR(m.pose.y_m, next.y_m, 0.01);
}

TEST(LocalScanMap, AnInvalidScanIsRefusedAndChangesNothing) {
  LocalScanMap map;
  hal::RangeScan bad;
  bad.valid = false;
  const hal::Pose2D predicted{1, 2, 0.3};
  const ScanMatch m = map.correct(bad, predicted, 0.0);
  EXPECT_EQ(m.status, MatchStatus::kRefused);
  EXPECT_EQ(m.reason, "the scan is not valid");
  EXPECT_EQ(m.pose.x_m, 1.0);
  EXPECT_EQ(map.keyScans(), 0U);
  EXPECT_EQ(map.counts().refused, 1);
}

}  // namespace
}  // namespace autochroma::freespace
