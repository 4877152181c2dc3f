// The laser's occupancy grid, the labels it gives bird-eye pixels, and the
// scan window that keeps odometry drift out of them.
#include "freespace/occupancy_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "freespace/laser_labeler.hpp"
#include "freespace/scan_history.hpp"
#include "hal/frontends.hpp"

namespace autochroma::freespace {
namespace {

// The wall at x (or y) = `at` may fall in the cell on either side of the line.
bool occupiedAcrossX(const OccupancyGrid& g, double at, double y) {
  return g.cell(at - 0.01, y) == Cell::kOccupied || g.cell(at + 0.01, y) == Cell::kOccupied;
}

// A 180-degree scan, 1-degree steps, of a wall `wall_m` ahead (x = wall_m),
// taken from the origin looking along +x; beams that miss it return max range.
hal::RangeScan wallAhead(double wall_m, double max_range_m = 8.0) {
  hal::RangeScan scan;
  scan.start_angle_rad = -std::numbers::pi / 2;
  scan.increment_rad = std::numbers::pi / 180;
  scan.max_range_m = max_range_m;
  for (int b = 0; b <= 180; ++b) {
    const double a = scan.start_angle_rad + b * scan.increment_rad;
    const double c = std::cos(a);
    const double r = c > 1e-6 ? wall_m / c : 1e9;
    scan.ranges_m.push_back(static_cast<float>(std::min(r, max_range_m)));
  }
  EXPECT_EQ(hal::validateScan(scan), "");
  return scan;
}

TEST(OccupancyGrid, FreeBeforeTheWallOccupiedAtItUnknownBehind) {
  OccupancyGrid grid;
  const hal::RangeScan scan = wallAhead(2.0);
  for (int i = 0; i < 3; ++i)
    EXPECT_EQ(grid.integrate(scan, {}), 181);
  EXPECT_EQ(grid.cell(1.0, 0.0), Cell::kFree);
  EXPECT_EQ(grid.cell(1.9, 0.5), Cell::kFree);
  EXPECT_TRUE(occupiedAcrossX(grid, 2.0, 0.0));
  EXPECT_EQ(grid.cell(2.5, 0.0), Cell::kUnknown);
  EXPECT_EQ(grid.cell(-1.0, 0.0), Cell::kUnknown);  // behind the laser
  EXPECT_GT(std::max(grid.probabilityOccupied(1.99, 0.0), grid.probabilityOccupied(2.01, 0.0)),
            0.9);
  EXPECT_LT(grid.probabilityOccupied(1.0, 0.0), 0.3);
}

TEST(OccupancyGrid, MaximumRangeBeamsClearButMarkNothing) {
  OccupancyGrid grid;
  const hal::RangeScan scan = wallAhead(100.0, 5.0);  // the wall is out of range
  grid.integrate(scan, {});
  grid.integrate(scan, {});
  EXPECT_EQ(grid.cell(4.5, 0.0), Cell::kFree);
  for (double x = 0.1; x < 6.0; x += 0.04)
    EXPECT_NE(grid.cell(x, 0.0), Cell::kOccupied) << x;
}

TEST(OccupancyGrid, InvalidScansAndPosesAreIgnoredOrClipped) {
  OccupancyGrid grid;
  hal::RangeScan bad = wallAhead(2.0);
  bad.ranges_m[3] = -1.0F;
  EXPECT_NE(hal::validateScan(bad), "");
  EXPECT_EQ(grid.integrate(bad, {}), 0);
  EXPECT_EQ(grid.cell(1.0, 0.0), Cell::kUnknown);
  // A laser near the grid's edge: beams leave the grid without harm.
  EXPECT_EQ(grid.integrate(wallAhead(2.0), {9.9, 9.9, 0.0}), 181);
  EXPECT_EQ(grid.cell(50.0, 0.0), Cell::kUnknown);
}

TEST(OccupancyGrid, ClampedLogOddsChangeTheirMind) {
  OccupancyGrid grid;
  for (int i = 0; i < 50; ++i)
    grid.integrate(wallAhead(2.0), {});
  const double wall_x = grid.cell(1.99, 0.0) == Cell::kOccupied ? 1.99 : 2.01;
  ASSERT_EQ(grid.cell(wall_x, 0.0), Cell::kOccupied);
  // The wall is gone: the cell clears within a bounded number of scans.
  int scans = 0;
  while (grid.cell(wall_x, 0.0) != Cell::kFree && scans < 40) {
    grid.integrate(wallAhead(4.0), {});
    ++scans;
  }
  EXPECT_LT(scans, 20);
}

TEST(LaserLabeler, FreeUpToTheWallObstacleBehindItUnknownElsewhere) {
  OccupancyGrid grid;
  for (int i = 0; i < 3; ++i)
    grid.integrate(wallAhead(2.0), {});
  const BirdEyeView view(hal::OmniIntrinsics{}, BirdEyeParams{});
  cv::Mat labels;
  labelBirdEye(view, grid, {}, labels);
  const auto at = [&](double x, double y) {
    double c = 0, r = 0;
    view.pixelOfGround(x, y, c, r);
    return labels.at<uint8_t>(static_cast<int>(r), static_cast<int>(c));
  };
  EXPECT_EQ(at(1.0, 0.3), kFree);
  EXPECT_EQ(at(1.5, -1.0), kFree);
  EXPECT_EQ(at(3.0, 0.0), kObstacle);  // behind the wall: the camera sees the wall
  EXPECT_EQ(at(3.5, 1.0), kObstacle);
  EXPECT_EQ(at(-1.5, 0.0), kUnknown);  // behind the laser: never scanned
  EXPECT_EQ(at(0.0, 0.0), kUnknown);   // the robot's body
}

TEST(LaserLabeler, FollowsTheCameraPose) {
  // The wall 2 m ahead of a laser at (1, 1) facing +y is the line y = 3.
  OccupancyGrid grid;
  const hal::Pose2D pose{1.0, 1.0, std::numbers::pi / 2};
  for (int i = 0; i < 3; ++i)
    grid.integrate(wallAhead(2.0), pose);
  EXPECT_TRUE(grid.cell(1.0, 2.99) == Cell::kOccupied || grid.cell(1.0, 3.01) == Cell::kOccupied);
  const BirdEyeView view(hal::OmniIntrinsics{}, BirdEyeParams{});
  cv::Mat labels;
  labelBirdEye(view, grid, pose, labels);
  double c = 0, r = 0;
  view.pixelOfGround(1.0, 0.0, c, r);  // 1 m ahead of the robot: y = 2
  EXPECT_EQ(labels.at<uint8_t>(static_cast<int>(r), static_cast<int>(c)), kFree);
  view.pixelOfGround(3.0, 0.0, c, r);  // 3 m ahead: behind the wall
  EXPECT_EQ(labels.at<uint8_t>(static_cast<int>(r), static_cast<int>(c)), kObstacle);
}

TEST(ScanHistory, BuildsTheGridFromScansNearTheView) {
  ScanHistory history;
  history.add(wallAhead(2.0), {}, 0.0);
  history.add(wallAhead(2.0), {}, 1.0);
  history.add(wallAhead(3.0), {}, 10.0);  // far along the route
  hal::RangeScan invalid;
  history.add(invalid, {}, 1.0);
  EXPECT_EQ(history.size(), 3U);
  OccupancyGrid grid;
  EXPECT_EQ(history.buildGrid(0.5, 3.0, grid), 2);
  EXPECT_EQ(grid.cell(1.0, 0.0), Cell::kFree);
  EXPECT_EQ(grid.cell(2.5, 0.0), Cell::kUnknown);
  EXPECT_EQ(history.buildGrid(10.0, 3.0, grid), 1);
  EXPECT_NE(grid.cell(1.0, 0.0), Cell::kOccupied);
}

}  // namespace
}  // namespace autochroma::freespace
