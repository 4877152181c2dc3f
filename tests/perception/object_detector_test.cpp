// Object detection on hand-drawn label images: each object is painted where the
// projection of its known size and place from a known pose puts it (scene.hpp),
// the regions are extracted as on the robot, and the detections are compared
// with the truth.
#include "perception/object_detector.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "perception/landmarks.hpp"
#include "planning/target_pose.hpp"
#include "scene.hpp"
#include "support/counting_new.hpp"
#include "support/default_field.hpp"

namespace autochroma::perception {
namespace {

using autochroma::testing::defaultField;
using autochroma::testing::facing;
using autochroma::testing::kOrange;
using autochroma::testing::kPink;
using autochroma::testing::kYellow;
using autochroma::testing::Scene;

constexpr double kDeg = std::numbers::pi / 180.0;

class DetectorTest : public ::testing::Test {
 protected:
  const planning::CandidateRegion& region(const std::string& object) const {
    for (const auto& r : world_.regions) {
      if (r.object == object) return r;
    }
    throw std::out_of_range(object);
  }
  void draw(Scene& scene, const std::string& object) const {
    const auto& r = region(object);
    scene.drawUpright(static_cast<vision::Label>(r.color), r.x_m, r.y_m, r.z_m - r.height_m / 2,
                      r.z_m + r.height_m / 2, r.width_m);
  }
  // Both bands of "beacon_py", "beacon_bp", ...
  void drawBeacon(Scene& scene, const std::string& prefix) const {
    for (const auto& r : world_.regions) {
      if (r.object.rfind(prefix + "_", 0) == 0) draw(scene, r.object);
    }
  }
  int landmark(const std::string& name) const {
    for (std::size_t i = 0; i < table_.landmarks.size(); ++i) {
      if (table_.landmarks[i].name == name) return static_cast<int>(i);
    }
    return -2;
  }
  const localization::Landmark& landmarkAt(int index) const {
    return table_.landmarks[static_cast<std::size_t>(index)];
  }
  const std::vector<Detection>& detect(Scene& scene) {
    detector_.detect(scene.regions(), scene.lens(), found_);
    return found_;
  }
  int count(DetectionKind kind) const {
    int n = 0;
    for (const Detection& d : found_)
      n += d.kind == kind ? 1 : 0;
    return n;
  }

