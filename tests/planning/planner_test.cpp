// Eqs. 5-7 and BestTargetPose on the default field.
#include "planning/planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "planning/target_pose.hpp"
#include "support/default_field.hpp"

namespace autochroma::planning {
namespace {

using autochroma::testing::FieldColor;

TEST(PlannerFunctions, ShapesOfEquation5) {
  const PlannerWeights w;
  // f_d = w_d exp(-d / d0): 1 at 0, 1/e at d0, decreasing.
  EXPECT_DOUBLE_EQ(fDistance(0.0, w), 1.0);
  EXPECT_NEAR(fDistance(2.0, w), std::exp(-1.0), 1e-12);
  EXPECT_GT(fDistance(1.0, w), fDistance(3.0, w));
  // f_s = w_s (1 - exp(-s / s0)): 0 at 0, increasing, saturating at w_s.
  EXPECT_DOUBLE_EQ(fSize(0.0, w), 0.0);
  EXPECT_NEAR(fSize(0.05, w), 0.5 * (1 - std::exp(-1.0)), 1e-12);
  EXPECT_LT(fSize(0.01, w), fSize(0.1, w));
  EXPECT_LT(fSize(100.0, w), 0.5 + 1e-12);
  // f_u: w_u iff every needed colour is known.
  CandidateRegion pink{"b", 0, 0, 0, 0, 0.1, 0.1, {1}};
  bool none[9] = {};
  bool yellow[9] = {false, true};
  EXPECT_DOUBLE_EQ(fUnique(pink, none, w), 0.0);
  EXPECT_DOUBLE_EQ(fUnique(pink, yellow, w), 2.0);
  CandidateRegion alone{"g", 1, 0, 0, 0, 0.8, 0.3, {}};
  EXPECT_DOUBLE_EQ(fUnique(alone, none, w), 2.0);
}

TEST(Planner, ScoreIsTheSumOfTheThreeWeights) {
  const WorldModel world = autochroma::testing::defaultField();
  const Planner planner(world);
  const hal::Pose2D robot{-1.0, 0.0, 0.0};
  bool known[9] = {};
  const CandidateRegion& goal = world.regions[0];  // yellow goal at (-3, 0), 0.8 x 0.3
  // d is the walk to the goal's target pose, not to the goal.
  const hal::Pose2D target = bestTargetPose(goal, robot, hal::CameraIntrinsics{}, world.bounds);
  const double walk = std::hypot(target.x_m - robot.x_m, target.y_m - robot.y_m);
  EXPECT_LT(walk, 2.0 - 0.5) << "the target stands back from the goal";
  const double expected = fDistance(walk, planner.weights()) + fSize(0.24, planner.weights()) +
                          fUnique(goal, known, planner.weights());
  EXPECT_NEAR(planner.score(0, robot, known), expected, 1e-12);
}

TEST(Planner, DistanceIsTheWalkToTheTargetPoseNotToTheRegion) {
  // Two balls: one at the robot's feet, which it must back 0.65 m away from
  // to see whole with a level head, and one 0.8 m to its left, already seen
  // from where the robot stands. The paper's d(c, i) is "the amount of
  // motion required to place the robot in a location suitable to learn the
  // color": the second is nearer by that measure.
  WorldModel world;
  world.colors = {"orange"};
  CandidateRegion at_feet{"ball_a", 0, 0.15, 0.0, 0.05, 0.1, 0.1, {}, false, 0.0};
  at_feet.depth_m = 0.1;
  CandidateRegion beside = at_feet;
  beside.object = "ball_b";
  beside.x_m = 0.0;
  beside.y_m = 0.8;
  world.regions = {at_feet, beside};
  const Planner planner(world);
  const hal::Pose2D robot{0.0, 0.0, 0.0};
  bool known[1] = {};
  const double d = viewingDistance(at_feet, hal::CameraIntrinsics{}, ViewParams{});
  ASSERT_GT(d, 0.7) << "the premise: a ball is seen whole from further than either stands";
  EXPECT_EQ(planner.bestRegion(0, robot, known), 1);
}

TEST(Planner, BestRegionIsEquation7) {
  const WorldModel world = autochroma::testing::defaultField();
  const Planner planner(world);
  bool known[9] = {};
  // Near the yellow goal, the goal (big, independent) beats the beacon bands.
  EXPECT_EQ(world
                .regions[static_cast<size_t>(
                    planner.bestRegion(FieldColor::kYellow, {-2.5, 0, 0}, known))]
                .object,
            "goal_yellow");
  // Of the pink bands, the nearest one.
  known[FieldColor::kBlue] = true;
  EXPECT_EQ(world
                .regions[static_cast<size_t>(
                    planner.bestRegion(FieldColor::kPink, {1.2, -1.5, 0}, known))]
                .object,
            "beacon_bp_pink");
  EXPECT_EQ(planner.bestRegion(42, {0, 0, 0}, known), -1);
}

// The paper's example: pink has regions "of the same size associated with
// either blue or yellow", so the robot learns one of those before pink.
TEST(Planner, PinkWaitsForYellowOrBlue) {
  const WorldModel world = autochroma::testing::defaultField();
  const Planner planner(world);
  for (const hal::Pose2D start : {hal::Pose2D{0, 0, 0}, hal::Pose2D{-1.35, 1.6, 1.57},
                                  hal::Pose2D{1.3, -1.8, 0}, hal::Pose2D{2.5, 1.5, 3.1}}) {
    bool known[9] = {};
    bool pending[9];
    std::fill(std::begin(pending), std::end(pending), true);
    std::vector<int> order;
    hal::Pose2D robot = start;
    while (const auto choice = planner.bestColorToLearn(robot, known, pending)) {
      order.push_back(choice->color);
      known[choice->color] = true;
      pending[choice->color] = false;
      const auto& r = world.regions[static_cast<size_t>(choice->region)];
      robot = {r.x_m, r.y_m, 0};  // the robot walks to each object in turn
    }
    ASSERT_EQ(order.size(), 9U);
    const auto at = [&](int c) { return std::find(order.begin(), order.end(), c) - order.begin(); };
    EXPECT_GT(at(FieldColor::kPink), std::min(at(FieldColor::kYellow), at(FieldColor::kBlue)))
        << "from (" << start.x_m << ", " << start.y_m << ")";
    // Colours found against the carpet wait for green; the shadow for red too.
    EXPECT_GT(at(FieldColor::kWhite), at(FieldColor::kGreen));
    EXPECT_GT(at(FieldColor::kBlack), at(FieldColor::kRed));
  }
}

TEST(Planner, NearerIndependentColourGoesFirst) {
  const WorldModel world = autochroma::testing::defaultField();
  const Planner planner(world);
  bool known[9] = {};
  bool pending[9];
  std::fill(std::begin(pending), std::end(pending), true);
  pending[FieldColor::kGreen] = false;  // take the carpet out: it is everywhere
  const auto near_yellow = planner.bestColorToLearn({-2.6, 0, 3.14}, known, pending);
  ASSERT_TRUE(near_yellow);
  EXPECT_EQ(near_yellow->color, FieldColor::kYellow);
  const auto near_blue = planner.bestColorToLearn({2.6, 0, 0}, known, pending);
  ASSERT_TRUE(near_blue);
  EXPECT_EQ(near_blue->color, FieldColor::kBlue);
  EXPECT_FALSE(near_blue->waits_for_others);
}

TEST(Planner, OnlyDependentColoursLeftAreStillChosen) {
  const WorldModel world = autochroma::testing::defaultField();
  const Planner planner(world);
  bool known[9] = {};
  bool pending[9] = {true};  // only pink, nothing known
  const auto choice = planner.bestColorToLearn({0, 0, 0}, known, pending);
  ASSERT_TRUE(choice);
  EXPECT_EQ(choice->color, FieldColor::kPink);
  EXPECT_TRUE(choice->waits_for_others);
  bool nothing[9] = {};
  EXPECT_FALSE(planner.bestColorToLearn({0, 0, 0}, known, nothing));
}

TEST(TargetPose, WholeObjectInView) {
  const WorldModel world = autochroma::testing::defaultField();
  const hal::CameraIntrinsics camera;
  const ViewParams params;
  for (const CandidateRegion& region : world.regions) {
    if (region.on_floor) continue;  // foreshortened footprints: see floor tests
    const hal::Pose2D robot{0.2, 0.1, 0.0};
    const hal::Pose2D target = bestTargetPose(region, robot, camera, world.bounds, params);
    EXPECT_GE(target.x_m, world.bounds.x_min_m);
    EXPECT_LE(target.y_m, world.bounds.y_max_m);
    const ExpectedView view = expectedView(region, target, camera);
    ASSERT_TRUE(view.visible) << region.object;
    EXPECT_NEAR(view.center_x_px, camera.width_px / 2.0, 1e-6) << "faces the object";
    // Not clamped by the field edge: the object fills at most `fill` of the width.
    if (std::abs(view.distance_m - viewingDistance(region, camera, params)) < 1e-9) {
      EXPECT_LE(view.width_px, camera.width_px * params.fill + 1e-9) << region.object;
    }
  }
}

TEST(TargetPose, AFloorUnderTheRobotIsSeenFromWhereItStands) {
  CandidateRegion carpet;
  carpet.object = "carpet";
  carpet.on_floor = true;
  carpet.width_m = 6.0;
  carpet.height_m = 4.0;
  const hal::CameraIntrinsics camera;
  const FieldBounds bounds;
  // By the field's edge, facing out: turn round to face into the carpet. Backed
  // off by the viewing distance, the target was off the field.
  const hal::Pose2D by_edge{0.0, -1.7, -1.5708};
  const hal::Pose2D t = bestTargetPose(carpet, by_edge, camera, bounds);
  EXPECT_DOUBLE_EQ(t.x_m, by_edge.x_m);
  EXPECT_DOUBLE_EQ(t.y_m, by_edge.y_m);
  EXPECT_NEAR(t.theta_rad, 1.5708, 1e-4);
  // At its centre any heading will do: it keeps its own.
  const hal::Pose2D centre{0.1, 0.0, 0.4};
  EXPECT_DOUBLE_EQ(bestTargetPose(carpet, centre, camera, bounds).theta_rad, 0.4);
  // A line it stands beside is no floor it stands on: walked to as before.
  CandidateRegion line = carpet;
  line.width_m = 0.05;
  EXPECT_FALSE(onFloorRegion(line, centre));
  EXPECT_NE(bestTargetPose(line, centre, camera, bounds).x_m, centre.x_m);
}

TEST(TargetPose, ViewingDistanceFromTheFov) {
  // A 0.8 m goal at fill 0.6 of 56.9 degrees: d = 0.4 / tan(17.07 deg) = 1.303 m.
  const CandidateRegion goal{"goal", 1, -3, 0, 0.15, 0.8, 0.3, {}};
  EXPECT_NEAR(viewingDistance(goal, hal::CameraIntrinsics{}, ViewParams{}), 1.303, 1e-3);
  // A ball on the floor, with the head level: its foot, 18 cm below the lens,
  // must lie within 0.6 of the half vertical FOV, 13.56 deg: 0.746 m. From the
  // 0.3 m minimum it was under the image's bottom edge.
  const CandidateRegion ball{"ball", 3, 0, 0, 0.04, 0.08, 0.08, {}};
  const double half_allowed = std::tan(0.6 * hal::CameraIntrinsics{}.fov_vertical_rad / 2);
  EXPECT_NEAR(viewingDistance(ball, hal::CameraIntrinsics{}, ViewParams{}), 0.18 / half_allowed,
              1e-9);
  EXPECT_NEAR(0.18 / half_allowed, 0.746, 1e-3);
}

TEST(TargetPose, ViewingDistanceIsToTheSeenFaceAndTheRobotWalksToTheCentres) {
  // The lab's robots are 0.3 m cubes: the face fits the view from 0.49 m, so
  // the centre must be 0.15 m farther. From 0.49 m to the centre the body
  // filled 47 degrees of the 57 and the search never found it.
  CandidateRegion robot{"robot_dark_blue", 5, 0.9, -0.7, 0.15, 0.3, 0.15, {}};
  const double face_only = viewingDistance(robot, hal::CameraIntrinsics{}, ViewParams{});
  robot.depth_m = 0.3;
  EXPECT_NEAR(viewingDistance(robot, hal::CameraIntrinsics{}, ViewParams{}), face_only + 0.15,
              1e-12);
}

TEST(TargetPose, TallObjectsNeedDistanceForTheVerticalFov) {
  // A 1 m pole standing on the floor, seen from 0.18 m: its top is 0.82 m
  // above the lens and its foot 0.18 m below, and the angle between them must
  // fall to 0.6 * 45.2 = 27.1 degrees, which needs about 2.0 m (the width
  // alone would allow 0.3 m).
  const CandidateRegion pole{"pole", 6, 0, 0, 0.5, 0.05, 1.0, {}};
  const ViewParams params;
  const double d = viewingDistance(pole, hal::CameraIntrinsics{}, params);
  const double span = std::atan2(0.82, d) - std::atan2(-0.18, d);
  EXPECT_LE(span, 0.6 * 0.78889 + 1e-6);
  // With the head level its top must also lie within 0.6 of the half FOV
  // above the axis: 0.82 / tan(13.56 deg) = 3.4 m, beyond the 2.5 m limit.
  EXPECT_DOUBLE_EQ(d, params.max_distance_m);
  // A 60 cm pole: its top 0.42 m above the lens sets the distance, 1.74 m,
  // where the angle from foot to top (19.5 deg) is well inside the FOV.
  const CandidateRegion short_pole{"pole", 6, 0, 0, 0.3, 0.05, 0.6, {}};
  const double half_allowed = std::tan(0.6 * hal::CameraIntrinsics{}.fov_vertical_rad / 2);
  EXPECT_NEAR(viewingDistance(short_pole, hal::CameraIntrinsics{}, params), 0.42 / half_allowed,
              1e-9);
}

TEST(TargetPose, PlausibleRegionChecksSizeAndBearing) {
  const CandidateRegion goal{"goal", 1, -3, 0, 0.15, 0.8, 0.3, {}};
  const hal::CameraIntrinsics camera;
  const ExpectedView v = expectedView(goal, {-1.7, 0, std::numbers::pi}, camera);
  ASSERT_TRUE(v.visible);
  // f = 104 / tan(28.45 deg) = 191.9 px; 0.8 m at 1.3 m: 191.9 * 0.8 / 1.3 = 118.1 px.
  EXPECT_NEAR(v.width_px, 118.1, 0.5);
  EXPECT_TRUE(plausibleRegion(v, v.center_x_px + 10, v.width_px * 0.8, v.height_px * 1.2));
  EXPECT_FALSE(plausibleRegion(v, v.center_x_px, v.width_px * 3, v.height_px));
  EXPECT_FALSE(plausibleRegion(v, v.center_x_px + 80, v.width_px, v.height_px));
  // Behind the robot: not visible, never plausible.
  const ExpectedView behind = expectedView(goal, {-1.7, 0, 0}, camera);
  EXPECT_FALSE(behind.visible);
  EXPECT_FALSE(plausibleRegion(behind, 104, 100, 40));
}

TEST(TargetPose, AnObjectPartlyInViewIsVisibleWithItsCentreOutsideTheImage) {
  // Corridor 1's floor view from its start: a beacon 0.56 m off, its centre
  // just past the image's left side, shows half its width at the border.
  // Counted out, it was not kept out of the walls' samples, and the ground
  // learnt its pink and blue bands.
  const CandidateRegion band{"band", 2, 0, 0, 0.35, 0.1, 0.1, {}};
  const hal::CameraIntrinsics camera;
  const double half_fov = camera.fov_horizontal_rad / 2;
  const double d = 0.56;
  const double reach = std::atan2(0.05, d);  // half its width, seen from here
  const auto seenAt = [&](double bearing) {
    // The robot d behind the band, turned so the band is at `bearing` (left).
    return expectedView(band, {-d, 0.0, -bearing}, camera);
  };
  const ExpectedView cut = seenAt(half_fov + 0.5 * reach);
  ASSERT_TRUE(cut.visible);
  EXPECT_LT(cut.center_x_px, 0.0);
  const ImageBox box = clippedBox(cut, camera, 1.0);
  EXPECT_EQ(box.x0, 0);
  EXPECT_GT(box.x1, 0) << "its visible half is in the box";
  EXPECT_FALSE(seenAt(half_fov + reach + 0.02).visible) << "wholly outside the view";
  EXPECT_FALSE(seenAt(-(half_fov + reach + 0.02)).visible);
  EXPECT_TRUE(seenAt(-(half_fov + 0.5 * reach)).visible);
}

TEST(TargetPose, AnElongatedBoxSeenFromItsEndIsSampledOnItsEndFace) {
  // Corridor 2's goal box: 0.8 m wide (across the corridor, its local y),
  // 0.3 m deep. Face-on, its width shows; from near its end, its end face.
  CandidateRegion box{"goal_blue", 1, 3.85, 0.0, 0.15, 0.8, 0.3, {}};
  box.depth_m = 0.3;
  box.elongated_box = true;
  const hal::CameraIntrinsics camera;
  const double focal = (camera.width_px / 2.0) / std::tan(camera.fov_horizontal_rad / 2);
  const ExpectedView face_on = expectedView(box, {2.6, 0.0, 0.0}, camera);
  ASSERT_TRUE(face_on.visible);
  EXPECT_NEAR(face_on.face_width_px, focal * 0.8 / 1.25, 0.5);
  // From (3.85, 1.25), looking down the box's length: only its end.
  const ExpectedView end_on = expectedView(box, {3.85, 1.25, -std::numbers::pi / 2}, camera);
  ASSERT_TRUE(end_on.visible);
  EXPECT_NEAR(end_on.face_width_px, focal * 0.3 / 1.25, 0.5);
  EXPECT_NEAR(end_on.width_px, focal * 0.8 / 1.25, 0.5) << "width_px is the box's width still";
  const ImageBox sampled = innerBox(end_on, camera);
  EXPECT_NEAR(sampled.x1 - sampled.x0, end_on.face_width_px, 1.5);
  // At 45 degrees the wider projection of the two faces.
  const double r = 1.25 / std::sqrt(2.0);
  const ExpectedView slant = expectedView(box, {3.85 - r, r, -std::numbers::pi / 4}, camera);
  EXPECT_NEAR(slant.face_width_px, focal * 0.8 * std::sqrt(0.5) / 1.25, 0.5);
  // Anything else keeps its width.
  box.elongated_box = false;
  EXPECT_NEAR(expectedView(box, {3.85, 1.25, -std::numbers::pi / 2}, camera).face_width_px,
              end_on.width_px, 1e-9);
}

}  // namespace
}  // namespace autochroma::planning
