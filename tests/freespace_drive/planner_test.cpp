// The drive's planning on synthetic rasters: the navigation field goes round
// walls, the local planner keeps the body clear of an obstacle while it
// follows the field, and turns on the spot when nothing ahead is safe.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "freespace/drive/local_planner.hpp"
#include "freespace/drive/navigation_field.hpp"
#include "freespace/drive/obstacle_raster.hpp"

namespace autochroma::freespace::drive {
namespace {

// An 8 m window at 4 cm centred on the origin, with `boxes` (x0, y0, x1, y1)
// as obstacles.
ObstacleRaster syntheticRaster(const std::vector<std::array<double, 4>>& boxes) {
  ObstacleRaster r;
  r.size = 200;
  r.cell_m = 0.04;
  r.x_min_m = -4.0;
  r.y_min_m = -4.0;
  r.obstacle = cv::Mat::zeros(r.size, r.size, CV_8UC1);
  for (int row = 0; row < r.size; ++row)
    for (int col = 0; col < r.size; ++col) {
      const double x = r.x_min_m + (col + 0.5) * r.cell_m;
      const double y = r.y_min_m + (row + 0.5) * r.cell_m;
      for (const auto& b : boxes)
        if (x >= b[0] && x <= b[2] && y >= b[1] && y <= b[3]) r.obstacle.at<uint8_t>(row, col) = 1;
    }
  computeClearance(r);
  return r;
}

// A corridor along x (walls at y = +-1) with a block in its middle that
// leaves a gap of 0.9 m on the left (y 0.1 .. 1): 0.2 m each side of the body.
ObstacleRaster corridorWithBlock() {
  return syntheticRaster({{-4, 1.0, 4, 1.1}, {-4, -1.1, 4, -1.0}, {0.4, -1.0, 0.8, 0.1}});
}

hal::Pose2D stepUnicycle(const hal::Pose2D& p, const hal::WalkCommand& c, double dt) {
  return {p.x_m + c.vx_mps * dt * std::cos(p.theta_rad),
          p.y_m + c.vx_mps * dt * std::sin(p.theta_rad),
          hal::wrapAngle(p.theta_rad + c.omega_radps * dt)};
}

TEST(ObstacleRaster, ClearanceIsTheDistanceToTheNearestObstacleCell) {
  const ObstacleRaster r = syntheticRaster({{1.0, -4, 1.1, 4}});
  EXPECT_NEAR(r.clearanceAt(0.0, 0.0), 1.0, 0.05);
  EXPECT_NEAR(r.clearanceAt(0.5, 2.0), 0.5, 0.05);
  EXPECT_LT(r.clearanceAt(1.05, 0.0), 0.03);
  EXPECT_TRUE(r.obstacleAt(1.05, 0.0));
  EXPECT_DOUBLE_EQ(r.clearanceAt(50.0, 0.0, 7.0), 7.0);  // outside: far
}

TEST(ObstacleRaster, SmallBlobsCanBeDroppedAsSpeckle) {
  FusedMap map;
  cv::Mat classes(100, 100, CV_8UC1, cv::Scalar(1));  // free
  classes.at<uint8_t>(20, 20) = 0;                    // one obstacle pixel
  classes.rowRange(0, 10).setTo(0);                   // and a band
  // Two views: one is not enough evidence for an obstacle at the default.
  map.integrate(classes, cv::Mat(), hal::Pose2D{}, 0.02);
  map.integrate(classes, cv::Mat(), hal::Pose2D{}, 0.02);
  RasterParams params;
  params.min_blob_cells = 4;
  const ObstacleRaster r = rasterOf(map, 0.0, 0.0, params);
  EXPECT_FALSE(r.obstacleAt(0.59, 0.59));  // the speck: one cell, dropped
  EXPECT_TRUE(r.obstacleAt(0.95, 0.0));    // the band stays
}

TEST(NavigationField, GoesRoundAWallRatherThanThroughIt) {
  // A wall across x = 0 from y = -4 to 1; the goal is behind it.
  const ObstacleRaster r = syntheticRaster({{-0.05, -4, 0.05, 1.0}});
  NavigationField field;
  field.compute(r, 1.0, -1.0, NavigationParams{});
  const double behind = field.costAt(-1.0, -1.0);  // 2 m straight, through the wall
  EXPECT_GT(behind, 4.5);                          // round the wall's end at y = 1.3+
  EXPECT_LT(field.costAt(0.9, -1.0), 0.2);
  // Downhill from behind the wall leads up toward the wall's end.
  EXPECT_LT(field.costAt(-1.0, 0.0), behind);
}

TEST(NavigationField, AGoalInsideAnObstacleStillHasAFiniteCostRoundIt) {
  const ObstacleRaster r = syntheticRaster({{0.8, -0.5, 1.6, 0.5}});
  NavigationField field;
  field.compute(r, 1.2, 0.0, NavigationParams{});
  EXPECT_TRUE(std::isfinite(field.costAt(0.0, 0.0)));
  EXPECT_LT(field.costAt(0.2, 0.0), field.costAt(-1.0, 0.0));
}

TEST(LocalPlanner, KeepsClearOfAnObstacleWhileFollowingTheCorridor) {
  const ObstacleRaster r = corridorWithBlock();
  NavigationParams nav;
  nav.body_radius_m = 0.25;
  NavigationField field;
  field.compute(r, 3.0, 0.0, nav);
  const LocalPlanner planner;
  hal::Pose2D pose{-2.5, 0.0, 0.0};
  double least = 1e9;
  int steps = 0;
  for (; steps < 600 && std::hypot(pose.x_m - 3.0, pose.y_m) > 0.3; ++steps) {
    const PlanChoice choice = planner.choose(pose, r, field);
    pose = stepUnicycle(pose, choice.command, 0.05);
    least = std::min(least, r.clearanceAt(pose.x_m, pose.y_m) - 0.25);
  }
  EXPECT_LT(std::hypot(pose.x_m - 3.0, pose.y_m), 0.3)
      << "stuck at " << pose.x_m << ", " << pose.y_m;
  EXPECT_GT(least, 0.03);  // the body never came within 3 cm of anything
}

TEST(LocalPlanner, BoxedInAheadAndBehindItTurnsTowardTheWayOut) {
  // Walls 0.35 m ahead and behind (0.1 m from the body's edge); the goal to
  // the left, where it must turn to go: on the spot or on a tight arc.
  const ObstacleRaster r = syntheticRaster({{0.35, -4, 0.45, 4}, {-0.45, -4, -0.35, 4}});
  NavigationField field;
  field.compute(r, 0.0, 2.0, NavigationParams{});
  const PlanChoice choice = LocalPlanner{}.choose(hal::Pose2D{0.0, 0.0, 0.0}, r, field);
  EXPECT_LE(std::abs(choice.command.vx_mps), 0.1);
  EXPECT_GT(choice.command.omega_radps, 0.2);  // left, toward the goal
}

TEST(LocalPlanner, BacksOutWhenTheWayOnIsBehind) {
  // A wall just ahead, the goal behind: reversing makes headway at once.
  const ObstacleRaster r = syntheticRaster({{0.35, -4, 0.45, 4}});
  NavigationField field;
  field.compute(r, -2.0, 0.0, NavigationParams{});
  const PlanChoice choice = LocalPlanner{}.choose(hal::Pose2D{0.0, 0.0, 0.0}, r, field);
  EXPECT_TRUE(choice.admissible);
  EXPECT_LT(choice.command.vx_mps, 0.0);
}

TEST(LocalPlanner, NeverChoosesAnArcIntoAnObstacleOnItsCommittedPart) {
  // Obstacles on every side but one gap; whatever the goal, the chosen arc's
  // first second keeps the margin.
  const ObstacleRaster r = syntheticRaster({{0.5, -4, 0.6, 4}, {-4, 0.5, 4, 0.6}});
  const LocalPlanner planner;
  for (double goal_angle = 0; goal_angle < 2 * std::numbers::pi; goal_angle += 0.5) {
    NavigationField field;
    field.compute(r, 3 * std::cos(goal_angle), 3 * std::sin(goal_angle), NavigationParams{});
    const PlanChoice c = planner.choose(hal::Pose2D{}, r, field);
    hal::Pose2D p{};
    for (double t = 0; t < planner.params().commit_s; t += 0.05) {
      p = stepUnicycle(p, c.command, 0.05);
      EXPECT_GE(r.clearanceAt(p.x_m, p.y_m) - 0.25, planner.params().safety_m - 0.02)
          << "goal angle " << goal_angle;
    }
  }
}

}  // namespace
}  // namespace autochroma::freespace::drive
