// The SICK LMS200-like laser: distances to what it faces within the noise,
// exactly the maximum range where nothing is in range, 180 degrees of beams
// in the robot's frame, timing from the clock, scans a consumer accepts.
#include "sim/laser_scanner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "hal/frontends.hpp"
#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A 24 m room (beyond the laser's 8 m) with a wall across +x whose face is at
// x = 1.95, a post on the left, and a low slab the beams pass over.
world::World testWorld() {
  auto w = planning::parseWorld(R"(
name: "laser"
colors: "wall"
field { x_min_m: -10 x_max_m: 10 y_min_m: -10 y_max_m: 10 }
objects { label: "wall" color: "wall" geometry: BOX width_m: 2 depth_m: 0.1 height_m: 1.2
          position { x_m: 2 y_m: 0 z_m: 0.6 } }
objects { label: "post" color: "wall" geometry: CYLINDER width_m: 0.2 height_m: 1
          position { x_m: 0.14 y_m: 1.5 z_m: 0.5 } }
objects { label: "slab" color: "wall" geometry: BOX width_m: 1 depth_m: 1 height_m: 0.1
          position { x_m: 0.14 y_m: -1.5 z_m: 0.05 } }
wheeled { laser { mount_x_m: 0.14 mount_height_m: 0.2 fov_deg: 180 step_deg: 0.5
                  max_range_m: 8 range_sigma_m: 0.01 scan_rate_hz: 10 } }
sim { room_bounds { x_min_m: -12 x_max_m: 12 y_min_m: -12 y_max_m: 12 } }
)",
                                "laser");
  EXPECT_TRUE(w) << w.error();
  return w.value();
}

struct Rig {
  explicit Rig(const world::World& w, const hal::Pose2D& pose = {0, 0, 0}, uint64_t seed = 1)
      : scene(buildScene(w).value()),
        robot(scene, wheeledParams(w), pose, 1),
        laser(scene, laserParams(w), robot, clock, seed) {}
  Scene scene;
  hal::ManualClock clock{1'000'000};
  WheeledRobot robot;
  SimLaser laser;
};

size_t beamAt(const hal::RangeScan& scan, double angle_rad) {
  return static_cast<size_t>(std::lround((angle_rad - scan.start_angle_rad) / scan.increment_rad));
}

TEST(SimLaser, CoversHalfACircleInTheRobotFrameAndPassesValidation) {
  Rig rig(testWorld());
  hal::RangeScan scan;
  ASSERT_TRUE(rig.laser.read(scan));
  EXPECT_EQ(scan.ranges_m.size(), 361U);
  EXPECT_NEAR(scan.start_angle_rad, -kPi / 2, 1e-12);
  EXPECT_NEAR(scan.increment_rad, kPi / 360, 1e-12);
  EXPECT_NEAR(scan.start_angle_rad + 360 * scan.increment_rad, kPi / 2, 1e-9);
  EXPECT_DOUBLE_EQ(scan.max_range_m, 8.0);
  EXPECT_TRUE(scan.valid);
  EXPECT_EQ(hal::validateScan(scan), "");
  EXPECT_EQ(scan.timestamp_us, 1'000'000);
}

TEST(SimLaser, ReadsTheWallItFacesWithinTheNoise) {
  Rig rig(testWorld());
  hal::RangeScan scan;
  ASSERT_TRUE(rig.laser.read(scan));
  // From the mount at x = 0.14 to the face at x = 1.95: 1.81 m ahead, and
  // 1.81 / cos(a) at bearing a while the beam stays on the 2 m wide wall.
  int checked = 0;
  double sum = 0, sq = 0;
  for (double a = -0.45; a <= 0.45; a += 0.05) {
    const float r = scan.ranges_m[beamAt(scan, a)];
    const double want = 1.81 / std::cos(a);
    EXPECT_NEAR(r, want, 0.04) << a;  // 4 sigma
    sum += r - want;
    sq += (r - want) * (r - want);
    ++checked;
  }
  EXPECT_EQ(checked, 19);
  EXPECT_NEAR(sum / checked, 0.0, 0.01);
  EXPECT_GT(std::sqrt(sq / checked), 0.004);  // there is noise
  // The post on the left, 1.5 m from the mount, minus its 0.1 m radius.
  EXPECT_NEAR(scan.ranges_m[beamAt(scan, kPi / 2)], 1.4, 0.04);
  // The slab on the right is below the beams: nothing within 8 m there.
  EXPECT_EQ(scan.ranges_m[beamAt(scan, -kPi / 2)], 8.0F);
}

