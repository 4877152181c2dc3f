// The Algorithm 1 context and runner over mocked HAL devices: what each step
// asks of the legs and the camera, and how faults reach the machine.
#include "color_learning/robot_context.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <numbers>

#include "color_learning/runner.hpp"
#include "mocks/hal_mocks.hpp"
#include "support/default_field.hpp"

namespace autochroma::color_learning {
namespace {

using autochroma::testing::FakeClock;
using autochroma::testing::MockCamera;
using autochroma::testing::MockLocomotion;
using ::testing::_;
using ::testing::AllOf;
using ::testing::Field;
using ::testing::Gt;
using ::testing::NiceMock;
using ::testing::Return;

class RobotContextTest : public ::testing::Test {
 protected:
  RobotContextTest() {
    ON_CALL(camera, intrinsics()).WillByDefault(Return(hal::CameraIntrinsics{}));
    ON_CALL(legs, status()).WillByDefault(Return(hal::JointStatus::kOk));
    ON_CALL(legs, readOdometry()).WillByDefault(Return(hal::Odometry{}));
  }

  hal::Frame blankFrame() const { return hal::Frame(208, 160); }
  // Black floor under a grey wall: the floor stands out from what is above it,
  // as an object must for TargetRegionFound.
  hal::Frame floorUnderWall() const {
    hal::Frame f(208, 160);
    for (int y = 0; y < 50; ++y)
      for (int x = 0; x < 208; ++x)
        std::fill_n(f.pixel(x, y), 3, uint8_t{128});
    return f;
  }

