#include "hal/frontends.hpp"

#include <gtest/gtest.h>

#include <limits>

namespace autochroma::hal {
namespace {

TEST(HeadFrontEnd, ClampsToTheJointLimits) {
  const HeadLimits limits;
  bool clamped = false;
  const HeadAngles inside = clampHead({0.5, -0.2}, limits, &clamped);
  EXPECT_FALSE(clamped);
  EXPECT_DOUBLE_EQ(inside.pan_rad, 0.5);
  const HeadAngles out = clampHead({3.0, -3.0}, limits, &clamped);
  EXPECT_TRUE(clamped);
  EXPECT_DOUBLE_EQ(out.pan_rad, limits.pan_max_rad);
  EXPECT_DOUBLE_EQ(out.tilt_rad, limits.tilt_min_rad);
}

TEST(RangeFrontEnd, AcceptsAGoodScan) {
  RangeScan scan{-1.57, 0.0087, 8.0, {1.0F, 2.5F, 8.0F, 0.0F}, 10, false};
  EXPECT_EQ(validateScan(scan), "");
  EXPECT_TRUE(scan.valid);
}

TEST(RangeFrontEnd, RejectsMalformedScans) {
  RangeScan empty{0, 0.01, 8.0, {}, 0, true};
  EXPECT_EQ(validateScan(empty), "no beams");
  EXPECT_FALSE(empty.valid);
  RangeScan bad_increment{0, 0.0, 8.0, {1.0F}, 0, true};
  EXPECT_NE(validateScan(bad_increment), "");
  RangeScan bad_max{0, 0.01, -1.0, {1.0F}, 0, true};
  EXPECT_NE(validateScan(bad_max), "");
  RangeScan nan_beam{0, 0.01, 8.0, {1.0F, std::numeric_limits<float>::quiet_NaN()}, 0, true};
  EXPECT_NE(validateScan(nan_beam).find("beam 1"), std::string::npos);
  RangeScan too_far{0, 0.01, 8.0, {9.0F}, 0, true};
  EXPECT_NE(validateScan(too_far).find("beam 0"), std::string::npos);
  RangeScan negative{0, 0.01, 8.0, {-0.5F}, 0, true};
  EXPECT_FALSE(validateScan(negative).empty());
  EXPECT_FALSE(negative.valid);
}

TEST(Pose, ComposeMovesInThePoseFrame) {
  const Pose2D p = compose({1.0, 2.0, 1.5707963267948966}, {1.0, 0.0, 0.0});
  EXPECT_NEAR(p.x_m, 1.0, 1e-12);
  EXPECT_NEAR(p.y_m, 3.0, 1e-12);
  EXPECT_NEAR(wrapAngle(7.0), 7.0 - 2 * 3.141592653589793, 1e-12);
}

}  // namespace
}  // namespace autochroma::hal
