// A long wall is split into stations, each sampled from in front of it
// (corridor 2: a histogram of one stretch recognised 18 % of the wall).
#include "planning/stations.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace autochroma::planning {
namespace {

constexpr double kPi = std::numbers::pi;

// Corridor 2's field, and its right wall: 9 m long, running past both ends
// of the 8 m field, its face looking along +y into the corridor.
FieldBounds corridor() {
  return {-4.0, 4.0, -1.2, 1.2};
}

CandidateRegion rightWall(double length_m = 9.0) {
  CandidateRegion w;
  w.object = "wall_right";
  w.color = 8;
  w.x_m = 0.0;
  w.y_m = -1.25;
  w.z_m = 1.3;
  w.width_m = length_m;
  w.height_m = 2.6;
  w.depth_m = 0.1;
  w.yaw_rad = kPi / 2;
  w.face = true;
  return w;
}

TEST(Stations, ALongWallIsSplitAcrossTheFieldNearerEndFirst) {
  const hal::CameraIntrinsics camera;
  const ViewParams view;
  const auto east = samplingStations(rightWall(), {3.0, 0.0, 0.0}, camera, corridor(), view);
  ASSERT_EQ(east.size(), 3u);
  // The 8 m in front of the field, in three equal stretches, from the east.
  const double third = 8.0 / 3;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(east[k].x_m, 4.0 - (k + 0.5) * third, 1e-9) << k;
    EXPECT_NEAR(east[k].y_m, -1.25, 1e-9);
    EXPECT_NEAR(east[k].width_m, third, 1e-9);
    EXPECT_EQ(east[k].object, "wall_right");
    EXPECT_TRUE(east[k].face);
  }
  // From the west end the same stretches, walked the other way.
  const auto west = samplingStations(rightWall(), {-3.5, 0.5, 0.0}, camera, corridor(), view);
  ASSERT_EQ(west.size(), 3u);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(west[k].x_m, east[2 - k].x_m, 1e-9) << k;
}

TEST(Stations, TheCountFollowsWhatOneViewCovers) {
  const hal::CameraIntrinsics camera;
  const ViewParams view;
  StationParams params;
  params.max_stations = 10;
  // From 1.8 m the view spans 2 x 1.8 x tan(28.45 deg) = 1.95 m of the wall.
  const double covered = 2 * params.max_distance_m * std::tan(camera.fov_horizontal_rad / 2);
  const auto many = samplingStations(rightWall(), {}, camera, corridor(), view, params);
  EXPECT_EQ(static_cast<int>(many.size()), static_cast<int>(std::ceil(8.0 / covered)));
  // A wall just longer than the threshold, in the middle of the field: two.
  const auto two = samplingStations(rightWall(3.5), {}, camera, corridor(), view, params);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_NEAR(two[0].width_m + two[1].width_m, 3.5, 1e-9);
}

TEST(Stations, ShortFacesAndObjectsAreOneStationThemselves) {
  const hal::CameraIntrinsics camera;
  const ViewParams view;
  // The lab's 1.5 m border segment.
  const CandidateRegion border = rightWall(1.5);
  const auto one = samplingStations(border, {}, camera, corridor(), view);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_DOUBLE_EQ(one[0].width_m, 1.5);
  EXPECT_DOUBLE_EQ(one[0].x_m, 0.0);
  // A long thing that is no face (a carpet strip seen from above), the robot
  // off it.
  CandidateRegion strip = rightWall();
  strip.face = false;
  strip.on_floor = true;
  EXPECT_EQ(samplingStations(strip, {3.0, 0.0, 0.0}, camera, corridor(), view).size(), 1u);
}

TEST(Stations, AFloorUnderfootIsSampledInSeveralHeadings) {
  // crowded_centre: one view of the carpet from a corner was fitted by a
  // Gaussian that left a third of the carpet in the test views unlabelled.
  const hal::CameraIntrinsics camera;
  const ViewParams view;
  const StationParams params;
  CandidateRegion carpet;
  carpet.object = "carpet";
  carpet.on_floor = true;
  carpet.width_m = 6.0;
  carpet.height_m = 4.0;
  const auto views = samplingStations(carpet, {2.5, -1.5, 0.0}, camera, corridor(), view, params);
  ASSERT_EQ(views.size(), static_cast<size_t>(params.floor_turns) + 2);
  for (const CandidateRegion& v : views) {
    EXPECT_EQ(v.object, "carpet");
    EXPECT_DOUBLE_EQ(v.width_m, 6.0) << "each view is of the whole floor";
  }
  // Facing into it, a step left, a step right, two left..., and facing into
  // it again last, where Valid() then looks.
  const double step = params.floor_view_step_rad;
  EXPECT_DOUBLE_EQ(floorViewHeading(0.5, 0, 4, params), 0.5);
  EXPECT_NEAR(floorViewHeading(0.5, 1, 4, params), 0.5 + step, 1e-12);
  EXPECT_NEAR(floorViewHeading(0.5, 2, 4, params), 0.5 - step, 1e-12);
  EXPECT_DOUBLE_EQ(floorViewHeading(0.5, 3, 4, params), 0.5);
  EXPECT_NEAR(floorViewHeading(0.5, 3, 6, params), 0.5 + 2 * step, 1e-12);
  EXPECT_DOUBLE_EQ(floorViewHeading(0.5, 5, 6, params), 0.5);
  EXPECT_NEAR(floorViewHeading(kPi - 0.1, 1, 4, params), -kPi - 0.1 + step, 1e-12) << "wrapped";
  // A floor seen from off it is one station, and one view is one station.
  EXPECT_EQ(samplingStations(carpet, {4.0, 0.0, 0.0}, camera, corridor(), view, params).size(), 1u);
  StationParams one = params;
  one.floor_turns = 0;
  EXPECT_EQ(samplingStations(carpet, {2.5, -1.5, 0.0}, camera, corridor(), view, one).size(), 1u);
}

TEST(Stations, StationsStandCloserAndFaceTheirStretch) {
  const hal::CameraIntrinsics camera;
  const ViewParams view;
  const StationParams params;
  // One station keeps the view's own distance; several stand within reach of the wall.
  EXPECT_DOUBLE_EQ(stationView(view, false, params).max_distance_m, view.max_distance_m);
  const ViewParams near = stationView(view, true, params);
  EXPECT_DOUBLE_EQ(near.max_distance_m, params.max_distance_m);
  const auto stations = samplingStations(rightWall(), {3.0, 0.0, 0.0}, camera, corridor(), view);
  for (const CandidateRegion& s : stations) {
    const hal::Pose2D at = bestTargetPose(s, {3.0, 0.0, 0.0}, camera, corridor(), near);
    EXPECT_NEAR(at.x_m, s.x_m, 1e-6);
    // Clear of the opposite wall, where the beacons stand.
    EXPECT_LE(at.y_m, -1.25 + params.max_distance_m + 1e-6);
    EXPECT_GT(at.y_m, 0.0);
    EXPECT_NEAR(at.theta_rad, -kPi / 2, 1e-6);
  }
}

}  // namespace
}  // namespace autochroma::planning
