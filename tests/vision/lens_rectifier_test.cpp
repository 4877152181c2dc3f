// The rectifier against the distortion model: identity for a pinhole, the
// centre kept, every output pixel one the camera delivered.
#include "vision/lens_rectifier.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "hal/lens_distortion.hpp"

namespace autochroma::vision {
namespace {

hal::Frame gradient() {
  hal::Frame f(208, 160);
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 208; ++x) {
      uint8_t* p = f.pixel(x, y);
      p[0] = static_cast<uint8_t>(x);
      p[1] = static_cast<uint8_t>(y);
      p[2] = static_cast<uint8_t>((x * 7 + y * 13) % 251);
    }
  }
  f.timestamp_us = 1234;
  f.sequence = 9;
  return f;
}

TEST(LensRectifier, APinholeLensChangesNothing) {
  const LensRectifier r{hal::CameraIntrinsics{}};
  EXPECT_TRUE(r.identity());
  const hal::Frame f = gradient();
  EXPECT_EQ(r.rectify(f).pixels, f.pixels);
}

TEST(LensRectifier, ReadsEachPinholePixelWhereTheLensPutIt) {
  hal::CameraIntrinsics c;
  c.distortion_k1 = -0.1;
  const LensRectifier r(c);
  ASSERT_FALSE(r.identity());
  const hal::Frame f = gradient();
  const hal::Frame out = r.rectify(f);
  EXPECT_EQ(out.timestamp_us, 1234);
  EXPECT_EQ(out.sequence, 9U);
  // The centre stays; the corner is read from nearer the centre (barrel).
  EXPECT_EQ(out.pixel(104, 80)[0], 104);
  EXPECT_EQ(out.pixel(104, 80)[1], 80);
  const hal::PinholeGeometry g = hal::pinholeGeometry(c);
  const double xn = (0.5 - g.cx) / g.fx, yn = (0.5 - g.cy) / g.fy;
  const double k = hal::distortionFactor(c, xn * xn + yn * yn);
  EXPECT_EQ(out.pixel(0, 0)[0], static_cast<int>(std::floor(g.cx + g.fx * xn * k)));
  EXPECT_EQ(out.pixel(0, 0)[1], static_cast<int>(std::floor(g.cy + g.fy * yn * k)));
  EXPECT_GT(out.pixel(0, 0)[0], 2);
  // Nearest neighbour: no colour the camera did not deliver.
  std::set<uint32_t> delivered;
  for (size_t i = 0; i < f.pixels.size(); i += 3)
    delivered.insert(
        static_cast<uint32_t>(f.pixels[i] << 16 | f.pixels[i + 1] << 8 | f.pixels[i + 2]));
  for (size_t i = 0; i < out.pixels.size(); i += 3) {
    ASSERT_TRUE(delivered.count(
        static_cast<uint32_t>(out.pixels[i] << 16 | out.pixels[i + 1] << 8 | out.pixels[i + 2])));
  }
}

TEST(LensRectifier, PincushionCornersTakeTheNearestEdgePixel) {
  hal::CameraIntrinsics c;
  c.distortion_k1 = 0.2;
  const LensRectifier r(c);
  EXPECT_EQ(r.sourceOf(0, 0), 0U);  // lands outside the sensor: clamped to its corner
  EXPECT_EQ(r.sourceOf(207, 159), 160U * 208 - 1);
}

// A principal point off the centre (a calibration's cx, cy) is moved to the
// centre: with no distortion the picture shifts by the offset.
TEST(LensRectifier, MovesAnOffCentrePrincipalPointToTheCentre) {
  hal::CameraIntrinsics c;
  c.principal_dx_px = 6.0;
  c.principal_dy_px = -4.0;
  const LensRectifier r(c);
  EXPECT_FALSE(r.identity());
  const hal::Frame f = gradient();
  const hal::Frame out = r.rectify(f);
  for (const auto& [x, y] : {std::pair{104, 80}, {10, 10}, {150, 120}}) {
    EXPECT_EQ(out.pixel(x, y)[0], f.pixel(x + 6, y - 4)[0]) << x << "," << y;
    EXPECT_EQ(out.pixel(x, y)[1], f.pixel(x + 6, y - 4)[1]) << x << "," << y;
  }
}

TEST(LensRectifier, AFrameOfAnotherSizePassesUnchanged) {
  hal::CameraIntrinsics c;
  c.distortion_k1 = -0.1;
  const LensRectifier r(c);
  const hal::Frame small(10, 10);
  EXPECT_EQ(r.rectify(small).width_px, 10);
}

}  // namespace
}  // namespace autochroma::vision
