// Lines of sight through the world model's objects, and the target pose that
// keeps one clear (robots_block_yellow_goal: two robots before the goal).
#include "planning/occlusion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "planning/target_pose.hpp"

namespace autochroma::planning {
namespace {

constexpr double kLens = 0.18;
constexpr double kPi = std::numbers::pi;

// An object standing on the floor: centre (x, y, z), seen width and height.
CandidateRegion standing(const char* name, int color, double x, double y, double z, double w,
                         double h) {
  CandidateRegion r;
  r.object = name;
  r.color = color;
  r.x_m = x;
  r.y_m = y;
  r.z_m = z;
  r.width_m = w;
  r.height_m = h;
  r.depth_m = w;
  return r;
}

CandidateRegion goalWall() {
  CandidateRegion g = standing("goal_yellow", 1, -3.0, 0.0, 0.15, 0.8, 0.3);
  g.face = true;
  g.depth_m = 0.05;
  return g;
}

CandidateRegion robotBody(double x, double y, int color) {
  CandidateRegion r = standing("robot", color, x, y, 0.15, 0.3, 0.2);
  r.depth_m = 0.3;
  return r;
}

// The goal's back wall first, then two robots shoulder to shoulder before it.
std::vector<CandidateRegion> blockedGoal() {
  return {goalWall(), robotBody(-2.35, 0.18, 4), robotBody(-2.35, -0.18, 5)};
}

TEST(Occlusion, RobotsBeforeTheGoalHideItFromTheFieldNotFromTheSide) {
  const auto world = blockedGoal();
  EXPECT_GE(occludedFraction(world[0], {-1.5, 0.0, kPi}, kLens, world), 0.6);
  // Without the robots nothing hides it.
  EXPECT_DOUBLE_EQ(occludedFraction(world[0], {-1.5, 0.0, kPi}, kLens, {world.data(), 1}), 0.0);
  // From beside the goal area the rays pass behind the robots.
  EXPECT_LE(occludedFraction(world[0], {-2.5, 0.6, -2.3}, kLens, world), 0.2);
}

TEST(Occlusion, AnObjectsOwnPartsAndItsOwnColourDoNotHideIt) {
  // A pink band over a yellow band over a white pole, all on one spot; seen
  // from below, the rays to the pink band pass through the others' disc.
  CandidateRegion pink = standing("beacon_pink", 0, -1.35, 1.95, 0.35, 0.1, 0.1);
  CandidateRegion yellow = standing("beacon_yellow", 1, -1.35, 1.95, 0.25, 0.1, 0.1);
  CandidateRegion pole = standing("beacon", 6, -1.35, 1.95, 0.1, 0.1, 0.2);
  const std::vector<CandidateRegion> beacon{pink, yellow, pole};
  EXPECT_DOUBLE_EQ(occludedFraction(beacon[0], {-1.35, 1.2, kPi / 2}, kLens, beacon), 0.0);
  // A second pink object in the way is not counted; a red one is.
  std::vector<CandidateRegion> with_pink = beacon;
  with_pink.push_back(standing("pink_box", 0, -1.35, 1.6, 0.35, 0.3, 0.3));
  EXPECT_DOUBLE_EQ(occludedFraction(with_pink[0], {-1.35, 1.2, kPi / 2}, kLens, with_pink), 0.0);
  std::vector<CandidateRegion> with_red = beacon;
  with_red.push_back(standing("red_box", 4, -1.35, 1.6, 0.35, 0.3, 0.3));
  EXPECT_GE(occludedFraction(with_red[0], {-1.35, 1.2, kPi / 2}, kLens, with_red), 0.6);
}

TEST(Occlusion, ALowObjectIsSeenOverAndAFaceBlocksAlongItsSegmentOnly) {
  // A 10 cm box before a band at 0.3-0.4 m: the rays climb over it.
  CandidateRegion band = standing("band", 0, 0.0, 1.0, 0.35, 0.1, 0.1);
  CandidateRegion low = standing("low", 4, 0.0, 0.5, 0.05, 0.3, 0.1);
  const std::vector<CandidateRegion> world{band, low};
  EXPECT_DOUBLE_EQ(occludedFraction(world[0], {0.0, 0.0, kPi / 2}, kLens, world), 0.0);
  // A wall 1 m wide across the line of sight hides the band; beside it, not.
  CandidateRegion wall = standing("wall", 4, 0.0, 0.5, 0.3, 1.0, 0.6);
  wall.face = true;
  wall.yaw_rad = kPi / 2;
  const std::vector<CandidateRegion> walled{band, wall};
  EXPECT_DOUBLE_EQ(occludedFraction(walled[0], {0.0, 0.0, kPi / 2}, kLens, walled), 1.0);
  CandidateRegion aside = band;
  aside.x_m = 1.5;
  const std::vector<CandidateRegion> beside{aside, wall};
  EXPECT_DOUBLE_EQ(occludedFraction(beside[0], {1.5, 0.0, kPi / 2}, kLens, beside), 0.0);
}

TEST(Occlusion, TheTargetPoseTurnsAboutTheGoalUntilItSeesItClearly) {
  const auto world = blockedGoal();
  const FieldBounds field;
  const hal::CameraIntrinsics camera;
  const ViewParams params;
  const hal::Pose2D robot{-0.5, 0.3, kPi};
  // Straight in front, the target stands among the robots.
  const hal::Pose2D straight = bestTargetPose(world[0], robot, camera, field, params);
  EXPECT_TRUE(collides(straight, params.body_radius_m, world) ||
              occludedFraction(world[0], straight, kLens, world) > 0.5);
  const hal::Pose2D clear = bestTargetPose(world[0], robot, camera, field, params, world);
  EXPECT_FALSE(collides(clear, params.body_radius_m, world));
  EXPECT_LE(occludedFraction(world[0], clear, kLens, world), params.max_occluded_fraction);
  // As far from the goal, turned by a whole number of steps, to the robot's
  // side first, and facing the goal.
  const double d0 = std::hypot(straight.x_m - world[0].x_m, straight.y_m - world[0].y_m);
  EXPECT_NEAR(std::hypot(clear.x_m - world[0].x_m, clear.y_m - world[0].y_m), d0, 1e-9);
  const double turn = std::atan2(clear.y_m, clear.x_m - world[0].x_m);
  const double steps = turn / params.occlusion_turn_rad;
  EXPECT_NEAR(steps, std::round(steps), 1e-9);
  EXPECT_GT(std::round(steps), 0.0);
  // From the other side, the other way.
  const hal::Pose2D mirrored =
      bestTargetPose(world[0], {-0.5, -0.3, kPi}, camera, field, params, world);
  EXPECT_NEAR(mirrored.y_m, -clear.y_m, 1e-9);
  EXPECT_NEAR(clear.theta_rad, std::atan2(-clear.y_m, world[0].x_m - clear.x_m), 1e-9);
}

TEST(Occlusion, NothingInTheWayLeavesTheTargetPoseAsItWas) {
  const std::vector<CandidateRegion> world{goalWall()};
  const hal::Pose2D robot{-0.5, 0.3, kPi};
  const hal::Pose2D a = bestTargetPose(world[0], robot, {}, FieldBounds{}, {});
  const hal::Pose2D b = bestTargetPose(world[0], robot, {}, FieldBounds{}, {}, world);
  EXPECT_DOUBLE_EQ(a.x_m, b.x_m);
  EXPECT_DOUBLE_EQ(a.y_m, b.y_m);
  EXPECT_DOUBLE_EQ(a.theta_rad, b.theta_rad);
}

}  // namespace
}  // namespace autochroma::planning
