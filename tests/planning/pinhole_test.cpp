// The pinhole model the detector, expectedView() and the floor's pixels
// share: columns and bearings, rows and elevations, distances from known
// heights, the tilted projection of a point, and the floor under a pixel.
#include "planning/pinhole.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "planning/target_pose.hpp"

namespace autochroma::planning {
namespace {

const hal::CameraIntrinsics kCamera{};  // the ERS-7's 208 x 160, 56.9 x 45.2 degrees

TEST(Pinhole, TheFieldOfViewSpansTheImage) {
  const PinholeCamera p(kCamera);
  EXPECT_NEAR(p.bearingOfColumn(0.0), kCamera.fov_horizontal_rad / 2, 1e-12);
  EXPECT_NEAR(p.bearingOfColumn(kCamera.width_px), -kCamera.fov_horizontal_rad / 2, 1e-12);
  EXPECT_EQ(p.bearingOfColumn(kCamera.width_px / 2.0), 0.0);
  EXPECT_NEAR(p.elevationOfRow(0.0, 0.0), kCamera.fov_vertical_rad / 2, 1e-12);
  EXPECT_NEAR(p.horizonRow(0.0), kCamera.height_px / 2.0, 1e-12);
  EXPECT_LT(p.horizonRow(-0.2), kCamera.height_px / 2.0) << "looking down lifts the horizon";
}

TEST(Pinhole, ColumnsAndRowsInvertBearingsAndElevations) {
  const PinholeCamera p(kCamera);
  for (double b : {-0.45, -0.1, 0.0, 0.2, 0.4})
    EXPECT_NEAR(p.bearingOfColumn(p.columnOfBearing(b)), b, 1e-12);
  for (double tilt : {-0.3, 0.0, 0.12}) {
    for (double e : {-0.5, -0.05, 0.1, 0.3})
      EXPECT_NEAR(p.elevationOfRow(p.rowOfElevation(e, tilt), tilt), e, 1e-12);
  }
}

TEST(Pinhole, AKnownHeightGivesTheDistance) {
  // A goal 0.3 m tall standing on the floor 1.7 m away, the lens 0.18 m up.
  const PinholeCamera p(kCamera);
  const double tilt = -0.1;
  const double d = 1.7;
  const double top = p.rowOfElevation(std::atan2(0.3 - 0.18, d), tilt);
  const double foot = p.rowOfElevation(std::atan2(0.0 - 0.18, d), tilt);
  EXPECT_NEAR(p.distanceFromRows(top, foot, 0.3, 0.0, tilt), d, 1e-9);
  EXPECT_NEAR(p.distanceFromRow(foot, 0.0, 0.18, tilt), d, 1e-9);
  EXPECT_LT(p.distanceFromRows(foot, top, 0.3, 0.0, tilt), 0.0) << "rows upside down";
  EXPECT_LT(p.distanceFromRow(p.horizonRow(tilt), 0.0, 0.18, tilt), 0.0) << "the horizon";
  // And its width: 0.8 m at that distance, straight ahead.
  const double half = std::atan(0.4 / d);
  EXPECT_NEAR(p.widthInImagePx(0.8, d, 0.0), p.columnOfBearing(-half) - p.columnOfBearing(half),
              1e-9);
  EXPECT_LT(p.widthInImagePx(0.8, d, 1.5), 0.0) << "beside the lens";
}

TEST(Pinhole, ALensPointProjectsAsItsBearingAndElevation) {
  const PinholeCamera p(kCamera);
  // Level head: a point ahead and to the left shows at its bearing's column.
  const ImagePoint level = p.projectLensPoint(2.0, 0.5, 0.0, 0.0, 0.05);
  EXPECT_NEAR(level.x_px, kCamera.width_px / 2.0 - p.focalHorizontalPx() * 0.5 / 2.0, 1e-9);
  EXPECT_NEAR(level.y_px, p.horizonRow(0.0), 1e-9);
  // Tilted up by e, a point at elevation e lies on the optical axis.
  const double e = 0.2;
  const ImagePoint axis = p.projectLensPoint(std::cos(e), 0.0, std::sin(e), e, 0.05);
  EXPECT_NEAR(axis.x_px, kCamera.width_px / 2.0, 1e-9);
  EXPECT_NEAR(axis.y_px, kCamera.height_px / 2.0, 1e-9);
}

TEST(Pinhole, TheFloorUnderAPixelProjectsBackToIt) {
  const PinholeCamera p(kCamera);
  const hal::Pose2D robot{0.5, -0.3, 0.7};
  const hal::CameraPose lens{0.18, 0.2, -0.3};
  const double x = 140.5;
  const double y = 120.5;
  const auto floor = p.floorPointAt(x, y, robot, lens);
  ASSERT_TRUE(floor.has_value());
  const double dx = floor->x_m - robot.x_m;
  const double dy = floor->y_m - robot.y_m;
  const double bearing = hal::wrapAngle(std::atan2(dy, dx) - robot.theta_rad - lens.pan_rad);
  EXPECT_NEAR(p.columnOfBearing(bearing), x, 1e-9);
  const double ahead = std::hypot(dx, dy) * std::cos(bearing);
  EXPECT_NEAR(p.rowOfElevation(std::atan2(-lens.height_m, ahead), lens.tilt_rad), y, 1e-9);
  EXPECT_FALSE(p.floorPointAt(x, 10.0, robot, lens)) << "above the horizon";
  EXPECT_FALSE(p.floorPointAt(x, y, robot, {0.0, 0.0, -0.3})) << "a lens on the floor";
}

TEST(Pinhole, ExpectedViewProjectsThroughIt) {
  const PinholeCamera p(kCamera);
  CandidateRegion post{"post", 0, 1.2, 0.4, 0.15, 0.1, 0.3, {}};
  const hal::Pose2D robot{0.0, 0.0, 0.1};
  const hal::CameraPose lens{0.18, 0.0, -0.1};
  const ExpectedView v = expectedView(post, robot, kCamera, lens);
  ASSERT_TRUE(v.visible);
  EXPECT_EQ(v.center_x_px, p.columnOfBearing(v.bearing_rad));
  EXPECT_EQ(v.center_y_px,
            p.rowOfElevation(std::atan2(post.z_m - lens.height_m, v.distance_m), lens.tilt_rad));
  EXPECT_EQ(v.width_px, p.focalHorizontalPx() * post.width_m / v.distance_m);
}

TEST(Pinhole, ImpossibleIntrinsicsAreRefusedNamingWhy) {
  EXPECT_TRUE(checkIntrinsics(kCamera).ok());
  hal::CameraIntrinsics c = kCamera;
  c.height_px = 0;
  ASSERT_FALSE(checkIntrinsics(c).ok());
  EXPECT_NE(checkIntrinsics(c).error().find("height_px"), std::string::npos);
  c = kCamera;
  c.fov_horizontal_rad = std::numbers::pi;
  ASSERT_FALSE(checkIntrinsics(c).ok());
  EXPECT_NE(checkIntrinsics(c).error().find("fields of view"), std::string::npos);
  c.fov_horizontal_rad = std::nan("");
  EXPECT_FALSE(checkIntrinsics(c).ok());
}

}  // namespace
}  // namespace autochroma::planning