TEST(SimLaser, BeamsThatHitNothingReturnExactlyTheMaximumRange) {
  // Backwards from the wall: the room's far wall is 12 m away.
  Rig rig(testWorld(), {0, 0, kPi});
  hal::RangeScan scan;
  ASSERT_TRUE(rig.laser.read(scan));
  int max_beams = 0;
  for (float r : scan.ranges_m) {
    EXPECT_LE(r, 8.0F);
    if (r == 8.0F) ++max_beams;
  }
  EXPECT_GT(max_beams, 300);  // all but the post's few
  // Near a room wall the beams hit it instead.
  rig.robot.teleport({-9, 0, kPi});
  rig.clock.advanceSeconds(0.1);
  ASSERT_TRUE(rig.laser.read(scan));
  EXPECT_NEAR(scan.ranges_m[beamAt(scan, 0)], 12 - 9 - 0.14, 0.04);
}

TEST(SimLaser, NoiselessRangesFollowTheTruePose) {
  Rig rig(testWorld());
  std::vector<float> ranges;
  rig.laser.trueRanges({1.0, 0.0, 0.0}, ranges);
  EXPECT_NEAR(ranges[180], 1.95 - 1.14, 1e-5);
  // Turned left by 90 degrees, the wall is now on the right: beam 0.
  rig.laser.trueRanges({1.0, 0.0, kPi / 2}, ranges);
  EXPECT_NEAR(ranges[0], 0.95, 1e-5);
}

TEST(SimLaser, ScansComeAtTheScanRateOfTheClock) {
  Rig rig(testWorld());
  hal::RangeScan scan;
  ASSERT_TRUE(rig.laser.read(scan));
  EXPECT_FALSE(rig.laser.read(scan));
  rig.clock.advanceSeconds(0.05);
  EXPECT_FALSE(rig.laser.read(scan));
  rig.clock.advanceSeconds(0.05);
  ASSERT_TRUE(rig.laser.read(scan));
  EXPECT_EQ(scan.timestamp_us, 1'100'000);
  // Late readers get the latest scan, not a backlog.
  rig.clock.advanceSeconds(1.0);
  EXPECT_TRUE(rig.laser.read(scan));
  EXPECT_FALSE(rig.laser.read(scan));
  rig.laser.setFailure(true);
  rig.clock.advanceSeconds(1.0);
  EXPECT_FALSE(rig.laser.read(scan));
  rig.laser.setFailure(false);
  EXPECT_TRUE(rig.laser.read(scan));
}

TEST(SimLaser, DeterministicUnderASeed) {
  const world::World w = testWorld();
  Rig a(w, {0, 0, 0.2}, 9);
  Rig b(w, {0, 0, 0.2}, 9);
  Rig c(w, {0, 0, 0.2}, 10);
  hal::RangeScan sa, sb, sc;
  ASSERT_TRUE(a.laser.read(sa));
  ASSERT_TRUE(b.laser.read(sb));
  ASSERT_TRUE(c.laser.read(sc));
  EXPECT_EQ(sa.ranges_m, sb.ranges_m);
  EXPECT_NE(sa.ranges_m, sc.ranges_m);
}

}  // namespace
}  // namespace autochroma::sim
