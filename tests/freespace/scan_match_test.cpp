// The correlative scan matcher on synthetic floor plans: it recovers a known
// offset in a room with corners, keeps the prediction along a featureless
// corridor, refuses what it cannot match, and its branch and bound finds the
// exhaustive search's best pose.
#include "freespace/scan_match.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "freespace/scan_match_field.hpp"
#include "freespace/synthetic_scans.hpp"

namespace autochroma::freespace {
namespace {

using testing::castScan;
using testing::longCorridor;
using testing::mapFromPoses;
using testing::roomWithCorners;

constexpr double kDeg = std::numbers::pi / 180;

LikelihoodField fieldOf(const std::vector<ScanPoint>& points,
                        const LikelihoodFieldParams& params = {}) {
  LikelihoodField field;
  field.build(points, params);
  return field;
}

TEST(LikelihoodField, PeaksAtTheMapsPointsAndTheCoarseLevelBoundsTheFine) {
  const std::vector<ScanPoint> points{{0.0F, 0.0F}, {1.0F, 0.5F}};
  LikelihoodFieldParams params;
  params.cell_m = 0.01;
  params.sigma_m = 0.02;
  const LikelihoodField field = fieldOf(points, params);
  ASSERT_FALSE(field.empty());
  EXPECT_EQ(field.points(), 2U);
  double gx = 0, gy = 0;
  // At the point: 1, less the cells' quantisation (the cell centres around
  // it are half a cell away).
  const float peak = field.interpolate(1.0, 0.5, gx, gy);
  EXPECT_GT(peak, 0.9F);
  // One sigma (2 cm) away: about exp(-1/2), lower than the peak, and downhill.
  const float one_sigma = field.interpolate(1.02, 0.5, gx, gy);
  EXPECT_NEAR(one_sigma, std::exp(-0.5), 0.05);
  EXPECT_LT(one_sigma, peak);
  EXPECT_LT(gx, 0.0);
  EXPECT_NEAR(field.interpolate(0.5, 0.25, gx, gy), 0.0, 1e-6);
  EXPECT_EQ(field.fine(-5, -5), 0.0F);  // outside
  const int r = field.params().coarse_radius_cells;
  const int cx = field.cellX(0.0), cy = field.cellY(0.0);
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      EXPECT_GE(field.coarse(cx, cy), field.fine(cx + dx, cy + dy));
}

TEST(LikelihoodField, AnEmptyMapIsEmpty) {
  LikelihoodField field;
  field.build({}, LikelihoodFieldParams{});
  EXPECT_TRUE(field.empty());
  double gx = 1, gy = 1;
  EXPECT_EQ(field.interpolate(0, 0, gx, gy), 0.0F);
  EXPECT_EQ(gx, 0.0);
}

TEST(ScanMatch, RecoversAKnownOffsetInARoomWithCorners) {
  const auto walls = roomWithCorners();
  const std::vector<hal::Pose2D> mapped{{-2.0, -1.0, 0.1}, {0.0, 1.0, -0.4}, {2.2, -1.2, 2.0}};
  const LikelihoodField field = fieldOf(mapFromPoses(walls, mapped, 0.01));
  const hal::Pose2D truth{0.3, -0.6, 20 * kDeg};
  const hal::RangeScan scan = castScan(walls, truth, 0.01, 7);
  const hal::Pose2D predicted{truth.x_m + 0.045, truth.y_m - 0.03, truth.theta_rad + 1.5 * kDeg};
  const ScanMatch m = matchScan(field, scanPoints(scan), predicted, ScanMatchParams{});
  ASSERT_EQ(m.status, MatchStatus::kMatched) << m.reason;
  EXPECT_NEAR(m.pose.x_m, truth.x_m, 0.01);
  EXPECT_NEAR(m.pose.y_m, truth.y_m, 0.01);
  EXPECT_NEAR(m.pose.theta_rad, truth.theta_rad, 0.5 * kDeg);
  EXPECT_GT(m.quality, 0.6);
  EXPECT_LT(m.sigma_major_m, ScanMatchParams{}.unconstrained_sigma_m);
  EXPECT_LT(m.sigma_theta_rad, ScanMatchParams{}.unconstrained_sigma_rad);
  EXPECT_GT(m.points, 300);
}

TEST(ScanMatch, RecoversAnOffsetAtACorner) {
  // Two walls meeting at (2, 1): the simplest scene that pins x, y and theta.
  const std::vector<testing::Segment> corner{{-4, 1, 2, 1}, {2, 1, 2, -5}};
  const LikelihoodField field = fieldOf(mapFromPoses(corner, {{0, 0, 0}, {0.5, -0.5, 0.3}}));
  const hal::Pose2D truth{0.2, -0.2, 0.1};
  const hal::Pose2D predicted{0.16, -0.15, 0.1 - 2 * kDeg};
  const ScanMatch m =
      matchScan(field, scanPoints(castScan(corner, truth, 0.005, 3)), predicted, ScanMatchParams{});
  ASSERT_EQ(m.status, MatchStatus::kMatched) << m.reason;
  EXPECT_NEAR(m.pose.x_m, truth.x_m, 0.01);
  EXPECT_NEAR(m.pose.y_m, truth.y_m, 0.01);
  EXPECT_NEAR(m.pose.theta_rad, truth.theta_rad, 0.5 * kDeg);
}

TEST(ScanMatch, AlongAFeaturelessCorridorKeepsThePrediction) {
  const auto walls = longCorridor();
  const LikelihoodField field = fieldOf(mapFromPoses(walls, {{-0.5, 0.1, 0.0}, {0.5, -0.1, 0.05}}));
  const hal::Pose2D truth{0.0, 0.2, 0.02};
  // Off by 5 cm along the corridor, 3 cm across it and a degree.
  const hal::Pose2D predicted{0.05, 0.23, 0.02 + kDeg};
  const ScanMatch m =
      matchScan(field, scanPoints(castScan(walls, truth, 0.005, 5)), predicted, ScanMatchParams{});
  ASSERT_EQ(m.status, MatchStatus::kPartial) << m.reason;
  EXPECT_NE(m.reason.find("major"), std::string::npos) << m.reason;
  EXPECT_GT(m.sigma_major_m, ScanMatchParams{}.unconstrained_sigma_m);
  EXPECT_NEAR(m.pose.x_m, predicted.x_m, 0.005);  // along: the prediction
  EXPECT_NEAR(m.pose.y_m, truth.y_m, 0.01);       // across: corrected
  EXPECT_NEAR(m.pose.theta_rad, truth.theta_rad, 0.5 * kDeg);
}

TEST(ScanMatch, RefusesWhatItCannotMatch) {
  const auto walls = roomWithCorners();
  const LikelihoodField field = fieldOf(mapFromPoses(walls, {{0, 0, 0}}));
  const hal::Pose2D predicted{0.1, 0.1, 0.1};
  const ScanMatchParams params;

  // No points at all: an empty scan, or every beam NaN or at max range.
  hal::RangeScan empty;
  empty.increment_rad = 0.01;
  empty.max_range_m = 8;
  ScanMatch m = matchScan(field, scanPoints(empty), predicted, params);
  EXPECT_EQ(m.status, MatchStatus::kRefused);
  EXPECT_NE(m.reason.find("0 usable points"), std::string::npos) << m.reason;
  EXPECT_EQ(m.pose.x_m, predicted.x_m);
  EXPECT_EQ(m.pose.theta_rad, predicted.theta_rad);

  hal::RangeScan nan_scan = castScan(walls, predicted);
  for (float& r : nan_scan.ranges_m)
    r = std::nanf("");
  EXPECT_TRUE(scanPoints(nan_scan).empty());
  EXPECT_EQ(matchScan(field, scanPoints(nan_scan), predicted, params).status,
            MatchStatus::kRefused);
  // A few NaN beams are skipped, the rest still match.
  hal::RangeScan some_nan = castScan(walls, predicted);
  for (size_t i = 0; i < some_nan.ranges_m.size(); i += 7)
    some_nan.ranges_m[i] = std::nanf("");
  EXPECT_EQ(matchScan(field, scanPoints(some_nan), predicted, params).status,
            MatchStatus::kMatched);
  // Points that are themselves not finite are dropped.
  std::vector<ScanPoint> bad(50, ScanPoint{std::nanf(""), 1.0F});
  EXPECT_EQ(matchScan(field, bad, predicted, params).status, MatchStatus::kRefused);

  // No map.
  m = matchScan(LikelihoodField{}, scanPoints(castScan(walls, predicted)), predicted, params);
  EXPECT_EQ(m.status, MatchStatus::kRefused);
  EXPECT_NE(m.reason.find("the map has 0 points"), std::string::npos) << m.reason;

  // A prediction that is not a number.
  m = matchScan(field, scanPoints(castScan(walls, predicted)), {std::nan(""), 0, 0}, params);
  EXPECT_EQ(m.status, MatchStatus::kRefused);
  EXPECT_NE(m.reason.find("not finite"), std::string::npos) << m.reason;

  // A scan of somewhere else entirely fits nowhere in the window.
  const std::vector<testing::Segment> elsewhere{{-1, 3.5, 1, 3.3}, {0.4, -0.7, 0.6, -0.9}};
  m = matchScan(field, scanPoints(castScan(elsewhere, {0, 0, 0})), predicted, params);
  EXPECT_EQ(m.status, MatchStatus::kRefused);
  EXPECT_NE(m.reason.find("poor fit"), std::string::npos) << m.reason;
}

TEST(ScanMatch, BranchAndBoundFindsTheExhaustiveBest) {
  const auto walls = roomWithCorners();
  const LikelihoodField field = fieldOf(mapFromPoses(walls, {{-1.5, 0.5, 0.3}, {1.0, -1.0, 1.2}}));
  const hal::Pose2D truth{0.2, 0.3, -0.3};
  const std::vector<ScanPoint> points = scanPoints(castScan(walls, truth, 0.01, 11));
  const hal::Pose2D predicted{truth.x_m - 0.05, truth.y_m + 0.06, truth.theta_rad + 2 * kDeg};
  ScanMatchParams params;
  params.polish_iterations = 0;  // the lattice pose itself
  params.max_points = points.size();
  const ScanMatch m = matchScan(field, points, predicted, params);
  ASSERT_TRUE(m.corrected()) << m.reason;

  const double cell = field.params().cell_m;
  const int nx = static_cast<int>(std::ceil(params.search_xy_m / cell - 1e-9));
  const int nt =
      static_cast<int>(std::ceil(params.search_theta_rad / params.theta_step_rad - 1e-9));
  float best = -1;
  hal::Pose2D best_pose;
  int lattice = 0;
  for (int k = -nt; k <= nt; ++k) {
    const double theta = predicted.theta_rad + k * params.theta_step_rad;
    const double c = std::cos(theta), s = std::sin(theta);
    for (int j = -nx; j <= nx; ++j)
      for (int i = -nx; i <= nx; ++i) {
        float sum = 0;
        for (const ScanPoint& p : points)
          sum += field.fine(field.cellX(predicted.x_m + c * p.x_m - s * p.y_m) + i,
                            field.cellY(predicted.y_m + s * p.x_m + c * p.y_m) + j);
        ++lattice;
        if (sum > best) {
          best = sum;
          best_pose = {predicted.x_m + i * cell, predicted.y_m + j * cell, theta};
        }
      }
  }
  EXPECT_NEAR(m.best.x_m, best_pose.x_m, 1e-9);
  EXPECT_NEAR(m.best.y_m, best_pose.y_m, 1e-9);
  EXPECT_NEAR(m.best.theta_rad, best_pose.theta_rad, 1e-9);
  // And it scored a fraction of the lattice to find it.
  EXPECT_LT(m.poses_scored, lattice / 2);
}

}  // namespace
}  // namespace autochroma::freespace