  planning::WorldModel world = autochroma::testing::defaultField();
  NiceMock<MockCamera> camera;
  NiceMock<MockLocomotion> legs;
  FakeClock clock;
  vision::ColorMap map{vision::Quantizer{}, world.colors};
  ColorLearningParams params;
  RobotContext ctx{world, {}, params, camera, legs, clock, map, {0.0, 0.0, 0.0}, 1};
};

TEST_F(RobotContextTest, StopMotionStopsTheLegs) {
  EXPECT_CALL(legs, stop()).Times(1);
  ctx.stopMotion();
}

TEST_F(RobotContextTest, SearchingTurnsInPlace) {
  EXPECT_CALL(
      legs, walk(AllOf(Field(&hal::WalkCommand::vx_mps, 0.0), Field(&hal::WalkCommand::vy_mps, 0.0),
                       Field(&hal::WalkCommand::omega_radps, Gt(0.0)))));
  ctx.startRotation();
}

TEST_F(RobotContextTest, RotationLimitIsSummedFromOdometry) {
  ctx.chooseNextColor();
  ctx.beginColor();
  ctx.startRotation();
  ON_CALL(legs, readOdometry()).WillByDefault(Return(hal::Odometry{0.0, 0.0, 0.5}));
  // Ang_th = 2 pi = 12.57 half-radian steps.
  for (int i = 0; i < 12; ++i) {
    ctx.onFrame(blankFrame());
    EXPECT_FALSE(ctx.rotationExceeded()) << i;
  }
  ctx.onFrame(blankFrame());
  EXPECT_TRUE(ctx.rotationExceeded());
  // Re-entering the same colour (after a pause or a fault) keeps the count.
  ctx.beginColor();
  EXPECT_TRUE(ctx.rotationExceeded());
  // A new colour starts from zero, and turning while not searching does not count.
  ctx.nextColor();
  ctx.chooseNextColor();
  ctx.beginColor();
  ctx.onFrame(blankFrame());
  EXPECT_FALSE(ctx.rotationExceeded());
}

TEST_F(RobotContextTest, TimePerColorComesFromTheClock) {
  ctx.chooseNextColor();
  ctx.beginColor();
  clock.advanceSeconds(19.9);
  EXPECT_FALSE(ctx.colorTimeExceeded());
  clock.advanceSeconds(0.1);
  EXPECT_TRUE(ctx.colorTimeExceeded());
}

TEST_F(RobotContextTest, PlansWithEquation6AndWalksToTheTarget) {
  ctx.chooseNextColor();
  ASSERT_TRUE(ctx.colorChosen());
  EXPECT_NE(ctx.currentColor(), autochroma::testing::kPink) << "pink waits for yellow or blue";
  EXPECT_CALL(legs, walk(_)).Times(1);
  ctx.beginColor();
  ctx.planTarget();
  ASSERT_GE(ctx.currentRegion(), 0);
  const planning::CandidateRegion& region = world.regions[static_cast<size_t>(ctx.currentRegion())];
  if (region.on_floor && planning::onFloorRegion(region, ctx.pose())) {
    // The carpet it stands on is seen from where it stands.
    EXPECT_DOUBLE_EQ(ctx.targetPose().x_m, 0.0);
    EXPECT_DOUBLE_EQ(ctx.targetPose().y_m, 0.0);
    EXPECT_TRUE(ctx.atTargetPose());
  } else {
    EXPECT_FALSE(ctx.atTargetPose());
  }
}

TEST_F(RobotContextTest, NextColorMarksTheColourDone) {
  ctx.chooseNextColor();
  const int first = ctx.currentColor();
  ctx.nextColor();
  EXPECT_FALSE(ctx.learnt(first)) << "nothing was learnt";
  ctx.chooseNextColor();
  EXPECT_NE(ctx.currentColor(), first) << "an attempted colour is not chosen again";
}

// With no landmark in sight the particle filter follows the odometry: its
// mean moves as the robot did, give or take the motion noise.
TEST_F(RobotContextTest, OdometryMovesThePose) {
  ON_CALL(legs, readOdometry()).WillByDefault(Return(hal::Odometry{0.1, 0.0, 0.0}));
  ctx.onFrame(blankFrame());
  ctx.onFrame(blankFrame());
  EXPECT_NEAR(ctx.pose().x_m, 0.2, 0.02);
  EXPECT_NEAR(ctx.pose().y_m, 0.0, 0.02);
}

// TargetRegionFound looks where the world model, the pose and the lens say the
// object should be: with an empty map that box is unlabelled, so the candidate
// is found; once the map labels it with the colour, the colour is Valid().
TEST_F(RobotContextTest, CandidateIsFoundWherePredictedThenValid) {
  ON_CALL(camera, pose()).WillByDefault(Return(hal::CameraPose{0.18, 0.0, -0.3}));
  // Move to 1.7 m left of the centre spot, facing it.
  EXPECT_CALL(legs, readOdometry())
      .WillOnce(Return(hal::Odometry{0.0, 1.7, -1.5707963267948966}))
      .WillRepeatedly(Return(hal::Odometry{}));
  ctx.onFrame(floorUnderWall());
  ctx.chooseNextColor();  // the carpet: big, near and needing nothing
  ASSERT_EQ(ctx.currentColor(), autochroma::testing::kGreen);
  ctx.beginColor();
  ctx.onFrame(floorUnderWall());
  EXPECT_TRUE(ctx.targetRegionFound());
  EXPECT_FALSE(ctx.colorValid());

  // Teach the map the frame's colour (black pixels) as green.
  std::vector<vision::ColorModel> models(world.colors.size());
  models[autochroma::testing::kGreen] =
      vision::GaussianModel::fromParameters({0.0, 0.0, 0.0}, {4.0, 4.0, 4.0}, 100);
  map.update(models, {});
  ctx.onFrame(floorUnderWall());
  EXPECT_FALSE(ctx.targetRegionFound()) << "nothing unlabelled left";
  EXPECT_TRUE(ctx.colorValid());
}

// Samples of a floor, learnt from 1.7 m left of the centre spot facing it,
// through one Collecting frame; `wall_color` paints a wall across the far end.
size_t floorSamples(const hal::Frame& frame, int wall_color,
                    std::vector<planning::CandidateRegion> markings = {}, bool with_ball = true,
                    vision::ColorModel* learnt = nullptr) {
  planning::WorldModel world = autochroma::testing::defaultField();
  world.markings = std::move(markings);
  if (!with_ball) {
    std::erase_if(world.regions,
                  [](const planning::CandidateRegion& r) { return r.object == "ball"; });
  }
  planning::CandidateRegion wall{"far_wall", wall_color, 0.0, -2.1, 0.6, 4.0, 1.2, {}};
  wall.face = true;
  wall.yaw_rad = std::numbers::pi / 2;
  world.regions.push_back(wall);
  NiceMock<MockCamera> camera;
  NiceMock<MockLocomotion> legs;
  FakeClock clock;
  ON_CALL(camera, intrinsics()).WillByDefault(Return(hal::CameraIntrinsics{}));
  ON_CALL(camera, pose()).WillByDefault(Return(hal::CameraPose{0.18, 0.0, -0.3}));
  ON_CALL(legs, readOdometry()).WillByDefault(Return(hal::Odometry{}));
  vision::ColorMap map{vision::Quantizer{}, world.colors};
  ColorLearningParams params;
  params.localize = false;
  RobotContext ctx{world, {}, params, camera, legs, clock, map, {0.0, 1.7, -std::numbers::pi / 2},
                   1};
  ctx.onFrame(frame);
  ctx.chooseNextColor();
  EXPECT_EQ(ctx.currentColor(), autochroma::testing::kGreen);
  ctx.beginColor();
  ctx.onFrame(frame);
  EXPECT_TRUE(ctx.targetRegionFound());
  ctx.collectSamples();
  ctx.learnHistogram();
  if (learnt != nullptr) *learnt = ctx.models()[autochroma::testing::kGreen];
  return ctx.record(autochroma::testing::kGreen).samples;
}

TEST_F(RobotContextTest, AFloorIsSampledWithTheWallsOfItsColour) {
  // Corridor 1's "wall and ground": the wall, lit unlike the floor, must be in
  // the samples or its histogram misses the walls.
  const size_t with_wall = floorSamples(floorUnderWall(), autochroma::testing::kGreen);
  const size_t floor_only = floorSamples(floorUnderWall(), autochroma::testing::kWhite);
  EXPECT_GT(floor_only, 0U);
  EXPECT_GT(with_wall, floor_only + 1000) << "the wall's rows above the floor are sampled";
}

TEST_F(RobotContextTest, TheBallIsNotSampledAsTheCarpet) {
  // From 1.7 m left of the centre spot the ball (0.5, 0.3) lies in view.
  const size_t with_ball = floorSamples(floorUnderWall(), autochroma::testing::kWhite);
  const size_t without = floorSamples(floorUnderWall(), autochroma::testing::kWhite, {}, false);
  EXPECT_LT(with_ball + 50, without) << "the ball's pixels, and what it hides, are left out";
}

TEST_F(RobotContextTest, AFloorIsSampledIntoTheImagesCorners) {
  // The lens darkens the corners; a carpet sampled only in the middle of its
  // image gave a Gaussian that missed 8 % of the lab's carpet. The floor's
  // image from here (head tilted down) spans columns 1-207 and rows 34-110:
  // a darker patch at its lower left corner.
  hal::Frame frame = floorUnderWall();
  const vision::Color3 corner{{40, 128, 128}};
  for (int y = 98; y < 110; ++y)
    for (int x = 2; x < 14; ++x)
      std::copy(corner.c.begin(), corner.c.end(), frame.pixel(x, y));
  vision::ColorModel learnt;
  floorSamples(frame, autochroma::testing::kWhite, {}, true, &learnt);
  const auto* h = std::get_if<vision::HistogramModel>(&learnt);
  ASSERT_NE(h, nullptr);
  EXPECT_GT(h->probability(corner), 0.0);
}

TEST_F(RobotContextTest, TheFieldsLinesAreNotSampledAsTheCarpet) {
  // A line is no candidate (too narrow to learn from), but the robot knows
  // where it is painted: sampled as the carpet, it taught green the white.
  planning::CandidateRegion line{
      "a_line", autochroma::testing::kWhite, 0.0, 0.9, 0.0, 4.0, 0.3, {}, true, 0.0};
  const size_t without = floorSamples(floorUnderWall(), autochroma::testing::kWhite);
  const size_t with_line = floorSamples(floorUnderWall(), autochroma::testing::kWhite, {line});
  EXPECT_GT(with_line, 0U);
  EXPECT_LT(with_line + 500, without) << "the line's rows, and a margin, are left out";
}

TEST_F(RobotContextTest, TimeForAColourAddsItsFirstWalk) {
  // Time[Color] bounds the search, not the walk: a goal at the field's far
  // end is 20 s away at walking speed.
  ctx.chooseNextColor();  // the carpet it stands on: no walk
  ctx.beginColor();
  ctx.planTarget();
  ctx.nextColor();
  ctx.chooseNextColor();
  ctx.beginColor();
  ctx.planTarget();
  const double walk_s = planning::walkDurationS(ctx.pose(), ctx.targetPose(), params.walk);
  ASSERT_GT(walk_s, 1.0) << "the premise: the target is a walk away";
  clock.advanceSeconds(params.time_per_color_s + walk_s - 0.5);
  EXPECT_FALSE(ctx.colorTimeExceeded());
  // Planning again (a lost candidate) does not extend it further.
  ctx.planTarget();
  clock.advanceSeconds(1.0);
  EXPECT_TRUE(ctx.colorTimeExceeded());
}

// The odometry that moves `from` to `to`, in from's frame.
hal::Odometry odometryTo(const hal::Pose2D& from, const hal::Pose2D& to) {
  const double c = std::cos(from.theta_rad);
  const double s = std::sin(from.theta_rad);
  const double dx = to.x_m - from.x_m;
  const double dy = to.y_m - from.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, hal::wrapAngle(to.theta_rad - from.theta_rad)};
}

// Corridor 2's field and one wall of the given length, the only colour, its
// face looking along +y into the corridor.
planning::WorldModel corridorWithWall(double length_m) {
  planning::WorldModel corridor;
  corridor.colors = {"wall"};
  corridor.bounds = {-4.0, 4.0, -1.2, 1.2};
  planning::CandidateRegion wall{"wall_right", 0, 0.0, -1.25, 1.3, length_m, 2.6, {}};
  wall.face = true;
  wall.depth_m = 0.1;
  wall.yaw_rad = std::numbers::pi / 2;
  corridor.regions = {wall};
  return corridor;
}

// Dead reckoning that is exact, so that a test puts the robot where it wants.
ColorLearningParams exactOdometry() {
  ColorLearningParams p;
  p.localize = false;
  p.filter.motion.odometry_gain = 1.0;
  return p;
}

TEST_F(RobotContextTest, ALongWallIsSampledAtEveryStationIntoOneObserved) {
  // Corridor 2's 9 m wall, under lamps a few metres apart: one stretch of it
  // is not the colour of the rest.
  const planning::WorldModel corridor = corridorWithWall(9.0);
  ColorLearningParams p = exactOdometry();
  p.learner.policy = learning::ModelPolicy::kAllHist;
  hal::Pose2D at{3.0, 0.0, -std::numbers::pi / 2};
  vision::ColorMap corridor_map{vision::Quantizer{}, corridor.colors};
  RobotContext c{corridor, {}, p, camera, legs, clock, corridor_map, at, 1};
  ON_CALL(camera, pose()).WillByDefault(Return(hal::CameraPose{0.18, 0.0, 0.0}));
  // A grey wall fills the view, wherever the robot stands.
  hal::Frame grey(208, 160);
  std::fill(grey.pixels.begin(), grey.pixels.end(), uint8_t{128});

  c.onFrame(grey);
  c.chooseNextColor();
  ASSERT_EQ(c.currentColor(), 0);
  c.beginColor();
  c.planTarget();
  ASSERT_EQ(c.stations().size(), 3u);
  size_t collected = 0;
  for (size_t k = 0; k < 3; ++k) {
    ASSERT_EQ(c.station(), k);
    EXPECT_NEAR(c.targetPose().x_m, c.stations()[k].x_m, 1e-6) << "faces its own stretch";
    if (k > 0) {
      // Seen from the last station the wall is in view, but that stretch is
      // sampled: nothing is found until the robot stands at this one.
      c.onFrame(grey);
      EXPECT_FALSE(c.targetRegionFound()) << k;
    }
    EXPECT_CALL(legs, readOdometry())
        .WillOnce(Return(odometryTo(at, c.targetPose())))
        .WillRepeatedly(Return(hal::Odometry{}));
    at = c.targetPose();
    c.onFrame(grey);
    ASSERT_TRUE(c.targetRegionFound()) << k;
    for (int f = 0; f < p.frames_per_pose; ++f) {
      EXPECT_FALSE(c.stationSampled()) << k;
      c.onFrame(grey);
      c.collectSamples();
    }
    if (k + 1 < 3) {
      ASSERT_TRUE(c.stationSampled()) << k;
      c.nextStation();
      c.planTarget();  // on to the next, keeping Observed
    } else {
      EXPECT_FALSE(c.stationSampled()) << "the last station ends in the test";
      EXPECT_TRUE(c.enoughSamples());
    }
    EXPECT_GT(c.observedCount(), collected) << "station " << k << " adds to the earlier ones";
    collected = c.observedCount();
  }
  c.learnHistogram();
  EXPECT_EQ(c.record(0).samples, collected);
  // A retry after a failed Valid() starts again at the first station, afresh.
  c.removeColorFromMap();
  c.planTarget();
  EXPECT_EQ(c.station(), 0u);
  EXPECT_EQ(c.observedCount(), 0u);
}

TEST_F(RobotContextTest, AWallIsSampledAcrossItsWholeWidth) {
  // A face's box lies inside it from end to end; shrunk across as well, it
  // left out the ends the lens darkens, and a Gaussian of the middle missed
  // a fifth of the lab's blue goal and white border. Its foot and top, where
  // the pose's error shows, are still kept out.
  const planning::WorldModel corridor = corridorWithWall(2.0);
  ColorLearningParams p = exactOdometry();
  vision::ColorMap corridor_map{vision::Quantizer{}, corridor.colors};
  // 1.25 m before the 2 m wall, which fills the view's width.
  RobotContext c{
      corridor, {}, p, camera, legs, clock, corridor_map, {0.0, 0.0, -std::numbers::pi / 2}, 1};
  ON_CALL(camera, pose()).WillByDefault(Return(hal::CameraPose{0.18, 0.0, 0.0}));
  hal::Frame frame(208, 160);
  std::fill(frame.pixels.begin(), frame.pixels.end(), uint8_t{128});
  c.onFrame(frame);
  c.chooseNextColor();
  c.beginColor();
  c.planTarget();
  c.onFrame(frame);
  ASSERT_TRUE(c.targetRegionFound());
  const planning::ImageBox predicted = c.predictedBox();
  ASSERT_EQ(predicted.x0, 0);
  ASSERT_EQ(predicted.x1, 208);
  EXPECT_EQ(c.sampleBox().x0, 0);
  EXPECT_EQ(c.sampleBox().x1, 208);
  EXPECT_GT(c.sampleBox().y0, predicted.y0);
  EXPECT_LT(c.sampleBox().y1, predicted.y1);
}

TEST_F(RobotContextTest, ALaterStationMissedLearnsFromTheEarlierOnes) {
  const planning::WorldModel corridor = corridorWithWall(9.0);
  ColorLearningParams p = exactOdometry();
  const hal::Pose2D start{3.0, 0.0, -std::numbers::pi / 2};
  vision::ColorMap corridor_map{vision::Quantizer{}, corridor.colors};
  RobotContext c{corridor, {}, p, camera, legs, clock, corridor_map, start, 1};
  ON_CALL(camera, pose()).WillByDefault(Return(hal::CameraPose{0.18, 0.0, 0.0}));
  hal::Frame grey(208, 160);
  std::fill(grey.pixels.begin(), grey.pixels.end(), uint8_t{128});
  c.onFrame(grey);
  c.chooseNextColor();
  c.beginColor();
  c.planTarget();
  EXPECT_CALL(legs, readOdometry())
      .WillOnce(Return(odometryTo(start, c.targetPose())))
      .WillRepeatedly(Return(hal::Odometry{}));
  for (int f = 0; f <= p.frames_per_pose; ++f) {
    c.onFrame(grey);
    c.collectSamples();
  }
  ASSERT_GE(c.observedCount(), p.min_samples);
  c.nextStation();
  c.planTarget();
  c.startRotation();
  EXPECT_FALSE(c.stationMissed()) << "still turning";
  EXPECT_CALL(legs, readOdometry()).WillRepeatedly(Return(hal::Odometry{0.0, 0.0, 1.0}));
  for (int f = 0; f < 7; ++f)
    c.onFrame(grey);
  ASSERT_TRUE(c.rotationExceeded());
  EXPECT_TRUE(c.stationMissed());
}

TEST_F(RobotContextTest, TheFilterKeepsToTheWorldsField) {
  // A corridor, not the lab's 6 x 4 m the filter's params default to.
  planning::WorldModel corridor = world;
  corridor.bounds = {-5.0, 5.0, -1.0, 1.0};
  RobotContext c{corridor, {}, params, camera, legs, clock, map, {4.5, 0.0, 0.0}, 1};
  const planning::FieldBounds& b = c.filter().params().bounds;
  EXPECT_EQ(b.x_min_m, -5.0);
  EXPECT_EQ(b.x_max_m, 5.0);
  EXPECT_EQ(b.y_min_m, -1.0);
  EXPECT_EQ(b.y_max_m, 1.0);
  EXPECT_NEAR(c.poseEstimate().pose.x_m, 4.5, 0.05);
}

TEST_F(RobotContextTest, SteeringReaimsEachFrame) {
  ctx.chooseNextColor();
  ctx.beginColor();
  EXPECT_CALL(legs, walk(_)).Times(3);
  ctx.planTarget();
  ctx.steer();
  ctx.steer();
}

// Camera, legs and clock of a robot standing still with its head level.
struct StillDevices {
  StillDevices() {
    ON_CALL(camera, intrinsics()).WillByDefault(Return(hal::CameraIntrinsics{}));
    ON_CALL(camera, pose()).WillByDefault(Return(lens));
    ON_CALL(legs, readOdometry()).WillByDefault(Return(hal::Odometry{}));
  }
  const hal::CameraPose lens{0.18, 0.0, 0.0};
  NiceMock<MockCamera> camera;
  NiceMock<MockLocomotion> legs;
  FakeClock clock;
};

void paintBox(hal::Frame& frame, const planning::ImageBox& b, uint8_t y, uint8_t cb, uint8_t cr) {
  for (int py = b.y0; py < b.y1; ++py)
    for (int px = b.x0; px < b.x1; ++px) {
      uint8_t* p = frame.pixel(px, py);
      p[0] = y;
      p[1] = cb;
      p[2] = cr;
    }
}

// Valid() for the yellow goal seen from 1.5 m: the goal's box painted in the
// goal's colour, and with `room_patch` a 60 x 20 px patch of it high on the
// room wall. `room_fraction` is valid.max_room_fraction.
bool goalValid(bool room_patch, double room_fraction) {
  planning::WorldModel world;
  world.colors = {"yellow"};
  planning::CandidateRegion goal{"goal_yellow", 0, -3.0, 0.0, 0.15, 0.8, 0.3, {}};
  goal.face = true;
  goal.depth_m = 0.05;
  world.regions.push_back(goal);
  StillDevices d;
  vision::ColorMap map{vision::Quantizer{}, world.colors};
  ColorLearningParams params;
  params.localize = false;
  params.candidate.valid.max_room_fraction = room_fraction;
  const hal::Pose2D at{-1.5, 0.0, std::numbers::pi};
  RobotContext ctx{world, {}, params, d.camera, d.legs, d.clock, map, at, 1};

  hal::Frame frame(208, 160);
  paintBox(frame, {0, 0, 208, 160}, 128, 128, 128);  // the room
  const planning::ImageBox box = planning::clippedBox(
      planning::expectedView(goal, at, hal::CameraIntrinsics{}, d.lens), hal::CameraIntrinsics{});
  paintBox(frame, {0, box.y1, 208, 160}, 60, 100, 100);  // the floor
  paintBox(frame, box, 200, 60, 160);
  if (room_patch) paintBox(frame, {20, 2, 80, 22}, 200, 60, 160);

  std::vector<vision::ColorModel> models(1);
  models[0] = vision::GaussianModel::fromParameters({200.0, 60.0, 160.0}, {4.0, 4.0, 4.0}, 100);
  map.update(models, {});
  ctx.chooseNextColor();
  EXPECT_EQ(ctx.currentColor(), 0);
  ctx.beginColor();
  ctx.onFrame(frame);
  return ctx.colorValid();
}

TEST_F(RobotContextTest, AnObjectsColourThatPaintsTheRoomIsNotValid) {
  // facing_out_between_beacons: blue learnt from the room wall beside the
  // blue goal passed Valid(), and every later frame showed the goal.
  EXPECT_TRUE(goalValid(false, 0.05));
  EXPECT_FALSE(goalValid(true, 0.05));
  // The control: without the room check the same frame passes, so it is the
  // room check that refuses it, not the spill limit around the goal.
  EXPECT_TRUE(goalValid(true, 1.0));
}

// The yellow goal learnt from 1 m with the dark-blue robot standing
// between: whether the goal was found, and the probability the learnt
// histogram gives the robot's colour. `grow` is occluder_grow; 0 hides
// nothing.
struct BehindRobot {
  bool found = false;
  double robot_probability = 0.0;
};
BehindRobot learnGoalBehindRobot(double grow) {
  planning::WorldModel world;
  world.colors = {"yellow", "dark_blue"};
  planning::CandidateRegion goal{"goal_yellow", 0, -3.0, 0.0, 0.15, 0.8, 0.3, {}};
  goal.face = true;
  goal.depth_m = 0.05;
  world.regions.push_back(goal);
  // Needing yellow, the robot waits for it: yellow is learnt first.
  planning::CandidateRegion robot{"robot_dark_blue", 1, -2.5, 0.0, 0.15, 0.3, 0.3, {0}};
  robot.depth_m = 0.15;
  world.regions.push_back(robot);
  StillDevices d;
  const hal::CameraIntrinsics intrinsics;
  vision::ColorMap map{vision::Quantizer{}, world.colors};
  ColorLearningParams params;
  params.localize = false;
  params.candidate.occluder_grow = grow;
  const hal::Pose2D at{-2.0, 0.0, std::numbers::pi};
  RobotContext ctx{world, {}, params, d.camera, d.legs, d.clock, map, at, 1};

  hal::Frame frame(208, 160);
  const auto box = [&](const planning::CandidateRegion& r) {
    return planning::clippedBox(planning::expectedView(r, at, intrinsics, d.lens), intrinsics);
  };
  paintBox(frame, {0, 0, 208, 160}, 128, 128, 128);  // the room
  const planning::ImageBox goal_box = box(goal);
  paintBox(frame, {0, goal_box.y1, 208, 160}, 60, 100, 100);  // the floor
  // Where the goal should show, the robot's uniform does: the world model
  // stands the robot 0.5 m before the goal, across most of it.
  paintBox(frame, goal_box, 40, 170, 110);
  ctx.chooseNextColor();
  EXPECT_EQ(ctx.currentColor(), 0);
  ctx.beginColor();
  ctx.onFrame(frame);
  BehindRobot out;
  out.found = ctx.targetRegionFound();
  if (!out.found) return out;
  ctx.collectSamples();
  ctx.learnHistogram();
  const auto& h = std::get<vision::HistogramModel>(ctx.models()[0]);
  out.robot_probability = h.probability({40, 170, 110});
  return out;
}

TEST_F(RobotContextTest, AnObjectBeforeTheCandidateIsNotSampled) {
  // robots_block_yellow_goal: the dark-blue uniform before the goal was the
  // most uniform unlabelled placement near the goal's prediction, and yellow
  // was learnt from it.
  // The robot hides the goal: too little of it shows to be learnt
  // from this pose, and nothing of the robot is.
  const BehindRobot hidden = learnGoalBehindRobot(ColorLearningParams{}.candidate.occluder_grow);
  EXPECT_EQ(hidden.robot_probability, 0.0);
  EXPECT_FALSE(hidden.found);
  // The control: with nothing hidden, the same frame teaches yellow the robot.
  const BehindRobot open = learnGoalBehindRobot(0.0);
  ASSERT_TRUE(open.found);
  EXPECT_GT(open.robot_probability, 0.0);
}

TEST_F(RobotContextTest, UnvalidatedColourIsTakenOutAtNextColor) {
  ctx.chooseNextColor();
  const int c = ctx.currentColor();
  ctx.beginColor();
  ctx.learnGaussian();  // no samples: a model, but never validated
  ctx.nextColor();
  EXPECT_FALSE(ctx.learnt(c));
  EXPECT_FALSE(vision::isLearnt(ctx.models()[static_cast<size_t>(c)]));
}

TEST_F(RobotContextTest, ARefinementNotYetValidGivesWayToTheValidHistogram) {
  // Line 15 over a second object: the valid histogram stays known whatever
  // the refinement does, and one that Time[Color] cut off before Valid() is
  // undone, its samples with it.
  ON_CALL(camera, pose()).WillByDefault(Return(hal::CameraPose{0.18, 0.0, -0.3}));
  EXPECT_CALL(legs, readOdometry())
      .WillOnce(Return(hal::Odometry{0.0, 1.7, -1.5707963267948966}))
      .WillRepeatedly(Return(hal::Odometry{}));
  ctx.onFrame(floorUnderWall());
  ctx.chooseNextColor();
  const int c = ctx.currentColor();
  ctx.beginColor();
  ctx.onFrame(floorUnderWall());
  ASSERT_TRUE(ctx.targetRegionFound());
  ctx.collectSamples();
  ctx.learnHistogram();
  const auto* valid = std::get_if<vision::HistogramModel>(&ctx.models()[static_cast<size_t>(c)]);
  ASSERT_NE(valid, nullptr);
  const uint64_t valid_total = valid->total();
  const size_t valid_samples = ctx.record(c).samples;
  ASSERT_GT(valid_samples, 0U);

  ctx.refine();
  EXPECT_TRUE(ctx.refining());
  EXPECT_TRUE(ctx.learnt(c)) << "valid before it is refined";
  ctx.collectSamples();  // the same frame again: the carpet is still unlabelled
  ctx.learnHistogram();
  const auto* refined = std::get_if<vision::HistogramModel>(&ctx.models()[static_cast<size_t>(c)]);
  ASSERT_NE(refined, nullptr);
  EXPECT_GT(refined->total(), valid_total) << "the histogram is updated, not replaced";
  EXPECT_EQ(ctx.record(c).refinements, 1);

  ctx.nextColor();  // Time[Color] ran out before Valid()
  EXPECT_TRUE(ctx.learnt(c));
  EXPECT_FALSE(ctx.refining());
  const auto* kept = std::get_if<vision::HistogramModel>(&ctx.models()[static_cast<size_t>(c)]);
  ASSERT_NE(kept, nullptr);
  EXPECT_EQ(kept->total(), valid_total);
  EXPECT_EQ(ctx.record(c).samples, valid_samples);
  EXPECT_EQ(ctx.record(c).refinements, 0);
}

class RunnerTest : public RobotContextTest {
 protected:
  Machine machine{states(), transitions(), eventNames(), kIdle, ctx, clock};
  Runner runner{machine, ctx, camera, legs};
};

TEST_F(RunnerTest, LostCameraFaultsAndRecoversThroughHistory) {
  machine.start();
  machine.dispatch(hsm::Event::of(kStart));
  ON_CALL(camera, grab(_)).WillByDefault(Return(blankFrame()));
  runner.step();  // SelectColor -> LearningColor / SelectTarget
  runner.step();  // -> Moving
  ASSERT_TRUE(machine.isIn(kMoving)) << machine.activePath();

  EXPECT_CALL(legs, stop()).Times(::testing::AtLeast(1));
  ON_CALL(camera, grab(_)).WillByDefault([](hal::CameraStatus* s) {
    if (s != nullptr) *s = hal::CameraStatus::kLost;
    return std::optional<hal::Frame>{};
  });
  runner.step();
  EXPECT_TRUE(machine.isIn(kFault));
  runner.step();
  EXPECT_TRUE(machine.isIn(kFault)) << "no frames: stays in Fault";

  ON_CALL(camera, grab(_)).WillByDefault(Return(blankFrame()));
  runner.step();
  // Back in the colour it was learning, which re-plans from its start.
  EXPECT_TRUE(machine.isIn(kLearningColor)) << machine.activePath();
}

TEST_F(RunnerTest, ACameraThatGoesQuietCountsAsLost) {
  machine.start();
  machine.dispatch(hsm::Event::of(kStart));
  ON_CALL(camera, grab(_)).WillByDefault([](hal::CameraStatus* st) {
    if (st != nullptr) *st = hal::CameraStatus::kNoFrame;
    return std::optional<hal::Frame>{};
  });
  for (int i = 0; i < 29; ++i)
    runner.step();
  EXPECT_FALSE(machine.isIn(kFault));
  runner.step();
  EXPECT_TRUE(machine.isIn(kFault)) << "30 cycles without a frame";
}

TEST_F(RunnerTest, JointFaultStopsLearning) {
  machine.start();
  machine.dispatch(hsm::Event::of(kStart));
  ON_CALL(camera, grab(_)).WillByDefault(Return(blankFrame()));
  runner.step();
  ON_CALL(legs, status()).WillByDefault(Return(hal::JointStatus::kFault));
  runner.step();
  EXPECT_TRUE(machine.isIn(kFault));
  ON_CALL(legs, status()).WillByDefault(Return(hal::JointStatus::kOk));
  runner.step();
  EXPECT_TRUE(machine.isIn(kLearning));
}

// With nothing in view the robot searches, turns a full circle, gives up on
// each colour in turn and ends in Done, writing its results.
TEST_F(RunnerTest, NothingInViewEndsDoneAfterEveryColour) {
  machine.start();
  machine.dispatch(hsm::Event::of(kStart));
  ON_CALL(camera, grab(_)).WillByDefault(Return(blankFrame()));
  // Every odometry read reports a turn, so searching completes quickly; the
  // clock moves 1/30 s a frame.
  ON_CALL(legs, readOdometry()).WillByDefault(Return(hal::Odometry{0.0, 0.0, 0.3}));
  int cycles = 0;
  while (runner.step() && cycles < 20000) {
    clock.advanceUs(33333);
    ++cycles;
  }
  EXPECT_TRUE(machine.isIn(kDone)) << machine.activePath();
  EXPECT_LT(cycles, 20000);
}

}  // namespace
}  // namespace autochroma::color_learning
