// Which pixels show a floor rectangle: the backward pinhole model agrees with
// the forward one of expectedView(), and walls, paint of other colours and
// standing objects are cut out of a floor's predicted box.
#include "planning/floor_geometry.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "planning/target_pose.hpp"

namespace autochroma::planning {
namespace {

constexpr hal::CameraIntrinsics kCamera{};
constexpr hal::CameraPose kLens{0.18, 0.0, -0.2};

CandidateRegion floorRect(double x, double y, double w, double h, ColorIndex color) {
  CandidateRegion r;
  r.object = "floor";
  r.color = color;
  r.x_m = x;
  r.y_m = y;
  r.width_m = w;
  r.height_m = h;
  r.on_floor = true;
  return r;
}

TEST(FloorGeometry, APixelsFloorPointProjectsBackOntoThatPixel) {
  const hal::Pose2D robot{0.4, -0.3, 0.7};
  for (int y = 90; y < 160; y += 17) {
    for (int x = 3; x < 208; x += 29) {
      const auto p = floorPointAt(x, y, robot, kCamera, kLens);
      ASSERT_TRUE(p) << x << "," << y;
      // A tiny floor patch there is seen at that pixel by the forward model.
      const CandidateRegion patch = floorRect(p->x_m, p->y_m, 1e-3, 1e-3, 0);
      const ExpectedView v = expectedView(patch, robot, kCamera, kLens);
      ASSERT_TRUE(v.visible);
      EXPECT_NEAR(v.center_x_px, x + 0.5, 0.05);
      EXPECT_NEAR(v.center_y_px, y + 0.5, 0.05);
    }
  }
}

TEST(FloorGeometry, RowsAtOrAboveTheHorizonMeetNoFloor) {
  const hal::CameraPose level{0.18, 0.0, 0.0};
  EXPECT_FALSE(floorPointAt(100, 0, {}, kCamera, level));
  EXPECT_FALSE(floorPointAt(100, 79, {}, kCamera, level));  // just above the centre row
  EXPECT_TRUE(floorPointAt(100, 81, {}, kCamera, level));
}

TEST(FloorGeometry, OnlyPixelsWellInsideTheFloorAndClearOfPaintAndObjectsCount) {
  // A 2 m x 2 m carpet ahead of the robot with a white line across it at
  // x = 1, and a robot-sized obstacle at (1.6, 0.5).
  const CandidateRegion carpet = floorRect(1.0, 0.0, 2.0, 2.0, 0);
  const CandidateRegion line = floorRect(1.0, 0.0, 0.05, 2.0, 1);
  const std::vector<CandidateRegion> regions{carpet, line};
  const std::vector<Obstacle> obstacles{{1.6, 0.5, 0.15}};
  const hal::Pose2D robot{-0.2, 0.0, 0.0};
  int inside = 0, beyond = 0, on_line = 0, hidden = 0, total = 0;
  for (int y = 0; y < 160; ++y) {
    for (int x = 0; x < 208; ++x) {
      const auto p = floorPointAt(x, y, robot, kCamera, kLens);
      const bool shows =
          showsFloorRegion(x, y, carpet, regions, obstacles, robot, kCamera, kLens, 0.1);
      if (!p) {
        EXPECT_FALSE(shows);
        continue;
      }
      ++total;
      if (!shows) continue;
      ++inside;
      if (p->x_m > 1.9 || std::abs(p->y_m) > 0.9 || p->x_m < 0.1) ++beyond;
      if (std::abs(p->x_m - 1.0) < 0.125) ++on_line;
      // Behind the obstacle, along the ray from the robot.
      const double bearing = std::atan2(p->y_m - robot.y_m, p->x_m - robot.x_m);
      const double to_obstacle = std::atan2(0.5, 1.8);
      if (std::hypot(p->x_m + 0.2, p->y_m) > 1.9 && std::abs(bearing - to_obstacle) < 0.03) {
        ++hidden;
      }
    }
  }
  EXPECT_GT(inside, 2000);
  EXPECT_LT(inside, total) << "the margin and the line take pixels away";
  EXPECT_EQ(beyond, 0) << "floor points within 10 cm of the carpet's edge";
  EXPECT_EQ(on_line, 0) << "pixels within 10 cm of the line";
  EXPECT_EQ(hidden, 0) << "pixels behind the obstacle";
}

TEST(FloorGeometry, ARayPassesOverAnObjectLowerThanItNotATallOne) {
  // A ball (8 cm tall) 1 m ahead hides the carpet just behind it, not to the
  // horizon as a robot taller than the lens does.
  const CandidateRegion carpet = floorRect(2.0, 0.0, 4.0, 2.0, 0);
  const std::vector<CandidateRegion> regions{carpet};
  const hal::Pose2D robot{0.0, 0.0, 0.0};
  const hal::CameraPose level{0.18, 0.0, 0.0};
  const auto hiddenAlongTheAxis = [&](const Obstacle& o, double near_m, double far_m) {
    int hidden = 0, seen = 0;
    for (int y = 81; y < 160; ++y) {
      const auto p = floorPointAt(103, y, robot, kCamera, level);
      if (!p || p->x_m < near_m || p->x_m > far_m) continue;
      const std::vector<Obstacle> in_the_way{o};
      (showsFloorRegion(103, y, carpet, regions, in_the_way, robot, kCamera, level, 0.0)
           ? seen
           : hidden)++;
    }
    return std::pair{hidden, seen};
  };
  const Obstacle ball{1.0, 0.0, 0.04, 0.08};
  // Over the ball the ray from 18 cm drops to 8 cm at 1.04 / (1 - 8 / 18) = 1.87 m.
  EXPECT_EQ(hiddenAlongTheAxis(ball, 0.97, 1.8).second, 0) << "the ball and the floor behind it";
  const auto [ball_hidden, ball_seen] = hiddenAlongTheAxis(ball, 1.95, 3.9);
  EXPECT_EQ(ball_hidden, 0);
  EXPECT_GT(ball_seen, 0) << "the carpet beyond shows over the ball";
  const Obstacle robot_body{1.0, 0.0, 0.04};  // height unknown: taller than the lens
  EXPECT_EQ(hiddenAlongTheAxis(robot_body, 1.95, 3.9).second, 0);
  // Nearer than the object nothing is hidden.
  EXPECT_EQ(hiddenAlongTheAxis(robot_body, 0.3, 0.9).first, 0);
}

TEST(FloorGeometry, ALineOnTheCarpetAndAShadowUnderARobotStillShow) {
  const CandidateRegion carpet = floorRect(1.0, 0.0, 2.0, 2.0, 0);
  const CandidateRegion line = floorRect(0.5, 0.0, 0.05, 2.0, 1);  // 0.7 m ahead
  const CandidateRegion shadow = floorRect(1.0, 0.3, 0.3, 0.3, 2);
  const std::vector<CandidateRegion> regions{carpet, line, shadow};
  const std::vector<Obstacle> robot_over_shadow{{1.0, 0.3, 0.18}};
  const hal::Pose2D robot{-0.2, 0.0, 0.0};
  const auto count = [&](const CandidateRegion& floor) {
    int n = 0;
    for (int y = 0; y < 160; ++y)
      for (int x = 0; x < 208; ++x)
        n += showsFloorRegion(x, y, floor, regions, robot_over_shadow, robot, kCamera, kLens, 0.15);
    return n;
  };
  // The carpet under the line is not paint on the line, and the line keeps
  // its middle half; the robot standing on its shadow hides none of it.
  EXPECT_GT(count(line), 10);
  EXPECT_GT(count(shadow), 10);
  // The carpet loses the pixels near the line and the shadow.
  const std::vector<CandidateRegion> carpet_only{carpet};
  int bare = 0;
  for (int y = 0; y < 160; ++y)
    for (int x = 0; x < 208; ++x)
      bare += showsFloorRegion(x, y, carpet, carpet_only, {}, robot, kCamera, kLens, 0.15);
  EXPECT_LT(count(carpet), bare - 200);
}

}  // namespace
}  // namespace autochroma::planning
