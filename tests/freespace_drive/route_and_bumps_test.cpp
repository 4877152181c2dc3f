// The route in the robot's frame, the blind robot's bump reflex, and the
// simulated bumper and contact count behind them.
#include <gtest/gtest.h>

#include <cmath>

#include "freespace/drive/bump_driver.hpp"
#include "freespace/drive/route_follower.hpp"
#include "sim/wheeled_robot.hpp"
#include "sim/wheeled_robot_hal.hpp"
#include "world/conversion.hpp"
#include "world/world_file.hpp"

namespace autochroma {
namespace {

using freespace::drive::BumpDriver;
using freespace::drive::RouteFollower;

TEST(RouteFollower, TakesWaypointsInOrderAndGivesUpOnOneItCannotReach) {
  freespace::drive::RouteParams params;
  params.budget_factor = 1.0;
  params.budget_extra_s = 5.0;
  RouteFollower route({{1, 0, 0}, {2, 0, 0}}, params);
  route.update({0, 0, 0}, 0.0);
  EXPECT_EQ(route.next(), 0U);
  route.update({0.8, 0.1, 0}, 2.0);  // within 0.3 m
  EXPECT_EQ(route.next(), 1U);
  EXPECT_EQ(route.reached(), 1U);
  // The second: its 1.2 m at 0.35 m/s plus 5 s, from t = 2 s: until 10.4 s.
  route.update({1.0, 0.0, 0}, 10.0);
  EXPECT_FALSE(route.done());
  route.update({1.0, 0.0, 0}, 10.5);
  EXPECT_TRUE(route.done());
  EXPECT_EQ(route.givenUp(), 1U);
  EXPECT_EQ(route.outcome(0), RouteFollower::Outcome::kReached);
  EXPECT_EQ(route.outcome(1), RouteFollower::Outcome::kGivenUp);
}

TEST(RouteFollower, AWaypointWhereTheBodyDoesNotFitIsReachedAsNearAsTheMapAllows) {
  RouteFollower route({{1, 0, 0}});
  const auto wall_at_waypoint = [](double x, double) { return x < 0.9; };
  route.update({0.0, 0.0, 0}, 0.0, wall_at_waypoint);
  route.update({0.5, 0.0, 0}, 5.0, wall_at_waypoint);  // 0.5 m off: within 0.6...
  EXPECT_FALSE(route.done());                          // ...but still coming nearer
  route.update({0.51, 0.0, 0}, 7.0, wall_at_waypoint);
  EXPECT_FALSE(route.done());
  route.update({0.51, 0.0, 0}, 8.1, wall_at_waypoint);  // no nearer for 3 s
  EXPECT_TRUE(route.done());
  EXPECT_EQ(route.reached(), 1U);
  EXPECT_EQ(route.reachedBlocked(), 1U);
  // Where the body fits, 0.5 m is not near enough.
  RouteFollower open({{1, 0, 0}});
  open.update({0.5, 0.0, 0}, 0.0, [](double, double) { return true; });
  open.update({0.5, 0.0, 0}, 10.0, [](double, double) { return true; });
  EXPECT_FALSE(open.done());
}

TEST(BumpDriver, BacksOffTurnsAwayFromTheTouchedSideThenAimsAgain) {
  BumpDriver driver;
  const hal::Pose2D pose{0, 0, 0};
  const hal::Pose2D goal{5, 0, 0};
  EXPECT_GT(driver.command(pose, goal, {}, 0.05).vx_mps, 0.0);  // straight at it
  hal::BumpReading bump;
  bump.pressed = true;
  bump.bearing_rad = 0.4;  // ahead, to the left
  EXPECT_LT(driver.command(pose, goal, bump, 0.05).vx_mps, 0.0);
  hal::WalkCommand c;
  for (int i = 0; i < 40 && c.omega_radps == 0.0; ++i)
    c = driver.command(pose, goal, {}, 0.05);
  EXPECT_LT(c.omega_radps, 0.0);  // turning right, away from the left
  for (int i = 0; i < 200; ++i)
    c = driver.command(pose, goal, {}, 0.05);
  EXPECT_GT(c.vx_mps, 0.0);
  EXPECT_DOUBLE_EQ(c.omega_radps, 0.0);  // aiming at the goal again
}

world::World wallWorld() {
  auto w = planning::parseWorld(R"(
name: "bumps"
colors: "wall"
field { x_min_m: -4 x_max_m: 4 y_min_m: -4 y_max_m: 4 }
start { x_m: 0 y_m: 0 theta_deg: 0 }
objects { label: "wall" color: "wall" geometry: BOX width_m: 4 depth_m: 0.1 height_m: 1.2
          position { x_m: 2 y_m: 0 z_m: 0.6 } }
wheeled { motion { odometry_noise: 0 slippage: 0 } route { x_m: 1 y_m: 0 } }
sim { room_bounds { x_min_m: -5 x_max_m: 5 y_min_m: -5 y_max_m: 5 } }
)",
                                "bumps");
  EXPECT_TRUE(w) << w.error();
  return w.value();
}

TEST(SimBumper, AContactIsCountedOnceAndFeltOnItsSide) {
  const world::World world = wallWorld();
  sim::WheeledRobotSetup setup{planning::omniIntrinsics(world), 1};
  setup.laser = false;
  setup.start = hal::Pose2D{1.0, 0.3, 0.0};
  auto built = sim::WheeledRobotHal::build(world, setup);
  ASSERT_TRUE(built) << built.error();
  sim::WheeledRobotHal& robot = *built.value();
  EXPECT_EQ(robot.rangeSensor(), nullptr);  // a camera-only robot
  EXPECT_NE(robot.omniCamera(), nullptr);
  EXPECT_NEAR(robot.robot().truePose().y_m, 0.3, 1e-12);
  EXPECT_FALSE(robot.bumper().read().pressed);
  // Into the wall's face at x = 1.95, and on against it for 2 s.
  robot.locomotion().walk({0.4, 0.0, 0.2});
  for (int i = 0; i < 100; ++i)
    robot.endCycle(0.05);
  EXPECT_EQ(robot.robot().contacts(), 1U);
  const hal::BumpReading bump = robot.bumper().read();
  EXPECT_TRUE(bump.pressed);
  EXPECT_EQ(bump.presses, 1U);
  EXPECT_LT(std::abs(bump.bearing_rad), 1.2);  // ahead
  // Away and back: a second contact.
  robot.locomotion().walk({-0.3, 0.0, 0.0});
  for (int i = 0; i < 20; ++i)
    robot.endCycle(0.05);
  EXPECT_FALSE(robot.robot().inContact());
  robot.locomotion().walk({0.3, 0.0, 0.0});
  for (int i = 0; i < 40; ++i)
    robot.endCycle(0.05);
  EXPECT_EQ(robot.robot().contacts(), 2U);
  // The clearance the report reads: the body's edge is at the wall.
  const hal::Pose2D& p = robot.robot().truePose();
  EXPECT_NEAR(robot.robot().clearance(p.x_m, p.y_m), 0.0, 0.02);
}

}  // namespace
}  // namespace autochroma
