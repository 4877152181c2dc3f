// The free-space machine's robot context on mocked HAL devices: dead reckoning
// from odometry, the laser's scans (and its faults), frames grabbed only when
// one is due, the attempts and their direction, and how the kept views split
// into training, held-out and test sets along the route.
//
// The rig is small (a 120 x 120 omni image, a 100 px bird-eye view) and the
// robot drives straight along +x, so where it is and what the laser sees are
// known exactly.
#include "free_space/free_space_robot.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <numbers>
#include <optional>
#include <vector>

#include "freespace/laser_labeler.hpp"
#include "freespace/synthetic_scans.hpp"
#include "mocks/hal_mocks.hpp"
#include "mocks/omni_camera_mock.hpp"

namespace autochroma::free_space {
namespace {

using ::testing::_;
using ::testing::AllOf;
using ::testing::DoubleEq;
using ::testing::Field;
using ::testing::Invoke;
using ::testing::NiceMock;
using ::testing::Return;

hal::OmniIntrinsics smallOmni() {
  hal::OmniIntrinsics o;
  o.width_px = 120;
  o.height_px = 120;
  o.center_x_px = 60.0;
  o.center_y_px = 60.0;
  o.horizon_radius_px = 45.0;
  o.rim_radius_px = 58.0;
  o.body_mask_radius_px = 12.0;
  o.viewpoint_height_m = 0.8;
  return o;
}

FreeSpaceRobotParams smallParams() {
  FreeSpaceRobotParams p;
  p.bird_eye.size_px = 100;
  p.bird_eye.metres_per_px = 0.04;  // 4 m across
  p.grid_size_m = 6.0;
  p.grid_cell_m = 0.04;
  p.train_views = 4;
  p.test_views = 3;
  p.held_out_views = 1;
  p.frames_per_view_kept = 2;  // 14 frames an attempt
  p.max_attempts = 2;
  return p;
}

class FakeOperator final : public Operator {
 public:
  void restart(bool reversed) override { restarts.push_back(reversed); }
  hal::WalkCommand command() override { return walk; }
  bool finished() const override { return done; }
  double routeLength() const override { return length_m; }

  std::vector<bool> restarts;
  hal::WalkCommand walk{0.3, 0.0, 0.1};
  bool done = false;
  double length_m = 4.0;
};

// A 180-degree, 1-degree scan from a laser at x = laser_x_m (heading +x) of a
// wall across the world at x = wall_x_m; beams that miss it return max range.
hal::RangeScan wallScan(double laser_x_m, double wall_x_m) {
  hal::RangeScan scan;
  scan.start_angle_rad = -std::numbers::pi / 2;
  scan.increment_rad = std::numbers::pi / 180;
  scan.max_range_m = 8.0;
  for (int b = 0; b <= 180; ++b) {
    const double c = std::cos(scan.start_angle_rad + b * scan.increment_rad);
    const double r = c > 1e-6 ? (wall_x_m - laser_x_m) / c : 1e9;
    scan.ranges_m.push_back(static_cast<float>(std::min(r, scan.max_range_m)));
  }
  return scan;
}

// The devices, the operator and the robot, driven one control cycle at a time.
struct Rig {
  explicit Rig(const FreeSpaceRobotParams& params = smallParams()) {
    frame = hal::Frame(120, 120);
    for (size_t i = 0; i < frame.pixels.size(); i += 3) {
      frame.pixels[i] = 120;
      frame.pixels[i + 1] = 128;
      frame.pixels[i + 2] = 128;
    }
    ON_CALL(camera, intrinsics()).WillByDefault(Return(smallOmni()));
    ON_CALL(camera, grab()).WillByDefault(Invoke([this] {
      ++grabs;
      return std::optional<hal::Frame>(frame);
    }));
    ON_CALL(laser, read(_)).WillByDefault(Invoke([this](hal::RangeScan& scan) {
      if (pending.empty()) return false;
      scan = pending.front();
      pending.pop_front();
      return true;
    }));
    ON_CALL(wheels, readOdometry()).WillByDefault(Invoke([this] {
      const hal::Odometry o = odometry;
      odometry = {};
      return o;
    }));
    robot = std::make_unique<FreeSpaceRobot>(camera, laser, wheels, op, params);
  }

