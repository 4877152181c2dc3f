// The P2DX-like wheeled robot: differential drive, walls that stop it,
// odometry that drifts with slippage, determinism, the simulated operator.
#include "sim/wheeled_robot.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

// An open room with one wall across +x at x = 2 (its face at 1.95).
Scene testScene() {
  auto w = planning::parseWorld(R"(
name: "wheels"
colors: "wall"
field { x_min_m: -4 x_max_m: 4 y_min_m: -4 y_max_m: 4 }
objects { label: "wall" color: "wall" geometry: BOX width_m: 4 depth_m: 0.1 height_m: 1.2
          position { x_m: 2 y_m: 0 z_m: 0.6 } }
sim { room_bounds { x_min_m: -5 x_max_m: 5 y_min_m: -5 y_max_m: 5 } }
)",
                                "wheels");
  EXPECT_TRUE(w) << w.error();
  return buildScene(w.value()).value();
}

WheeledParams exact() {
  WheeledParams p;
  p.odometry_noise = 0;
  p.slippage = 0;
  return p;
}

void drive(WheeledRobot& robot, const hal::WalkCommand& command, double seconds) {
  robot.walk(command);
  const int n = static_cast<int>(std::ceil(seconds / 0.05 - 1e-9));
  for (int i = 0; i < n; ++i)
    robot.advance(seconds / n);
}

TEST(WheeledRobot, DrivesStraightAndTurnsAsCommanded) {
  const Scene scene = testScene();
  WheeledRobot robot(scene, exact(), {-2, -2, 0}, 1);
  drive(robot, {0.4, 0, 0}, 5.0);
  EXPECT_NEAR(robot.truePose().x_m, 0.0, 1e-9);
  EXPECT_NEAR(robot.truePose().y_m, -2.0, 1e-9);
  EXPECT_EQ(robot.status(), hal::JointStatus::kMoving);
  const hal::Odometry straight = robot.readOdometry();
  EXPECT_NEAR(straight.dx_m, 2.0, 1e-9);
  EXPECT_NEAR(straight.dy_m, 0.0, 1e-9);

  drive(robot, {0, 0, 0.5}, 2.0);  // on the spot
  EXPECT_NEAR(robot.truePose().theta_rad, 1.0, 1e-9);
  EXPECT_NEAR(robot.truePose().x_m, 0.0, 1e-9);
  EXPECT_NEAR(robot.readOdometry().dtheta_rad, 1.0, 1e-9);
}

TEST(WheeledRobot, FollowsTheArcOfItsWheelsAndIgnoresSideways) {
  const Scene scene = testScene();
  WheeledRobot robot(scene, exact(), {-1, -1, 0}, 1);
  // A quarter circle of radius v / w = 1 m, with a sideways command it cannot obey.
  drive(robot, {0.5, 0.3, 0.5}, std::numbers::pi);
  EXPECT_NEAR(robot.truePose().x_m, 0.0, 1e-3);
  EXPECT_NEAR(robot.truePose().y_m, 0.0, 1e-3);
  EXPECT_NEAR(robot.truePose().theta_rad, std::numbers::pi / 2, 1e-3);
  const hal::Odometry o = robot.readOdometry();
  EXPECT_NEAR(o.dx_m, 1.0, 1e-3);
  EXPECT_NEAR(o.dy_m, 1.0, 1e-3);
}

TEST(WheeledRobot, SpeedAndTurnRateSaturate) {
  const Scene scene = testScene();
  WheeledParams p = exact();
  p.max_speed_mps = 0.5;
  p.max_turn_radps = 1.0;
  WheeledRobot robot(scene, p, {-3, -3, 0}, 1);
  drive(robot, {5.0, 0, 0}, 2.0);
  EXPECT_NEAR(robot.truePose().x_m, -2.0, 1e-9);
  drive(robot, {0, 0, -9.0}, 1.0);
  EXPECT_NEAR(robot.truePose().theta_rad, -1.0, 1e-9);
}

TEST(WheeledRobot, StopsAtAWallWhileTheWheelsKeepCounting) {
  const Scene scene = testScene();
  WheeledRobot robot(scene, exact(), {0, 0, 0}, 1);
  drive(robot, {0.5, 0, 0}, 8.0);  // 4 m commanded, the wall face 1.95 m ahead
  const double stop = 1.95 - robot.params().body_radius_m;
  EXPECT_LE(robot.truePose().x_m, stop + 1e-9);
  EXPECT_GT(robot.truePose().x_m, stop - 0.011);  // within one 20 ms step
  EXPECT_TRUE(robot.stalled());
  EXPECT_EQ(robot.status(), hal::JointStatus::kStalled);
  EXPECT_NEAR(robot.readOdometry().dx_m, 4.0, 1e-9);
  EXPECT_GE(robot.clearance(robot.truePose().x_m, robot.truePose().y_m), 0.0);
  // It can still turn away and leave.
  drive(robot, {0, 0, 1.0}, std::numbers::pi);
  drive(robot, {0.5, 0, 0}, 2.0);
  EXPECT_NEAR(robot.truePose().x_m, stop - 1.0, 0.02);
  EXPECT_FALSE(robot.stalled());
  robot.stop();
  robot.advance(0.1);
  EXPECT_EQ(robot.status(), hal::JointStatus::kOk);
}

