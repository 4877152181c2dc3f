// The bird-eye view: eqs. 1-3 against the parabolic mirror's geometry, and a
// whole omni image resampled onto the floor.
#include "freespace/bird_eye.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace autochroma::freespace {
namespace {

// A floor point at distance d seen from a viewpoint at height H arrives at
// theta = atan(d / H) from the vertical; the parabolic mirror puts it at radius
// h tan(theta / 2) (Nayar). Written from the geometry, not from eqs. 1-3.
double mirrorRadius(double d_m, double height_m, double h_px) {
  return h_px * std::tan(std::atan2(d_m, height_m) / 2.0);
}

TEST(NayarProjection, MatchesTheMirrorGeometry) {
  const double h = 150.0;
  const double z = 50.0;  // px; the plane is z px below the viewpoint
  for (double x : {-120.0, -10.0, 0.0, 3.0, 40.0, 200.0}) {
    for (double y : {-90.0, 0.0, 7.0, 160.0}) {
      if (x == 0.0 && y == 0.0) continue;
      const OmniOffset o = nayarProjection(x, y, z, h);
      const double r = mirrorRadius(std::hypot(x, y), z, h);
      EXPECT_NEAR(std::hypot(o.x_omni, o.y_omni), r, 1e-9) << x << "," << y;
      EXPECT_NEAR(std::atan2(o.y_omni, o.x_omni), std::atan2(y, x), 1e-9);
    }
  }
  // Straight down lands on the centre; towards the horizon on the h circle.
  const OmniOffset centre = nayarProjection(0.0, 0.0, z, h);
  EXPECT_NEAR(centre.x_omni, 0.0, 1e-12);
  const OmniOffset far = nayarProjection(1e9, 0.0, z, h);
  EXPECT_NEAR(far.x_omni, h, 1e-3);
}

TEST(BirdEyeView, PixelsAndFloorPointsAreInverse) {
  const BirdEyeView view(hal::OmniIntrinsics{}, BirdEyeParams{});
  for (int row : {0, 17, 250, 499}) {
    for (int col : {0, 101, 249, 499}) {
      double x = 0, y = 0, c = 0, r = 0;
      view.groundOfPixel(col, row, x, y);
      view.pixelOfGround(x, y, c, r);
      EXPECT_NEAR(c, col + 0.5, 1e-9);
      EXPECT_NEAR(r, row + 0.5, 1e-9);
    }
  }
  // Forward is up the view and left is left, in the omni image as well.
  double x = 0, y = 0;
  view.groundOfPixel(250, 10, x, y);
  EXPECT_GT(x, 3.5);
  EXPECT_NEAR(y, -0.008, 1e-9);
  double u = 0, v = 0;
  view.omniOfGround(2.0, 0.0, u, v);
  EXPECT_NEAR(u, 200.0, 1e-9);
  EXPECT_LT(v, 200.0);
  view.omniOfGround(0.0, 2.0, u, v);
  EXPECT_LT(u, 200.0);
  EXPECT_NEAR(v, 200.0, 1e-9);
}

TEST(BirdEyeView, MaskLeavesOutTheBodyAndKeepsTheFloor) {
  hal::OmniIntrinsics omni;
  const BirdEyeView view(omni, BirdEyeParams{});
  const cv::Mat& valid = view.validMask();
  EXPECT_EQ(valid.at<uint8_t>(250, 250), 0);  // the robot itself
  EXPECT_EQ(valid.at<uint8_t>(250, 5), 1);    // 4 m to the left
  // The body disc of radius 40 px: its edge on the floor, through eqs. 1-3.
  const double theta = 2.0 * std::atan(omni.body_mask_radius_px / omni.horizon_radius_px);
  const double body_floor_m = omni.viewpoint_height_m * std::tan(theta);
  double c = 0, r = 0;
  view.pixelOfGround(body_floor_m * 1.1, 0.0, c, r);
  EXPECT_EQ(valid.at<uint8_t>(static_cast<int>(r), static_cast<int>(c)), 1);
  view.pixelOfGround(body_floor_m * 0.9, 0.0, c, r);
  EXPECT_EQ(valid.at<uint8_t>(static_cast<int>(r), static_cast<int>(c)), 0);
}

// An omni image painted from a floor checkerboard through the inverse mirror
// model comes out of the bird-eye view as the checkerboard.
TEST(BirdEyeView, ResamplesAFloorCheckerboard) {
  const hal::OmniIntrinsics omni;
  const BirdEyeView view(omni, BirdEyeParams{});
  const double square_m = 0.25;
  const auto checker = [&](double x, double y) {
    return (static_cast<int>(std::floor(x / square_m)) +
            static_cast<int>(std::floor(y / square_m))) &
           1;
  };
  hal::Frame frame(omni.width_px, omni.height_px);
  for (int v = 0; v < omni.height_px; ++v) {
    for (int u = 0; u < omni.width_px; ++u) {
      const double du = omni.center_x_px - (u + 0.5);  // left
      const double dv = omni.center_y_px - (v + 0.5);  // forward
      const double r = std::hypot(du, dv);
      const double theta = 2.0 * std::atan(r / omni.horizon_radius_px);
      uint8_t* p = frame.pixel(u, v);
      p[1] = p[2] = 128;
      if (theta >= std::numbers::pi / 2 - 0.01) {
        p[0] = 128;
        continue;
      }
      const double d = omni.viewpoint_height_m * std::tan(theta);
      const double x = r > 0 ? d * dv / r : 0.0;
      const double y = r > 0 ? d * du / r : 0.0;
      p[0] = checker(x, y) != 0 ? 230 : 20;
    }
  }
  cv::Mat be;
  view.remap(frame, be);
  ASSERT_EQ(be.rows, 500);
  ASSERT_EQ(be.type(), CV_8UC3);
  int agree = 0, total = 0;
  for (int row = 0; row < 500; row += 3) {
    for (int col = 0; col < 500; col += 3) {
      double x = 0, y = 0;
      view.groundOfPixel(col, row, x, y);
      if (std::hypot(x, y) > 3.0 || view.validMask().at<uint8_t>(row, col) == 0) continue;
      // Skip pixels near a square's edge, where interpolation blends the two.
      const double fx = std::fmod(std::abs(x), square_m), fy = std::fmod(std::abs(y), square_m);
      if (std::min(fx, square_m - fx) < 0.04 || std::min(fy, square_m - fy) < 0.04) continue;
      ++total;
      const bool bright = be.at<cv::Vec3b>(row, col)[0] > 125;
      agree += bright == (checker(x, y) != 0) ? 1 : 0;
    }
  }
  ASSERT_GT(total, 2000);
  EXPECT_GT(static_cast<double>(agree) / total, 0.99);
}

}  // namespace
}  // namespace autochroma::freespace