  // Drives dx_m forward, then senses; with `wall`, the laser sees a wall
  // across x = 2 m (world) from where the robot now is. Keeps a frame that
  // arrived, as the machine's Frame event does.
  bool cycle(double dx_m, bool wall = false) {
    odometry = {dx_m, 0.0, 0.0};
    x_m += dx_m;
    if (wall) pending.push_back(wallScan(x_m + 0.14, 2.0));
    const bool got = robot->sense();
    if (got) robot->collectFrame();
    return got;
  }
  int driveTo(double route_m, double step_m, bool wall = false) {
    int frames = 0;
    while (robot->travelled() + step_m <= route_m + 1e-9)
      frames += cycle(step_m, wall) ? 1 : 0;
    return frames;
  }

  NiceMock<autochroma::testing::MockOmniCamera> camera;
  NiceMock<autochroma::testing::MockRangeSensor> laser;
  NiceMock<autochroma::testing::MockLocomotion> wheels;
  FakeOperator op;
  hal::Frame frame;
  std::deque<hal::RangeScan> pending;
  hal::Odometry odometry;
  double x_m = 0.0;
  int grabs = 0;
  std::unique_ptr<FreeSpaceRobot> robot;
};

size_t countLabel(const std::vector<KeptView>& views, uint8_t label) {
  size_t n = 0;
  for (const KeptView& v : views)
    n += static_cast<size_t>(cv::countNonZero(v.labels == label));
  return n;
}

TEST(FreeSpaceRobot, SenseIntegratesOdometryInTheRobotsOwnFrame) {
  Rig rig;
  const std::vector<hal::Odometry> steps = {
      {1.0, 0.0, std::numbers::pi / 2}, {0.5, 0.2, 0.0}, {0.0, 0.0, -std::numbers::pi / 4}};
  hal::Pose2D expected;
  for (const hal::Odometry& o : steps) {
    rig.odometry = o;
    EXPECT_FALSE(rig.robot->sense());
    expected = hal::compose(expected, o);
  }
  // By hand: 1 m along x and a left turn; 0.5 m forward (+y) and 0.2 m left (-x).
  EXPECT_NEAR(rig.robot->pose().x_m, 0.8, 1e-12);
  EXPECT_NEAR(rig.robot->pose().y_m, 0.5, 1e-12);
  EXPECT_NEAR(rig.robot->pose().theta_rad, std::numbers::pi / 4, 1e-12);
  EXPECT_NEAR(rig.robot->pose().x_m, expected.x_m, 1e-12);
  EXPECT_NEAR(rig.robot->pose().y_m, expected.y_m, 1e-12);
  EXPECT_NEAR(rig.robot->travelled(), 1.0 + std::hypot(0.5, 0.2), 1e-12);
  EXPECT_EQ(rig.grabs, 0);  // not collecting
}

TEST(FreeSpaceRobot, ValidScansLabelTheViewsAndInvalidOnesRaiseALaserFault) {
  // Two drives of one frame each, one with good scans and one with broken
  // ones; the good drive's view has free floor and the wall in it.
  FreeSpaceRobotParams params = smallParams();
  params.train_views = 1;
  params.test_views = 1;
  params.held_out_views = 0;
  params.frames_per_view_kept = 1;  // 2 frames: the first at 0.5 m
  for (bool broken : {false, true}) {
    SCOPED_TRACE(broken ? "broken scans" : "good scans");
    Rig rig(params);
    rig.op.length_m = 2.0;
    rig.robot->startAttempt();
    rig.robot->resumeCollecting();
    for (int i = 0; i < 6; ++i) {  // to 0.6 m
      hal::RangeScan scan = wallScan(rig.x_m + 0.14, 2.0);
      if (broken) scan.ranges_m[90 + i] = -0.5F;
      rig.pending.push_back(scan);
      rig.cycle(0.1);
      EXPECT_EQ(rig.robot->laserFault(), broken);
    }
    EXPECT_EQ(rig.grabs, 1);
    rig.robot->labelFrames();
    ASSERT_EQ(rig.robot->trainingViews().size(), 1U);
    const cv::Mat& labels = rig.robot->trainingViews()[0].labels;
    ASSERT_EQ(labels.rows, 100);
    ASSERT_EQ(labels.cols, 100);
    if (broken) {
      EXPECT_EQ(cv::countNonZero(labels != freespace::kUnknown), 0);
      EXPECT_FALSE(rig.robot->enoughLabelledPixels());
    } else {
      EXPECT_GT(cv::countNonZero(labels == freespace::kFree), 500);
      EXPECT_GT(cv::countNonZero(labels == freespace::kObstacle), 100);
      // The wall is ahead (up the view) and behind the laser nothing is known.
      EXPECT_EQ(labels.at<uint8_t>(30, 50), freespace::kFree);     // 0.8 m ahead
      EXPECT_EQ(labels.at<uint8_t>(5, 50), freespace::kObstacle);  // 1.8 m ahead, past the wall
      EXPECT_EQ(labels.at<uint8_t>(90, 50), freespace::kUnknown);  // 1.6 m behind
    }
  }
}

TEST(FreeSpaceRobot, AGoodScanAfterABadOneClearsTheFault) {
  Rig rig;
  hal::RangeScan bad = wallScan(0.14, 2.0);
  bad.ranges_m[0] = std::nanf("");
  rig.pending.push_back(bad);
  rig.cycle(0.0);
  EXPECT_TRUE(rig.robot->laserFault());
  EXPECT_EQ(rig.robot->laserFaultReason().rfind("a bad scan: beam 0 range", 0), 0U)
      << rig.robot->laserFaultReason();
  rig.cycle(0.0);  // no scan at all: still faulted
  EXPECT_TRUE(rig.robot->laserFault());
  rig.pending.push_back(wallScan(0.14, 2.0));
  rig.cycle(0.0);
  EXPECT_FALSE(rig.robot->laserFault());
  // A bad scan then a good one in the same cycle: the last one decides.
  rig.pending.push_back(bad);
  rig.pending.push_back(wallScan(0.14, 2.0));
  rig.cycle(0.0);
  EXPECT_FALSE(rig.robot->laserFault());
  hal::RangeScan no_beams = wallScan(0.14, 2.0);
  no_beams.ranges_m.clear();
  rig.pending.push_back(no_beams);
  rig.cycle(0.0);
  EXPECT_TRUE(rig.robot->laserFault());
}

TEST(FreeSpaceRobot, ALaserThatStopsAnsweringIsAFaultUntilItAnswersAgain) {
  Rig rig;
  rig.pending.push_back(wallScan(0.14, 2.0));
  rig.cycle(0.0);
  EXPECT_FALSE(rig.robot->laserFault());
  // No scan and the driver says it has gone quiet (its own timeout).
  ON_CALL(rig.laser, answering()).WillByDefault(Return(false));
  ON_CALL(rig.laser, faultReason()).WillByDefault(Return("no scan for 0.30 s"));
  rig.cycle(0.0);
  EXPECT_TRUE(rig.robot->laserFault());
  EXPECT_EQ(rig.robot->laserFaultReason(), "no scan for 0.30 s");
  ON_CALL(rig.laser, answering()).WillByDefault(Return(true));
  rig.pending.push_back(wallScan(0.14, 2.0));
  rig.cycle(0.0);
  EXPECT_FALSE(rig.robot->laserFault());
}

TEST(FreeSpaceRobot, FramesAreGrabbedOnlyWhenOneIsDue) {
  FreeSpaceRobotParams params = smallParams();
  params.train_views = 2;
  params.test_views = 2;
  params.frames_per_view_kept = 1;  // 4 frames: every 0.7 m, the first half a spacing in
  Rig rig(params);
  rig.op.length_m = 2.8;

  // Not collecting yet: no frame however far it drives.
  EXPECT_CALL(rig.camera, grab()).Times(0);
  rig.cycle(0.5);
  rig.cycle(0.5);
  ::testing::Mock::VerifyAndClearExpectations(&rig.camera);

  rig.robot->startAttempt();  // at 1.0 m: frames due at 1.35, 2.05, 2.75, 3.45
  rig.robot->resumeCollecting();
  EXPECT_CALL(rig.camera, grab()).Times(0);
  for (int i = 0; i < 3; ++i)
    EXPECT_FALSE(rig.cycle(0.1));  // 1.1 .. 1.3 m
  ::testing::Mock::VerifyAndClearExpectations(&rig.camera);

  EXPECT_CALL(rig.camera, grab()).Times(1);
  EXPECT_TRUE(rig.cycle(0.1));  // 1.4 m
  ::testing::Mock::VerifyAndClearExpectations(&rig.camera);

  EXPECT_CALL(rig.camera, grab()).Times(0);
  for (int i = 0; i < 6; ++i)
    EXPECT_FALSE(rig.cycle(0.1));  // up to 2.0 m
  ::testing::Mock::VerifyAndClearExpectations(&rig.camera);

  EXPECT_CALL(rig.camera, grab()).Times(1);
  EXPECT_TRUE(rig.cycle(0.1));  // 2.1 m
  ::testing::Mock::VerifyAndClearExpectations(&rig.camera);
  EXPECT_FALSE(rig.robot->enoughFrames());

  // Stopping ends collecting: the wheels stop, and past the next frame's
  // place no frame is asked for.
  EXPECT_CALL(rig.wheels, stop()).Times(1);
  EXPECT_CALL(rig.camera, grab()).Times(0);
  rig.robot->stopMotion();
  for (int i = 0; i < 7; ++i)
    EXPECT_FALSE(rig.cycle(0.1));  // 2.8 m
  ::testing::Mock::VerifyAndClearExpectations(&rig.camera);
  ::testing::Mock::VerifyAndClearExpectations(&rig.wheels);

  // Resuming takes the frame that is due, then the rest until there are enough.
  rig.robot->resumeCollecting();
  EXPECT_TRUE(rig.cycle(0.0));
  EXPECT_EQ(rig.driveTo(3.5, 0.1), 1);  // due at 3.45
  EXPECT_TRUE(rig.robot->enoughFrames());
  EXPECT_EQ(rig.grabs, 4);
}

TEST(FreeSpaceRobot, AFrameTheCameraDoesNotHaveIsAskedForAgain) {
  FreeSpaceRobotParams params = smallParams();
  params.train_views = 1;
  params.test_views = 1;
  params.frames_per_view_kept = 1;
  Rig rig(params);
  rig.op.length_m = 2.0;  // frames due at 0.5 and 1.5 m
  rig.robot->startAttempt();
  rig.robot->resumeCollecting();
  rig.driveTo(0.4, 0.1);
  EXPECT_CALL(rig.camera, grab())
      .WillOnce(Return(std::nullopt))
      .WillOnce(Return(std::nullopt))
      .WillOnce(Return(rig.frame));
  EXPECT_FALSE(rig.cycle(0.15));  // 0.55 m: due, but nothing comes
  EXPECT_FALSE(rig.cycle(0.0));
  EXPECT_TRUE(rig.cycle(0.0));
  ::testing::Mock::VerifyAndClearExpectations(&rig.camera);
  EXPECT_CALL(rig.camera, grab()).Times(0);
  EXPECT_FALSE(rig.cycle(0.0));  // kept; the next is due at 1.5 m
}

TEST(FreeSpaceRobot, DriveSendsTheOperatorsCommandToTheWheels) {
  Rig rig;
  rig.op.walk = {0.25, -0.05, 0.4};
  EXPECT_CALL(rig.wheels, walk(AllOf(Field(&hal::WalkCommand::vx_mps, DoubleEq(0.25)),
                                     Field(&hal::WalkCommand::vy_mps, DoubleEq(-0.05)),
                                     Field(&hal::WalkCommand::omega_radps, DoubleEq(0.4)))))
      .Times(1);
  rig.robot->drive();
  rig.op.done = true;
  EXPECT_TRUE(rig.robot->routeFinished());
}

TEST(FreeSpaceRobot, EachAttemptRestartsTheOperatorEveryOtherOneReversed) {
  FreeSpaceRobotParams params = smallParams();
  params.max_attempts = 3;
  Rig rig(params);
  EXPECT_EQ(rig.robot->attempts(), 0);
  EXPECT_TRUE(rig.robot->attemptsLeft());
  rig.robot->startAttempt();
  EXPECT_EQ(rig.op.restarts, (std::vector<bool>{false}));
  EXPECT_EQ(rig.robot->attempts(), 1);
  EXPECT_TRUE(rig.robot->attemptsLeft());
  rig.robot->startAttempt();
  EXPECT_EQ(rig.op.restarts, (std::vector<bool>{false, true}));
  EXPECT_TRUE(rig.robot->attemptsLeft());
  rig.robot->startAttempt();
  EXPECT_EQ(rig.op.restarts, (std::vector<bool>{false, true, false}));
  EXPECT_EQ(rig.robot->attempts(), 3);
  EXPECT_FALSE(rig.robot->attemptsLeft());
}

TEST(FreeSpaceRobot, LabelFramesSplitsTheViewsByRoutePosition) {
  Rig rig;  // 4 + 3 views, 1 of the 4 held out, 2 frames kept per view needed
  rig.robot->startAttempt();
  rig.robot->resumeCollecting();
  EXPECT_EQ(rig.driveTo(4.0, 0.05), 14);
  EXPECT_TRUE(rig.robot->enoughFrames());
  rig.robot->labelFrames();
  const auto& train = rig.robot->trainingViews();
  const auto& held_out = rig.robot->heldOutViews();
  const auto& test = rig.robot->testViews();
  EXPECT_EQ(train.size() + held_out.size(), 4U);
  EXPECT_EQ(held_out.size(), 1U);
  EXPECT_EQ(test.size(), 3U);
  // The first half of the route trains, the second tests; forwards, the
  // route position is the distance driven.
  for (const auto* set : {&train, &held_out}) {
    for (const KeptView& v : *set) {
      EXPECT_LT(v.route_m, 2.0);
      EXPECT_DOUBLE_EQ(v.route_m, v.travelled_m);
    }
  }
  for (const KeptView& v : test) {
    EXPECT_GE(v.route_m, 2.0);
    EXPECT_LE(v.route_m, 4.0);
  }
  // No view is in two sets, and every one is labelled at the view's size.
  std::vector<double> positions;
  for (const auto* set : {&train, &held_out, &test}) {
    for (const KeptView& v : *set) {
      positions.push_back(v.route_m);
      EXPECT_EQ(v.labels.size(), cv::Size(100, 100));
      EXPECT_EQ(v.view.size(), cv::Size(100, 100));
      EXPECT_EQ(v.view.type(), CV_8UC3);
      EXPECT_TRUE(v.truth.empty());  // no truth source
    }
  }
  std::sort(positions.begin(), positions.end());
  EXPECT_EQ(std::adjacent_find(positions.begin(), positions.end()), positions.end());

  // No laser, no labelled pixels: training says why instead of crashing.
  EXPECT_EQ(countLabel(train, freespace::kFree), 0U);
  EXPECT_FALSE(rig.robot->enoughLabelledPixels());
  rig.robot->train();
  EXPECT_FALSE(rig.robot->trainError().empty());
  rig.robot->validate();
  EXPECT_FALSE(rig.robot->modelValid());
}

TEST(FreeSpaceRobot, TheReversedAttemptPlacesItsViewsFromTheRouteEnd) {
  Rig rig;
  rig.robot->startAttempt();
  rig.robot->resumeCollecting();
  EXPECT_EQ(rig.driveTo(4.0, 0.05), 14);
  rig.robot->stopMotion();
  rig.robot->startAttempt();  // back from the end: 14 more frames wanted
  EXPECT_EQ(rig.op.restarts, (std::vector<bool>{false, true}));
  EXPECT_FALSE(rig.robot->enoughFrames());
  EXPECT_FALSE(rig.robot->attemptsLeft());
  rig.robot->resumeCollecting();
  EXPECT_EQ(rig.driveTo(8.0, 0.05), 14);
  EXPECT_TRUE(rig.robot->enoughFrames());
  rig.robot->labelFrames();
  int from_second_drive = 0;
  for (const auto* set :
       {&rig.robot->trainingViews(), &rig.robot->heldOutViews(), &rig.robot->testViews()}) {
    for (const KeptView& v : *set) {
      if (v.travelled_m > 4.0) {
        ++from_second_drive;
        EXPECT_NEAR(v.route_m, 8.0 - v.travelled_m, 1e-9);
      } else {
        EXPECT_NEAR(v.route_m, v.travelled_m, 1e-9);
      }
    }
  }
  EXPECT_GT(from_second_drive, 0);
  EXPECT_EQ(rig.robot->trainingViews().size() + rig.robot->heldOutViews().size(), 4U);
  EXPECT_EQ(rig.robot->testViews().size(), 3U);
  for (const KeptView& v : rig.robot->testViews())
    EXPECT_GE(v.route_m, 2.0);
}

// Drives 2 m along a synthetic room (tests/freespace/synthetic_scans.hpp)
// with odometry that overstates every step by 5 %, the laser seeing the room
// from where the robot really is; returns the true pose, in the robot's own
// frame (its start is its origin).
hal::Pose2D driveTheRoom(Rig& rig, bool with_truth) {
  const auto walls = freespace::testing::roomWithCorners();
  const hal::Pose2D start{-2.2, 1.0, 0.0};
  hal::Pose2D truth;  // robot frame
  if (with_truth) rig.robot->setTruePoseSource([&truth] { return truth; });
  rig.op.length_m = 2.0;
  rig.robot->startAttempt();
  rig.robot->resumeCollecting();
  for (int i = 0; i <= 40; ++i) {
    const double step = i == 0 ? 0.0 : 0.05;
    truth.x_m += step;
    rig.odometry = {1.05 * step, 0.0, 0.0};
    const hal::Pose2D laser = hal::compose(
        hal::compose(start, {truth.x_m, truth.y_m, truth.theta_rad}), {0.14, 0.0, 0.0});
    rig.pending.push_back(freespace::testing::castScan(walls, laser, 0.01, i + 1));
    if (rig.robot->sense()) rig.robot->collectFrame();
  }
  return truth;
}

TEST(FreeSpaceRobot, ScanMatchingHoldsThePoseWhereOdometryDrifts) {
  Rig rig;
  const hal::Pose2D truth = driveTheRoom(rig, true);
  EXPECT_NEAR(rig.robot->deadReckoningPose().x_m, 1.05 * truth.x_m, 1e-9);
  EXPECT_NEAR(rig.robot->pose().x_m, truth.x_m, 0.015);
  EXPECT_NEAR(rig.robot->pose().y_m, truth.y_m, 0.015);
  EXPECT_NEAR(rig.robot->pose().theta_rad, truth.theta_rad, 0.01);
  const freespace::ScanMatchCounts& counts = rig.robot->scanMatchCounts();
  EXPECT_EQ(counts.refused, 1);  // the first scan: no map yet
  EXPECT_EQ(counts.matched + counts.partial, 40);
  // The pose errors at the kept views, against the truth it was given.
  const PoseErrors estimate = rig.robot->poseErrors();
  const PoseErrors dead_reckoning = rig.robot->deadReckoningPoseErrors();
  EXPECT_GT(estimate.views, 5);
  EXPECT_EQ(estimate.views, dead_reckoning.views);
  EXPECT_LT(estimate.max_m, 0.015);
  EXPECT_NEAR(dead_reckoning.max_m, 0.05 * 2.0, 0.01);  // 5 % of the farthest view
  EXPECT_GT(estimate.window_scans, 0);
  EXPECT_LT(estimate.window_max_m, 0.015);
  EXPECT_GT(dead_reckoning.window_max_m, 0.04);  // 5 % of the 1 m window
}

TEST(FreeSpaceRobot, WithoutScanMatchingThePoseIsDeadReckoning) {
  FreeSpaceRobotParams params = smallParams();
  params.scan_matching = false;
  Rig rig(params);
  driveTheRoom(rig, false);
  EXPECT_EQ(rig.robot->pose().x_m, rig.robot->deadReckoningPose().x_m);
  EXPECT_EQ(rig.robot->pose().y_m, rig.robot->deadReckoningPose().y_m);
  EXPECT_NEAR(rig.robot->pose().x_m, 2.1, 1e-9);
  EXPECT_EQ(rig.robot->scanMatchCounts().matched + rig.robot->scanMatchCounts().partial +
                rig.robot->scanMatchCounts().refused,
            0);
  // No truth was given: no pose errors.
  EXPECT_EQ(rig.robot->poseErrors().views, 0);
}

}  // namespace
}  // namespace autochroma::free_space