TEST(WheeledRobot, RoomWallsStopItToo) {
  const Scene scene = testScene();
  WheeledRobot robot(scene, exact(), {0, 0, -std::numbers::pi / 2}, 1);
  drive(robot, {0.5, 0, 0}, 12.0);
  EXPECT_NEAR(robot.truePose().y_m, -5.0 + robot.params().body_radius_m, 0.011);
  EXPECT_TRUE(robot.stalled());
}

// The odometry's position error after driving a 2 m square, averaged over seeds.
double squareError(double slippage) {
  const Scene scene = testScene();
  WheeledParams p;
  p.slippage = slippage;
  p.odometry_noise = 0.001;
  double sum = 0;
  constexpr int kSeeds = 20;
  for (int seed = 0; seed < kSeeds; ++seed) {
    WheeledRobot robot(scene, p, {-3, -3, 0}, static_cast<uint64_t>(seed));
    hal::Pose2D believed = robot.truePose();
    for (int side = 0; side < 4; ++side) {
      drive(robot, {0.4, 0, 0}, 5.0);
      believed = hal::compose(believed, robot.readOdometry());
      drive(robot, {0, 0, 0.5}, std::numbers::pi);
      believed = hal::compose(believed, robot.readOdometry());
    }
    sum += std::hypot(believed.x_m - robot.truePose().x_m, believed.y_m - robot.truePose().y_m);
  }
  return sum / kSeeds;
}

TEST(WheeledRobot, OdometryErrorGrowsWithSlippage) {
  const double none = squareError(0.0);
  const double some = squareError(0.05);
  const double much = squareError(0.2);
  EXPECT_LT(none, 0.05);  // encoder noise only
  EXPECT_GT(some, 1.5 * none);
  EXPECT_GT(much, 2.0 * some);
}

TEST(WheeledRobot, DeterministicUnderASeed) {
  const Scene scene = testScene();
  WheeledParams p;
  p.slippage = 0.1;
  p.odometry_noise = 0.05;
  const auto run = [&](uint64_t seed) {
    WheeledRobot robot(scene, p, {-2, -2, 0.3}, seed);
    drive(robot, {0.4, 0, 0.2}, 3.0);
    const hal::Odometry o = robot.readOdometry();
    return std::array{robot.truePose().x_m, robot.truePose().y_m, o.dx_m, o.dtheta_rad};
  };
  EXPECT_EQ(run(5), run(5));
  EXPECT_NE(run(5), run(6));
}

TEST(WheeledRobot, HasNoHeadAndCanBeKidnappedOrFrozen) {
  const Scene scene = testScene();
  WheeledRobot robot(scene, exact(), {0, 0, 0}, 1);
  robot.setHead({0.5, 0.5});
  EXPECT_EQ(robot.head().pan_rad, 0.0);
  EXPECT_EQ(robot.headLimits().pan_max_rad, 0.0);
  EXPECT_EQ(robot.headLimits().tilt_min_rad, 0.0);
  drive(robot, {0.2, 0, 0}, 1.0);
  robot.teleport({-3, 1, 2});
  EXPECT_EQ(robot.truePose().x_m, -3);
  EXPECT_EQ(robot.readOdometry().dx_m, 0.0);
  robot.setFault(true);
  drive(robot, {0.2, 0, 0}, 1.0);
  EXPECT_EQ(robot.truePose().x_m, -3);
  EXPECT_EQ(robot.status(), hal::JointStatus::kFault);
}

TEST(RouteOperator, DrivesThroughEveryWaypointInOrder) {
  const Scene scene = testScene();
  WheeledParams p;
  p.slippage = 0.05;
  p.odometry_noise = 0.02;
  WheeledRobot robot(scene, p, {0, 0, 0}, 3);
  RouteOperator op({{1, 1, 0}, {-2, 1, 0}, {-2, -2, 0}, {1.2, -1.5, 0}}, 0.4, 1.5);
  size_t reached = 0;
  for (int i = 0; i < 1200 && !op.done(); ++i) {
    robot.walk(op.command(robot.truePose()));
    robot.advance(0.05);
    reached = op.next();
    EXPECT_FALSE(robot.stalled());
  }
  EXPECT_TRUE(op.done()) << "reached " << reached;
  EXPECT_NEAR(robot.truePose().x_m, 1.2, 0.2);
  EXPECT_NEAR(robot.truePose().y_m, -1.5, 0.2);
  const hal::WalkCommand rest = op.command(robot.truePose());
  EXPECT_EQ(rest.vx_mps, 0.0);
  EXPECT_EQ(rest.omega_radps, 0.0);
}

}  // namespace
}  // namespace autochroma::sim
