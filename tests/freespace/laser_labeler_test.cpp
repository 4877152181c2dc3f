// What the laser labeler decides a pixel on: the floor point its omni pixel
// shows, and that point's line of sight from the mirror, which must be known
// free all along for the point to be free.
#include "freespace/laser_labeler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hal/frontends.hpp"

namespace autochroma::freespace {
namespace {

// A 180-degree, half-degree scan of a wall across x = wall_x (world) from a
// laser at (x, 0) looking along +x.
hal::RangeScan wallAcross(double laser_x, double wall_x) {
  hal::RangeScan scan;
  scan.start_angle_rad = -std::numbers::pi / 2;
  scan.increment_rad = std::numbers::pi / 360;
  scan.max_range_m = 8.0;
  for (int b = 0; b <= 360; ++b) {
    const double c = std::cos(scan.start_angle_rad + b * scan.increment_rad);
    const double r = c > 1e-6 ? (wall_x - laser_x) / c : 1e9;
    scan.ranges_m.push_back(static_cast<float>(std::min(r, scan.max_range_m)));
  }
  EXPECT_EQ(hal::validateScan(scan), "");
  return scan;
}

// The robot's view of 8 m x 8 m at half the resolution (3.2 cm pixels), a
// quarter of the pixels to label.
const BirdEyeParams kCoarseView{250, 0.032};

uint8_t labelAt(const BirdEyeView& view, const cv::Mat& labels, double x, double y) {
  double c = 0, r = 0;
  view.pixelOfGround(x, y, c, r);
  return labels.at<uint8_t>(static_cast<int>(r), static_cast<int>(c));
}

TEST(LaserLabeler, APixelIsLabelledWithTheFloorPointItsOmniPixelShows) {
  const BirdEyeView view(hal::OmniIntrinsics{}, BirdEyeParams{});  // the robot's own
  const LaserLabeler labeler(view);
  const auto sampled = [&](double x, double y, double& sx, double& sy) {
    double c = 0, r = 0;
    view.pixelOfGround(x, y, c, r);
    return labeler.sampleOf(static_cast<int>(c), static_cast<int>(r), sx, sy);
  };
  double sx = 0, sy = 0;
  // Near the robot an omni pixel is smaller than a bird-eye pixel (1.6 cm):
  // the point shown is within a bird-eye pixel of the pixel's own.
  ASSERT_TRUE(sampled(0.6, 0.2, sx, sy));
  EXPECT_NEAR(sx, 0.6, 0.016);
  EXPECT_NEAR(sy, 0.2, 0.016);
  // 3.5 m out an omni pixel spans about 10 cm of floor radially: the point
  // shown is the omni pixel's centre, up to half of that from the pixel's own.
  ASSERT_TRUE(sampled(3.5, 0.0, sx, sy));
  EXPECT_NEAR(sx, 3.5, 0.08);
  double u = 0, v = 0;
  view.omniOfGround(sx, sy, u, v);
  EXPECT_NEAR(u - std::floor(u), 0.5, 1e-4);  // the centre of an omni pixel
  EXPECT_NEAR(v - std::floor(v), 0.5, 1e-4);
  // The robot's own body and pixels off the view show nothing.
  EXPECT_FALSE(labeler.sampleOf(250, 250, sx, sy));
  EXPECT_FALSE(labeler.sampleOf(-1, 3, sx, sy));
}

TEST(LaserLabeler, FloorBehindAStretchTheLaserNeverSawIsNotFree) {
  // The laser scanned only from 2 m ahead of the camera: the floor from 2 m
  // to a wall at 4 m is free in the grid, but nothing is known between the
  // robot and 2 m, so the camera's line of sight to it is not known clear.
  OccupancyGridParams params;
  params.cell_m = 0.01;
  OccupancyGrid grid(params);
  for (int i = 0; i < 2; ++i)
    grid.integrate(wallAcross(2.0, 4.0), {2.0, 0.0, 0.0});
  ASSERT_EQ(grid.cell(3.0, 0.0), Cell::kFree);
  ASSERT_EQ(grid.cell(1.0, 0.0), Cell::kUnknown);
  const BirdEyeView view(hal::OmniIntrinsics{}, kCoarseView);
  const LaserLabeler labeler(view);
  cv::Mat labels;
  labeler.label(grid, {}, labels);
  EXPECT_EQ(labelAt(view, labels, 3.0, 0.0), kUnknown);
  EXPECT_EQ(labelAt(view, labels, 2.5, 0.5), kUnknown);

  // Once the stretch is scanned too, the floor beyond it is free, and the
  // wall's far side still an obstacle.
  grid.integrate(wallAcross(0.0, 4.0), {});
  grid.integrate(wallAcross(0.0, 4.0), {});
  labeler.label(grid, {}, labels);
  EXPECT_EQ(labelAt(view, labels, 1.0, 0.0), kFree);
  EXPECT_EQ(labelAt(view, labels, 3.0, 0.0), kFree);
  EXPECT_EQ(labelAt(view, labels, 2.5, 0.5), kFree);
  // Seen through the gaps between beams far out: a tolerance of one cell's
  // unknown keeps the floor near the wall free.
  EXPECT_EQ(labelAt(view, labels, 3.8, 1.0), kFree);
}

TEST(LaserLabeler, AWallsOwnCellIsAnObstacleAndNothingPastItIsFree) {
  // Scans from along a drive, as the robot's are: far out one pose's hits
  // on the wall are further apart than a cell, and the next pose's fill in.
  OccupancyGridParams params;
  params.cell_m = 0.01;
  OccupancyGrid grid(params);
  for (int i = 0; i < 10; ++i) {
    const double x = -0.5 + 0.07 * i;
    grid.integrate(wallAcross(x, 2.0), {x, 0.0037 * i, 0.0});
  }
  const BirdEyeView view(hal::OmniIntrinsics{}, kCoarseView);
  cv::Mat labels;
  LaserLabeler(view).label(grid, {}, labels);
  EXPECT_EQ(labelAt(view, labels, 1.9, 0.0), kFree);
  EXPECT_EQ(labelAt(view, labels, 2.05, 0.0), kObstacle);
  // Every labelled pixel past the wall is an obstacle.
  int past = 0;
  for (int row = 0; row < labels.rows; ++row)
    for (int col = 0; col < labels.cols; ++col) {
      double x = 0, y = 0;
      view.groundOfPixel(col, row, x, y);
      if (x < 2.1 || labels.at<uint8_t>(row, col) == kUnknown) continue;
      EXPECT_EQ(labels.at<uint8_t>(row, col), kObstacle) << x << "," << y;
      ++past;
    }
  EXPECT_GT(past, 250);
}

}  // namespace
}  // namespace autochroma::freespace
