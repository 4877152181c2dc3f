// The simulated legs and camera: slippage, odometry, collisions, the head,
// determinism and fault injection.
#include "sim/sim_robot.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

constexpr const char* kWorld = R"(
name: "robot"
colors: "yellow"
field { x_min_m: -3 x_max_m: 3 y_min_m: -2 y_max_m: 2 }
objects { label: "box" color: "yellow" geometry: BOX width_m: 2 depth_m: 0.2 height_m: 0.3
          position { x_m: 1.5 y_m: 0 z_m: 0.15 } }
sim { ambient: 1 room { albedo { r: 100 g: 100 b: 100 } } }
)";

Scene scene() {
  return buildScene(planning::parseWorld(kWorld, "robot").value()).value();
}

void walkFor(SimRobot& robot, const hal::WalkCommand& cmd, double seconds) {
  robot.walk(cmd);
  for (int i = 0; i < static_cast<int>(seconds * 30); ++i)
    robot.advance(1.0 / 30);
}

TEST(SimRobot, SlippageLosesMotionThatOdometryStillReports) {
  const Scene s = scene();
  SimRobotParams p;
  p.slippage = 0.1;
  p.odometry_noise = 0.0;
  SimRobot robot(s, p, {-2, 1, 0}, 0.18, 1);
  walkFor(robot, {0.2, 0, 0}, 5.0);  // 1 m commanded
  const hal::Odometry odo = robot.readOdometry();
  EXPECT_NEAR(odo.dx_m, 1.0, 1e-9);
  EXPECT_NEAR(robot.truePose().x_m - (-2.0), 0.9, 0.03);
  // Read once: the next read starts from zero.
  EXPECT_EQ(robot.readOdometry().dx_m, 0.0);
}

TEST(SimRobot, ObjectsBlockTheBody) {
  const Scene s = scene();
  SimRobot robot(s, SimRobotParams{}, {0, 0, 0}, 0.18, 1);
  walkFor(robot, {0.3, 0, 0}, 10.0);
  EXPECT_TRUE(robot.stalled());
  EXPECT_LT(robot.truePose().x_m, 1.4 - 0.12 + 1e-6);
  EXPECT_GT(robot.truePose().x_m, 1.0);
}

TEST(SimRobot, ABodyWalkingObliquelyIntoASolidSlidesAlongItsFace) {
  const Scene s = scene();
  // 30 degrees off the box's x = 1.4 face (it spans y = -1 .. 1).
  SimRobot robot(s, SimRobotParams{}, {1.0, -0.5, std::numbers::pi / 6}, 0.18, 1);
  walkFor(robot, {0.3, 0, 0}, 6.0);
  EXPECT_TRUE(robot.stalled());
  EXPECT_LT(robot.truePose().x_m, 1.4 - 0.12 + 1e-6);
  // Held at the face, it would have stopped at y = -0.34; sliding, it keeps
  // the half of the 1.8 m commanded that runs along the face.
  EXPECT_GT(robot.truePose().y_m, 0.1);
  EXPECT_LT(robot.truePose().y_m, 0.45);
}

TEST(SimRobot, ABodyGrazingACornerIsPushedPastIt) {
  const Scene s = scene();
  // The box's corner is at (1.4, 1.0): a walk along y = 1.06 clips it with the
  // body's 0.12 m radius. The corner pushes the body aside, and it walks on.
  SimRobot robot(s, SimRobotParams{}, {0.5, 1.06, 0}, 0.18, 1);
  walkFor(robot, {0.3, 0, 0}, 8.0);
  EXPECT_GT(robot.truePose().x_m, 2.0);
  EXPECT_GE(robot.truePose().y_m, 1.0 + 0.12 - 1e-6);
}

TEST(SimRobot, ABodyStartedAgainstASolidBacksAwayButGoesNoDeeper) {
  const Scene s = scene();
  // The box's face is at x = 1.4; the body's radius 0.12 reaches into it.
  SimRobot robot(s, SimRobotParams{}, {1.35, 0, 0}, 0.18, 1);
  walkFor(robot, {0.3, 0, 0}, 1.0);
  EXPECT_TRUE(robot.stalled());
  EXPECT_EQ(robot.truePose().x_m, 1.35);
  walkFor(robot, {-0.3, 0, 0}, 1.0);
  EXPECT_FALSE(robot.stalled());
  EXPECT_LT(robot.truePose().x_m, 1.2);
}

TEST(SimRobot, DeterministicUnderASeed) {
  const Scene s = scene();
  SimRobot a(s, SimRobotParams{}, {-2, 0, 0}, 0.18, 5);
  SimRobot b(s, SimRobotParams{}, {-2, 0, 0}, 0.18, 5);
  SimRobot c(s, SimRobotParams{}, {-2, 0, 0}, 0.18, 6);
  for (SimRobot* r : {&a, &b, &c})
    walkFor(*r, {0.2, 0, 0.3}, 3.0);
  EXPECT_EQ(a.truePose().x_m, b.truePose().x_m);
  EXPECT_EQ(a.truePose().theta_rad, b.truePose().theta_rad);
  EXPECT_NE(a.truePose().x_m, c.truePose().x_m);
}

TEST(SimRobot, HeadMovesAtTheJointRateAndJerksOnlyWhileWalking) {
  const Scene s = scene();
  SimRobot robot(s, SimRobotParams{}, {0, 0, 0}, 0.18, 1);
  robot.setHead({0.6, 0.0});
  robot.advance(0.1);  // 3 rad/s: 0.3 rad
  EXPECT_NEAR(robot.head().pan_rad, 0.3, 1e-9);
  robot.advance(0.2);
  EXPECT_NEAR(robot.head().pan_rad, 0.6, 1e-9);
  EXPECT_NEAR(robot.lens().yaw_rad, 0.6, 1e-9);  // standing: no jerk
  robot.walk({0.2, 0, 0});
  robot.advance(1.0 / 30);
  EXPECT_NE(robot.lens().yaw_rad, 0.6);
}

TEST(SimCamera, FramesCarryClockTimeAndSequenceAndFailOnRequest) {
  const Scene s = scene();
  Renderer renderer(s, hal::CameraIntrinsics{});
  SimRobot robot(s, SimRobotParams{}, {0, 0, 0}, 0.18, 1);
  hal::ManualClock clock(1000);
  SimCamera camera(renderer, robot, clock, 2);
  auto f0 = camera.grab();
  clock.advanceUs(33333);
  auto f1 = camera.grab();
  ASSERT_TRUE(f0 && f1);
  EXPECT_EQ(f0->sequence + 1, f1->sequence);
  EXPECT_EQ(f1->timestamp_us, 34333);
  EXPECT_EQ(camera.lastView().truth.size(), 208U * 160U);
  camera.setFailure(hal::CameraStatus::kLost);
  hal::CameraStatus status = hal::CameraStatus::kOk;
  EXPECT_FALSE(camera.grab(&status));
  EXPECT_EQ(status, hal::CameraStatus::kLost);
}

}  // namespace
}  // namespace autochroma::sim
