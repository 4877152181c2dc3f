// The fused free-space map: classified views accumulated into a scrolling
// world grid of log-odds.
#include "freespace/fused_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "freespace/laser_labeler.hpp"

namespace autochroma::freespace {
namespace {

constexpr double kMetresPerPx = 0.02;
constexpr int kViewPx = 200;  // 4 m across

// A view that is free up to `wall_m` ahead of the camera and obstacle beyond.
cv::Mat wallAhead(double wall_m) {
  cv::Mat classes(kViewPx, kViewPx, CV_8UC1, cv::Scalar(kFree));
  for (int row = 0; row < kViewPx; ++row) {
    const double forward = (kViewPx / 2.0 - (row + 0.5)) * kMetresPerPx;
    if (forward >= wall_m) classes.row(row).setTo(kObstacle);
  }
  return classes;
}

TEST(FusedMap, OneViewMarksFreeBeforeTheWallObstacleBeyondAndLeavesTheRestUnknown) {
  FusedMap map;
  EXPECT_GT(map.integrate(wallAhead(1.0), cv::Mat(), hal::Pose2D{}, kMetresPerPx), 0);
  EXPECT_EQ(map.cell(0.5, 0.0), MapCell::kOpen);
  EXPECT_EQ(map.cell(-1.0, 0.3), MapCell::kOpen);
  EXPECT_EQ(map.cell(1.5, 0.0), MapCell::kBlocked);
  EXPECT_GT(map.probabilityOccupied(1.5, 0.0), 0.6);
  EXPECT_LT(map.probabilityFree(1.5, 0.0), 0.4);
  // Beyond the view's 2 m half-width: never seen.
  EXPECT_FALSE(map.seen(0.0, 2.5));
  EXPECT_EQ(map.cell(0.0, 2.5), MapCell::kUnseen);
  EXPECT_DOUBLE_EQ(map.probabilityOccupied(0.0, 2.5), 0.5);
}

TEST(FusedMap, EachViewAddsToACellOnceWhateverItsPixelCount) {
  FusedMapParams params;
  FusedMap map(params);
  map.integrate(wallAhead(10.0), cv::Mat(), hal::Pose2D{}, kMetresPerPx);
  // A 4 cm cell holds four 2 cm pixels, yet one view is one update.
  const double expected = 1.0 / (1.0 + std::exp(-params.log_odds_free));
  EXPECT_NEAR(map.probabilityOccupied(0.51, 0.51), expected, 1e-6);
}

TEST(FusedMap, TheCameraHeadingTurnsTheViewIntoTheWorld) {
  FusedMap map;
  // Facing +y from (1, 1): the wall is 1 m "ahead", at y >= 2.
  map.integrate(wallAhead(1.0), cv::Mat(), hal::Pose2D{1.0, 1.0, std::numbers::pi / 2},
                kMetresPerPx);
  EXPECT_EQ(map.cell(1.0, 1.5), MapCell::kOpen);
  EXPECT_EQ(map.cell(1.0, 2.5), MapCell::kBlocked);
  EXPECT_EQ(map.cell(2.5, 1.0), MapCell::kOpen);  // to the camera's right, still in view
}

TEST(FusedMap, ClampedLogOddsLetLaterViewsChangeACellsMind) {
  FusedMap map;
  const cv::Mat obstacle(kViewPx, kViewPx, CV_8UC1, cv::Scalar(kObstacle));
  const cv::Mat free(kViewPx, kViewPx, CV_8UC1, cv::Scalar(kFree));
  for (int i = 0; i < 200; ++i)
    map.integrate(obstacle, cv::Mat(), hal::Pose2D{}, kMetresPerPx);
  EXPECT_EQ(map.cell(0.5, 0.5), MapCell::kBlocked);
  int views = 0;
  while (map.cell(0.5, 0.5) != MapCell::kOpen && views < 100) {
    map.integrate(free, cv::Mat(), hal::Pose2D{}, kMetresPerPx);
    ++views;
  }
  EXPECT_EQ(map.cell(0.5, 0.5), MapCell::kOpen);
  EXPECT_LE(views, 10);  // log_odds_max 3.5 over 0.5 per view, plus the margin
}

TEST(FusedMap, UnknownPixelsInvalidPixelsAndFarPixelsAreNotFused) {
  FusedMapParams params;
  params.max_range_m = 1.0;
  FusedMap map(params);
  cv::Mat classes(kViewPx, kViewPx, CV_8UC1, cv::Scalar(kFree));
  classes.colRange(0, kViewPx / 2).setTo(kUnknown);  // the left half
  cv::Mat valid(kViewPx, kViewPx, CV_8UC1, cv::Scalar(1));
  valid.rowRange(0, kViewPx / 2).setTo(0);  // the front half
  map.integrate(classes, valid, hal::Pose2D{}, kMetresPerPx);
  EXPECT_TRUE(map.seen(-0.5, -0.5));   // behind, right: fused
  EXPECT_FALSE(map.seen(-0.5, 0.5));   // left: unknown pixels
  EXPECT_FALSE(map.seen(0.5, -0.5));   // front: invalid pixels
  EXPECT_FALSE(map.seen(-1.5, -0.1));  // beyond max_range_m
}

TEST(FusedMap, TheGridScrollsWithTheCameraAndForgetsWhatFallsOff) {
  FusedMapParams params;
  params.cells = 128;  // 5.12 m
  params.max_range_m = 1.5;
  FusedMap map(params);
  map.integrate(wallAhead(1.0), cv::Mat(), hal::Pose2D{}, kMetresPerPx);
  ASSERT_EQ(map.cell(1.2, 0.0), MapCell::kBlocked);
  // A step that keeps the view inside the grid does not scroll.
  const double x_min = map.xMin();
  map.integrate(wallAhead(10.0), cv::Mat(), hal::Pose2D{0.5, 0.0, 0.0}, kMetresPerPx);
  EXPECT_DOUBLE_EQ(map.xMin(), x_min);
  // 2 m on, the view would leave the grid: it recentres and keeps the overlap.
  map.integrate(wallAhead(10.0), cv::Mat(), hal::Pose2D{2.0, 3.0, 0.0}, kMetresPerPx);
  EXPECT_NEAR(map.xMin(), 2.0 - 2.56, params.cell_m);
  EXPECT_NEAR(map.yMin(), 3.0 - 2.56, params.cell_m);
  EXPECT_TRUE(map.seen(0.5, 0.6));
  EXPECT_FALSE(map.seen(0.0, -0.5));  // fell off the southern edge
  // Far away, everything old is gone.
  map.integrate(wallAhead(10.0), cv::Mat(), hal::Pose2D{50.0, 0.0, 0.0}, kMetresPerPx);
  EXPECT_FALSE(map.seen(2.0, 3.0));
  EXPECT_TRUE(map.seen(50.5, 0.0));
}

TEST(FusedMap, ACropCarriesBothProbabilitiesAndZerosWhereUnseen) {
  FusedMap map;
  map.integrate(wallAhead(1.0), cv::Mat(), hal::Pose2D{}, kMetresPerPx);
  // 8 cm cells, 6.4 m square, centred on the robot: the view covers the middle.
  const FusedMapCrop crop = map.crop(0.0, 0.0, 80, 80, 0.08);
  ASSERT_EQ(crop.width, 80);
  ASSERT_EQ(crop.p_free.size(), 80U * 80U);
  EXPECT_DOUBLE_EQ(crop.x_min_m, -3.2);
  const auto at = [&](double x, double y) {
    const int col = static_cast<int>((x - crop.x_min_m) / crop.cell_m);
    const int row = static_cast<int>((y - crop.y_min_m) / crop.cell_m);
    return static_cast<size_t>(row * crop.width + col);
  };
  EXPECT_GT(crop.p_free[at(0.5, 0.0)], 150);
  EXPECT_GT(crop.p_obstacle[at(1.5, 0.0)], 150);
  EXPECT_EQ(crop.p_free[at(0.5, 0.0)] + crop.p_obstacle[at(0.5, 0.0)], 255);
  EXPECT_EQ(crop.p_free[at(-3.0, -3.0)], 0);  // unseen: both zero
  EXPECT_EQ(crop.p_obstacle[at(-3.0, -3.0)], 0);
  // A crop finer than the grid samples it.
  const FusedMapCrop fine = map.crop(1.5, 0.0, 10, 10, 0.01);
  EXPECT_GT(fine.p_obstacle[55], 150);
}

TEST(FusedMap, ClearForgetsEverything) {
  FusedMap map;
  map.integrate(wallAhead(1.0), cv::Mat(), hal::Pose2D{}, kMetresPerPx);
  map.clear();
  EXPECT_FALSE(map.seen(0.5, 0.0));
  EXPECT_EQ(map.cell(1.5, 0.0), MapCell::kUnseen);
}

TEST(FusedMap, MalformedViewsAreIgnored) {
  FusedMap map;
  EXPECT_EQ(map.integrate(cv::Mat(), cv::Mat(), hal::Pose2D{}, kMetresPerPx), 0);
  EXPECT_EQ(map.integrate(cv::Mat(10, 10, CV_8UC3), cv::Mat(), hal::Pose2D{}, kMetresPerPx), 0);
  EXPECT_EQ(map.integrate(wallAhead(1.0), cv::Mat(), hal::Pose2D{}, 0.0), 0);
}

}  // namespace
}  // namespace autochroma::freespace