  planning::WorldModel world_ = defaultField();
  LandmarkTable table_ = buildLandmarkTable(world_);
  hal::CameraIntrinsics camera_;
  // The synthetic goals here are flat boxes with no side walls, so their
  // distances are unbiased: these tests check the distance arithmetic.
  static DetectorParams withGoalDistances() {
    DetectorParams p;
    p.goal_distances = true;
    return p;
  }
  ObjectDetector detector_{table_, camera_, withGoalDistances()};
  std::vector<Detection> found_;
};

TEST_F(DetectorTest, BandOrderPicksTheBeacon) {
  struct Case {
    const char* beacon;
    const char* landmark;
  };
  for (const Case& c :
       {Case{"beacon_py", "beacon_pink_yellow"}, Case{"beacon_yp", "beacon_yellow_pink"},
        Case{"beacon_pb", "beacon_pink_blue"}, Case{"beacon_bp", "beacon_blue_pink"}}) {
    SCOPED_TRACE(c.beacon);
    const auto& l = landmarkAt(landmark(c.landmark));
    Scene scene(facing(0.0, 0.0, l.x_m, l.y_m));
    drawBeacon(scene, c.beacon);
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_EQ(d.kind, DetectionKind::kBeacon);
    EXPECT_EQ(d.landmark, landmark(c.landmark));
    EXPECT_FALSE(d.clipped);
    EXPECT_NEAR(d.bearing_rad, 0.0, 0.5 * kDeg);
    ASSERT_TRUE(d.has_distance);
    EXPECT_NEAR(d.distance_m, scene.distanceTo(l.x_m, l.y_m), 0.1 * d.distance_m);
  }
}

TEST_F(DetectorTest, BeaconBearingAndDistanceFromSeveralPoses) {
  struct Case {
    double x_m, y_m;
    const char* beacon;
    const char* landmark;
    double bearing_deg;
    double tilt_rad;
  };
  const Case cases[] = {
      {0.0, 0.0, "beacon_py", "beacon_pink_yellow", 0.0, 0.0},
      {-0.5, 1.0, "beacon_py", "beacon_pink_yellow", -15.0, 0.0},
      {1.0, -0.5, "beacon_bp", "beacon_blue_pink", 20.0, 0.05},
      {0.0, 0.0, "beacon_pb", "beacon_pink_blue", -10.0, -0.1},
      {-1.0, -0.5, "beacon_yp", "beacon_yellow_pink", 10.0, 0.1},
      {2.2, 0.2, "beacon_pb", "beacon_pink_blue", 5.0, 0.0},
      {1.0, 0.5, "beacon_yp", "beacon_yellow_pink", -22.0, 0.0},  // 3.4 m away
      {-1.0, 1.4, "beacon_py", "beacon_pink_yellow", 0.0, 0.3},   // 0.65 m, head up
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(c.beacon) + " from (" + std::to_string(c.x_m) + ", " +
                 std::to_string(c.y_m) + ")");
    const auto& l = landmarkAt(landmark(c.landmark));
    Scene scene(facing(c.x_m, c.y_m, l.x_m, l.y_m, c.bearing_deg * kDeg), {0.18, 0.0, c.tilt_rad});
    drawBeacon(scene, c.beacon);
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_EQ(d.landmark, landmark(c.landmark));
    EXPECT_NEAR(d.bearing_rad, c.bearing_deg * kDeg, 0.5 * kDeg);
    ASSERT_TRUE(d.has_distance);
    const double truth = scene.distanceTo(l.x_m, l.y_m);
    EXPECT_NEAR(d.distance_m, truth, 0.1 * truth);
    // The sigmas the filter is told: 2.5 degrees, 12 % of the distance and a
    // little more for a far beacon's rounded edges.
    EXPECT_NEAR(d.bearing_sigma_rad, 2.5 * kDeg, 1e-12);
    EXPECT_GE(d.distance_sigma_m, 0.12 * d.distance_m);
    EXPECT_LE(d.distance_sigma_m, 0.15 * d.distance_m);
  }
}

TEST_F(DetectorTest, ABandAloneIsNoBeacon) {
  const auto& l = landmarkAt(landmark("beacon_pink_yellow"));
  for (const char* band : {"beacon_py_pink", "beacon_py_yellow"}) {
    SCOPED_TRACE(band);
    Scene scene(facing(0.0, 0.5, l.x_m, l.y_m));
    draw(scene, band);
    EXPECT_TRUE(detect(scene).empty());
  }
  // Both colours, side by side instead of stacked.
  Scene scene(facing(0.0, 0.5, l.x_m, l.y_m));
  const auto& pink = region("beacon_py_pink");
  const auto& yellow = region("beacon_py_yellow");
  scene.drawUpright(kPink, pink.x_m, pink.y_m, 0.2, 0.3, 0.1);
  scene.drawUpright(kYellow, yellow.x_m + 0.3, yellow.y_m, 0.2, 0.3, 0.1);
  EXPECT_TRUE(detect(scene).empty());
}

TEST_F(DetectorTest, GoalFoundWithBearingAndDistance) {
  struct Case {
    double x_m, y_m;
    const char* goal;
    double bearing_deg;
  };
  for (const Case& c : {Case{1.0, 0.5, "goal_blue", 10.0}, Case{0.0, 0.0, "goal_blue", -5.0},
                        Case{-1.5, -0.6, "goal_yellow", 0.0}, Case{-2.0, 1.0, "goal_yellow", 12}}) {
    SCOPED_TRACE(std::string(c.goal) + " from (" + std::to_string(c.x_m) + ", " +
                 std::to_string(c.y_m) + ")");
    const int id = landmark(c.goal);
    const auto& l = landmarkAt(id);
    Scene scene(facing(c.x_m, c.y_m, l.x_m, l.y_m, c.bearing_deg * kDeg));
    draw(scene, c.goal);
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_EQ(d.kind, DetectionKind::kGoal);
    EXPECT_EQ(d.landmark, id);
    EXPECT_NEAR(d.bearing_rad, c.bearing_deg * kDeg, 0.5 * kDeg);
    ASSERT_TRUE(d.has_distance);
    const double truth = scene.distanceTo(l.x_m, l.y_m);
    EXPECT_NEAR(d.distance_m, truth, 0.1 * truth);
  }
}

TEST_F(DetectorTest, BlobsOfTheWrongShapeOrSizeAreRejected) {
  struct Case {
    const char* why;
    std::vector<std::array<int, 5>> boxes;  // label, x0, y0, x1, y1
  };
  // At tilt 0 the lens height is row 80; beacons stand above it, goals across it.
  const Case cases[] = {
      {"a tall thin yellow blob across the horizon", {{kYellow, 50, 40, 58, 120}}},
      {"a tiny yellow blob", {{kYellow, 100, 78, 105, 84}}},
      {"a goal-coloured strip far too wide for its height", {{kYellow, 20, 75, 180, 85}}},
      {"a goal-shaped blob wholly above the horizon", {{kYellow, 60, 20, 140, 50}}},
      {"an elongated orange blob", {{kOrange, 60, 120, 110, 126}}},
      {"an orange blob above the horizon", {{kOrange, 100, 30, 112, 42}}},
      {"bands of very different widths", {{kPink, 100, 40, 108, 50}, {kYellow, 90, 50, 120, 60}}},
      {"bands with a gap", {{kPink, 100, 20, 110, 30}, {kYellow, 100, 45, 110, 55}}},
      {"bands that do not overlap", {{kPink, 100, 40, 110, 50}, {kYellow, 112, 50, 122, 60}}},
      {"bands below the horizon", {{kPink, 100, 100, 110, 110}, {kYellow, 100, 110, 110, 120}}},
      {"flat bands", {{kPink, 80, 40, 120, 45}, {kYellow, 80, 45, 120, 50}}},
  };
  // Controls: blobs of the right shapes in the same places are found.
  {
    Scene scene({0.0, 0.0, 0.0});
    scene.drawPixels(kPink, 100, 50, 110, 60);
    scene.drawPixels(kYellow, 100, 60, 110, 70);
    ASSERT_EQ(detect(scene).size(), 1U);
    EXPECT_EQ(found_[0].landmark, landmark("beacon_pink_yellow"));
    EXPECT_TRUE(found_[0].has_distance);
  }
  {
    Scene scene({0.0, 0.0, 0.0});
    scene.drawPixels(kYellow, 60, 68, 140, 98);
    ASSERT_EQ(detect(scene).size(), 1U);
    EXPECT_EQ(found_[0].landmark, landmark("goal_yellow"));
    EXPECT_TRUE(found_[0].has_distance);
  }
  {
    Scene scene({0.0, 0.0, 0.0});
    scene.drawPixels(kOrange, 100, 110, 112, 122);
    ASSERT_EQ(detect(scene).size(), 1U);
    EXPECT_EQ(found_[0].kind, DetectionKind::kBall);
  }
  for (const Case& c : cases) {
    SCOPED_TRACE(c.why);
    Scene scene({0.0, 0.0, 0.0});
    for (const auto& [label, x0, y0, x1, y1] : c.boxes)
      scene.drawPixels(static_cast<vision::Label>(label), x0, y0, x1, y1);
    EXPECT_TRUE(detect(scene).empty());
  }

  // A hollow goal outline: the right size and place, too few pixels inside.
  Scene hollow({0.0, 0.0, 0.0});
  hollow.drawPixels(kYellow, 60, 70, 140, 72);
  hollow.drawPixels(kYellow, 60, 98, 140, 100);
  hollow.drawPixels(kYellow, 60, 70, 62, 100);
  hollow.drawPixels(kYellow, 138, 70, 140, 100);
  EXPECT_TRUE(detect(hollow).empty());
}

TEST_F(DetectorTest, BorderClippedObjectsGiveABearingWithoutDistance) {
  const double half_fov = camera_.fov_horizontal_rad / 2;
  {
    SCOPED_TRACE("beacon cut by the left border");
    const auto& l = landmarkAt(landmark("beacon_pink_yellow"));
    Scene scene(facing(0.0, 0.0, l.x_m, l.y_m, half_fov));
    drawBeacon(scene, "beacon_py");
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_EQ(d.landmark, landmark("beacon_pink_yellow"));
    EXPECT_TRUE(d.clipped);
    EXPECT_FALSE(d.has_distance);
    EXPECT_EQ(d.box.x0, 0);
    EXPECT_NEAR(d.bearing_rad, half_fov, 2.0 * kDeg);
    EXPECT_GT(d.bearing_sigma_rad, 2.5 * kDeg);
  }
  {
    SCOPED_TRACE("beacon cut by the top border, standing close");
    const auto& l = landmarkAt(landmark("beacon_blue_pink"));
    Scene scene(facing(1.35, -1.5, l.x_m, l.y_m, -5 * kDeg));
    drawBeacon(scene, "beacon_bp");
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_EQ(d.landmark, landmark("beacon_blue_pink"));
    EXPECT_EQ(d.box.y0, 0);
    EXPECT_FALSE(d.has_distance);
    EXPECT_NEAR(d.bearing_rad, -5 * kDeg, 0.5 * kDeg);
  }
  {
    SCOPED_TRACE("goal cut by the right border");
    const auto& l = landmarkAt(landmark("goal_blue"));
    Scene scene(facing(1.5, 0.0, l.x_m, l.y_m, -25 * kDeg));
    draw(scene, "goal_blue");
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_EQ(d.landmark, landmark("goal_blue"));
    EXPECT_EQ(d.box.x1, camera_.width_px);
    EXPECT_FALSE(d.has_distance);
    // Placed from its one true edge and the width its height implies.
    EXPECT_NEAR(d.bearing_rad, -25 * kDeg, 1.0 * kDeg);
  }
}

TEST_F(DetectorTest, AGoalStandsOnTheFloorOnceTheFloorIsKnown) {
  // beacons_all_on_one_side: a blue band cut by the left border, its pole
  // not yet learnt, was read as the blue goal 60 degrees from it.
  const auto& beacon = landmarkAt(landmark("beacon_pink_blue"));
  // Three quarters of the band in view, the rest cut by the left border.
  const double half_fov = camera_.fov_horizontal_rad / 2 - 0.5 * kDeg;
  {
    SCOPED_TRACE("a band over an unlearnt pole, the carpet learnt");
    Scene scene(facing(0.0, 0.0, beacon.x_m, beacon.y_m, half_fov));
    scene.drawFloor(static_cast<vision::Label>(autochroma::testing::kGreen), world_.bounds);
    const auto& band = region("beacon_pb_blue");
    // The pole under the bands shows as unlabelled pixels, over the carpet.
    scene.drawUpright(vision::kUnlabeled, band.x_m, band.y_m, 0.0, band.z_m - band.height_m / 2,
                      band.width_m);
    draw(scene, "beacon_pb_blue");
    detect(scene);
    EXPECT_EQ(count(DetectionKind::kGoal), 0) << "a band is no goal";
  }
  {
    SCOPED_TRACE("the same band before the carpet is learnt");
    Scene scene(facing(0.0, 0.0, beacon.x_m, beacon.y_m, half_fov));
    draw(scene, "beacon_pb_blue");
    detect(scene);
    // Nothing under it tells it apart, but its lower edge is above the lens,
    // where no goal's foot can show.
    EXPECT_EQ(count(DetectionKind::kGoal), 0);
  }
  {
    SCOPED_TRACE("the goal itself, cut by the border, on the carpet");
    const auto& l = landmarkAt(landmark("goal_blue"));
    Scene scene(facing(1.5, 0.0, l.x_m, l.y_m, -25 * kDeg));
    scene.drawFloor(static_cast<vision::Label>(autochroma::testing::kGreen), world_.bounds);
    draw(scene, "goal_blue");
    detect(scene);
    ASSERT_EQ(count(DetectionKind::kGoal), 1);
    EXPECT_EQ(found_[0].landmark, landmark("goal_blue"));
  }
}

TEST_F(DetectorTest, AHiddenFootGivesABearingWithoutDistance) {
  using autochroma::testing::kGreen;
  using autochroma::testing::kRed;
  using autochroma::testing::kWhite;
  const auto& l = landmarkAt(landmark("beacon_pink_yellow"));
  const hal::Pose2D robot = facing(0.0, 0.0, l.x_m, l.y_m, 3 * kDeg);
  // A point one metre along the line of sight to the beacon.
  const double along = 1.0 / std::hypot(l.x_m, l.y_m);
  {
    SCOPED_TRACE("a robot in front hides the lower half of the bottom band");
    Scene scene(robot);
    drawBeacon(scene, "beacon_py");
    scene.drawUpright(kRed, along * l.x_m, along * l.y_m, 0.0, 0.21, 0.3);
    ASSERT_EQ(detect(scene).size(), 1U);
    EXPECT_EQ(found_[0].landmark, landmark("beacon_pink_yellow"));
    EXPECT_TRUE(found_[0].occluded);
    EXPECT_FALSE(found_[0].has_distance);
    EXPECT_NEAR(found_[0].bearing_rad, 3 * kDeg, 0.5 * kDeg);
  }
  {
    SCOPED_TRACE("a white pole of the beacon's width under it hides nothing");
    Scene scene(robot);
    drawBeacon(scene, "beacon_py");
    scene.drawUpright(kWhite, l.x_m, l.y_m, 0.0, 0.2, 0.1);
    ASSERT_EQ(detect(scene).size(), 1U);
    EXPECT_FALSE(found_[0].occluded);
    ASSERT_TRUE(found_[0].has_distance);
    EXPECT_NEAR(found_[0].distance_m, scene.distanceTo(l.x_m, l.y_m), 0.1 * found_[0].distance_m);
  }

  const auto& g = landmarkAt(landmark("goal_blue"));
  const hal::Pose2D spot{1.0, 0.5, 0.0};
  const double to_goal = 1.0 / std::hypot(g.x_m - spot.x_m, g.y_m - spot.y_m);
  {
    SCOPED_TRACE("a goal standing on the carpet");
    Scene scene(facing(spot.x_m, spot.y_m, g.x_m, g.y_m));
    scene.drawFloor(kGreen, world_.bounds);
    draw(scene, "goal_blue");
    ASSERT_EQ(detect(scene).size(), 1U);
    EXPECT_FALSE(found_[0].occluded);
    ASSERT_TRUE(found_[0].has_distance);
    EXPECT_NEAR(found_[0].distance_m, scene.distanceTo(g.x_m, g.y_m), 0.1 * found_[0].distance_m);
  }
  {
    SCOPED_TRACE("a goal whose foot a robot hides");
    Scene scene(facing(spot.x_m, spot.y_m, g.x_m, g.y_m));
    scene.drawFloor(kGreen, world_.bounds);
    draw(scene, "goal_blue");
    scene.drawUpright(kRed, spot.x_m + to_goal * (g.x_m - spot.x_m),
                      spot.y_m + to_goal * (g.y_m - spot.y_m), 0.0, 0.12, 0.6);
    ASSERT_EQ(detect(scene).size(), 1U);
    EXPECT_EQ(found_[0].landmark, landmark("goal_blue"));
    EXPECT_TRUE(found_[0].occluded);
    EXPECT_FALSE(found_[0].has_distance);
    EXPECT_NEAR(found_[0].bearing_rad, 0.0, 0.5 * kDeg);
  }
}

TEST_F(DetectorTest, ABandOverARobotsBackIsNoGoal) {
  // robots_in_front_of_beacons: pink not yet learnt, the yellow band above a
  // robot's back was a yellow goal whose foot the robot hid, and the filter
  // jumped 1.8 m to agree with it.
  using autochroma::testing::kRed;
  const auto& l = landmarkAt(landmark("beacon_pink_yellow"));
  // 1.6 m from the beacon, a robot 0.7 m in front: the band's top half shows.
  const double ux = l.x_m / std::hypot(l.x_m, l.y_m);
  const double uy = l.y_m / std::hypot(l.x_m, l.y_m);
  const double rx = l.x_m - 1.6 * ux;
  const double ry = l.y_m - 1.6 * uy;
  Scene scene(facing(rx, ry, l.x_m, l.y_m, 3 * kDeg));
  draw(scene, "beacon_py_yellow");
  scene.drawUpright(kRed, rx + 0.7 * ux, ry + 0.7 * uy, 0.0, 0.21, 0.3);
  detect(scene);
  EXPECT_EQ(count(DetectionKind::kGoal), 0);
  // The premise: the band shows wide enough for the aspect test alone.
  const auto bands = scene.regions().regions(static_cast<vision::Label>(kYellow));
  ASSERT_EQ(bands.size(), 1U);
  EXPECT_GE(2.0 * bands[0].width(), 0.8 / 0.3 * bands[0].height());

  // beacons_swapped_ends: the band cut by the image border, its foot meeting
  // a wide region of another colour (there the border wall behind the pole).
  const double half_fov = camera_.fov_horizontal_rad / 2 - 0.5 * kDeg;
  Scene cut(facing(rx, ry, l.x_m, l.y_m, half_fov));
  draw(cut, "beacon_py_yellow");
  cut.drawUpright(kRed, rx + 0.7 * ux, ry + 0.7 * uy, 0.0, 0.195, 1.0);
  detect(cut);
  EXPECT_EQ(count(DetectionKind::kGoal), 0);
}

TEST_F(DetectorTest, HeadPanShiftsTheImageNotTheBearing) {
  const auto& l = landmarkAt(landmark("beacon_pink_blue"));
  const hal::Pose2D robot = facing(0.3, 0.4, l.x_m, l.y_m, 5 * kDeg);
  double last_center_px = -1.0;
  for (double pan : {-0.35, -0.15, 0.0, 0.15, 0.35}) {
    SCOPED_TRACE("pan " + std::to_string(pan));
    Scene scene(robot, {0.18, pan, 0.0});
    drawBeacon(scene, "beacon_pb");
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_NEAR(d.bearing_rad, 5 * kDeg, 0.5 * kDeg);
    // Panning left moves the beacon right in the image, where the lens puts it.
    const double center_px = 0.5 * (d.box.x0 + d.box.x1);
    EXPECT_NEAR(center_px, scene.column(5 * kDeg - pan), 1.0);
    EXPECT_GT(center_px, last_center_px);
    last_center_px = center_px;
  }
}

TEST_F(DetectorTest, ASmallTiltErrorKeepsDetectionsAndDistances) {
  // The head reports 1.5 degrees more tilt than it has: walking jerks it.
  for (double error : {-1.5 * kDeg, 1.5 * kDeg}) {
    SCOPED_TRACE("tilt error " + std::to_string(error));
    const auto& beacon = landmarkAt(landmark("beacon_yellow_pink"));
    Scene scene(facing(-0.5, -0.3, beacon.x_m, beacon.y_m, 8 * kDeg));
    drawBeacon(scene, "beacon_yp");
    detector_.detect(scene.regions(), {0.18, 0.0, error}, found_);
    ASSERT_EQ(found_.size(), 1U);
    ASSERT_TRUE(found_[0].has_distance);
    const double truth = scene.distanceTo(beacon.x_m, beacon.y_m);
    EXPECT_NEAR(found_[0].distance_m, truth, 0.12 * truth);

    const auto& goal = landmarkAt(landmark("goal_blue"));
    Scene goal_scene(facing(1.2, 0.4, goal.x_m, goal.y_m, -6 * kDeg));
    draw(goal_scene, "goal_blue");
    detector_.detect(goal_scene.regions(), {0.18, 0.0, error}, found_);
    ASSERT_EQ(found_.size(), 1U);
    ASSERT_TRUE(found_[0].has_distance);
    const double goal_truth = goal_scene.distanceTo(goal.x_m, goal.y_m);
    EXPECT_NEAR(found_[0].distance_m, goal_truth, 0.12 * goal_truth);
  }
}

TEST_F(DetectorTest, BallIsDetectedButIsNoLandmark) {
  const auto& ball = region("ball");
  struct Case {
    double x_m, y_m, bearing_deg, tilt_rad;
  };
  for (const Case& c :
       {Case{0.0, 0.0, 0.0, 0.0}, Case{-0.5, 0.3, 10.0, -0.1}, Case{0.5, -0.8, -5.0, -0.2}}) {
    Scene scene(facing(c.x_m, c.y_m, ball.x_m, ball.y_m, c.bearing_deg * kDeg),
                {0.18, 0.0, c.tilt_rad});
    scene.drawBall(kOrange, ball.x_m, ball.y_m, ball.z_m, ball.width_m);
    ASSERT_EQ(detect(scene).size(), 1U);
    const Detection& d = found_[0];
    EXPECT_EQ(d.kind, DetectionKind::kBall);
    EXPECT_EQ(d.landmark, -1);
    EXPECT_NEAR(d.bearing_rad, c.bearing_deg * kDeg, 0.5 * kDeg);
    ASSERT_TRUE(d.has_distance);
    const double truth = scene.distanceTo(ball.x_m, ball.y_m);
    EXPECT_NEAR(d.distance_m, truth, 0.1 * truth);
    EXPECT_TRUE(toObservations(found_).empty());
  }
}

// The default field, and the same with seed 000's white poles under the beacons.
planning::WorldModel withPoles(planning::WorldModel world) {
  const std::vector<planning::CandidateRegion> regions = world.regions;
  for (const auto& r : regions) {
    if (r.object.rfind("beacon_", 0) == 0 && r.color == autochroma::testing::kPink) {
      world.regions.push_back(
          {r.object + "_pole", autochroma::testing::kWhite, r.x_m, r.y_m, 0.1, 0.1, 0.2, {}});
    }
  }
  return world;
}

TEST(WholeField, DetectionsNameWhatIsThere) {
  for (const bool poles : {false, true}) {
    SCOPED_TRACE(poles ? "with poles" : "without poles");
    const planning::WorldModel world = poles ? withPoles(defaultField()) : defaultField();
    DetectorParams params;
    params.goal_distances = true;  // flat synthetic goals, as in the fixture
    ObjectDetector detector(buildLandmarkTable(world), hal::CameraIntrinsics{}, params);
    ASSERT_EQ(detector.landmarks().size(), 6U);
    std::vector<Detection> found;
    int beacons = 0;
    int goals = 0;
    int distances = 0;
    for (const hal::Pose2D robot :
         {hal::Pose2D{0.0, 0.0, 2.2}, hal::Pose2D{0.5, -0.4, -0.8}, hal::Pose2D{-1.0, 0.5, 3.0},
          hal::Pose2D{1.2, 1.0, 0.5}, hal::Pose2D{-2.0, -1.0, -1.9}, hal::Pose2D{0.0, 1.0, -1.57},
          hal::Pose2D{1.5, -0.2, 0.1}, hal::Pose2D{-1.6, 0.3, 3.3}}) {
      for (double pan : {-0.7, 0.0, 0.7}) {
        SCOPED_TRACE("pose (" + std::to_string(robot.x_m) + ", " + std::to_string(robot.y_m) +
                     ", " + std::to_string(robot.theta_rad) + ") pan " + std::to_string(pan));
        Scene scene(robot, {0.18, pan, -0.05});
        scene.drawWorld(world);
        detector.detect(scene.regions(), scene.lens(), found);
        for (const Detection& d : found) {
          if (d.landmark < 0) continue;
          const auto& l = detector.landmarks()[static_cast<std::size_t>(d.landmark)];
          SCOPED_TRACE(l.name);
          EXPECT_NEAR(hal::wrapAngle(d.bearing_rad - scene.bearingTo(l.x_m, l.y_m)), 0.0,
                      std::max(1.0 * kDeg, 2.0 * d.bearing_sigma_rad));
          if (d.has_distance) {
            const double truth = scene.distanceTo(l.x_m, l.y_m);
            EXPECT_NEAR(d.distance_m, truth, 0.12 * truth);
            ++distances;
          }
          beacons += d.kind == DetectionKind::kBeacon ? 1 : 0;
          goals += d.kind == DetectionKind::kGoal ? 1 : 0;
        }
      }
    }
    // 24 views; some show nothing, and from (0, 1) the robots hide the foot of
    // both far beacons (one is found with a bearing only, the other not at all).
    EXPECT_GE(beacons, 6);
    EXPECT_GE(goals, 4);
    EXPECT_GE(distances, 8);
  }
}

TEST_F(DetectorTest, ObservationsCopyTheDetections) {
  const auto& l = landmarkAt(landmark("goal_yellow"));
  Scene scene(facing(-1.0, 0.2, l.x_m, l.y_m, 0.1));
  draw(scene, "goal_yellow");
  scene.drawBall(kOrange, -1.5, 0.3, 0.04, 0.08);
  ASSERT_EQ(detect(scene).size(), 2U);
  const auto observations = toObservations(found_);
  ASSERT_EQ(observations.size(), 1U);
  const auto& o = observations[0];
  const Detection& goal = found_[0].kind == DetectionKind::kGoal ? found_[0] : found_[1];
  EXPECT_EQ(o.landmark, landmark("goal_yellow"));
  EXPECT_EQ(o.bearing_rad, goal.bearing_rad);
  EXPECT_EQ(o.bearing_sigma_rad, goal.bearing_sigma_rad);
  EXPECT_TRUE(o.has_distance);
  EXPECT_EQ(o.distance_m, goal.distance_m);
  EXPECT_EQ(o.distance_sigma_m, goal.distance_sigma_m);
  EXPECT_TRUE(localization::isUsable(o, detector_.landmarks()));
}

TEST_F(DetectorTest, ProjectionAgreesWithExpectedView) {
  const auto& goal = region("goal_blue");
  const hal::Pose2D robot{0.5, 0.3, 0.2};
  const hal::CameraPose lens{0.18, 0.0, 0.12};
  const planning::ExpectedView view = planning::expectedView(goal, robot, camera_, lens);
  ASSERT_TRUE(view.visible);
  const planning::PinholeCamera& g = detector_.geometry();
  EXPECT_NEAR(g.columnOfBearing(view.bearing_rad), view.center_x_px, 1e-9);
  EXPECT_NEAR(
      g.rowOfElevation(std::atan2(goal.z_m - lens.height_m, view.distance_m), lens.tilt_rad),
      view.center_y_px, 1e-9);
  EXPECT_NEAR(g.bearingOfColumn(view.center_x_px), view.bearing_rad, 1e-12);
  EXPECT_NEAR(g.elevationOfRow(g.rowOfElevation(0.3, 0.12), 0.12), 0.3, 1e-12);
}

TEST_F(DetectorTest, DetectAllocatesNothing) {
  // Frames drawn and segmented first: only detect() is counted.
  std::vector<Scene> scenes;
  for (const hal::Pose2D robot :
       {hal::Pose2D{0.0, 0.0, 2.2}, hal::Pose2D{0.5, -0.4, -0.8}, hal::Pose2D{1.5, -0.2, 0.1}}) {
    for (double pan : {-0.6, 0.0, 0.6}) {
      scenes.emplace_back(robot, hal::CameraPose{0.18, pan, -0.05});
      scenes.back().drawWorld(world_);
      scenes.back().regions();
    }
  }
  found_.reserve(16);  // the caller's buffer, sized once
  int detections = 0;
  const auto before = autochroma::testing::allocationCount();
  for (int round = 0; round < 3; ++round) {
    for (Scene& scene : scenes) {
      detector_.detect(scene.extractor(), scene.lens(), found_);
      detections += static_cast<int>(found_.size());
    }
  }
  EXPECT_EQ(autochroma::testing::allocationCount(), before);
  EXPECT_GT(detections, 0);
}

TEST(ObjectDetector, RejectsImpossibleCameras) {
  const auto refused = [](const hal::CameraIntrinsics& camera, const DetectorParams& params,
                          const std::string& naming) {
    const base::Expected<ObjectDetector> d =
        ObjectDetector::create(LandmarkTable{}, camera, params);
    ASSERT_FALSE(d.ok()) << naming;
    EXPECT_NE(d.error().find(naming), std::string::npos) << d.error();
  };
  hal::CameraIntrinsics camera;
  camera.width_px = 0;
  refused(camera, {}, "width_px");
  camera = {};
  camera.fov_vertical_rad = 0.0;
  refused(camera, {}, "fields of view");
  DetectorParams params;
  params.size_tolerance = 0.5;
  refused({}, params, "size_tolerance");
  EXPECT_TRUE(ObjectDetector::create(LandmarkTable{}, {}).ok());
}

TEST(ObjectDetector, RejectsATableThatNamesNoLabel) {
  LandmarkTable table;
  table.landmarks.push_back({"goal_x", 3.0, 0.0});
  table.goals.push_back({0, 300, 0.15, 0.8, 0.3});  // colour 300: no label
  EXPECT_FALSE(checkDetector(table, {}).ok());
  table.goals.back().color = 2;
  EXPECT_TRUE(checkDetector(table, {}).ok());
  table.floor_colors.push_back(-1);
  const base::Expected<ObjectDetector> d = ObjectDetector::create(table, {});
  ASSERT_FALSE(d.ok());
  EXPECT_NE(d.error().find("floor colour"), std::string::npos) << d.error();
}

}  // namespace
}  // namespace autochroma::perception
