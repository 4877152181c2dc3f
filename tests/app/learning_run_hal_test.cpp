// The firmware's learning loop on a HAL that is not the simulator: a camera
// that shows a grey wall, legs that go nowhere, and a clock only the loop's
// endCycle moves. The loop must pace itself by endCycle alone, read the
// camera once a cycle, and stop at the time limit without a simulator type
// anywhere (this binary links no autochroma_sim).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdint>
#include <vector>

#include "app/learning_run.hpp"
#include "hal/robot.hpp"
#include "support/small_world.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

class GreyCamera final : public hal::Camera {
 public:
  explicit GreyCamera(const hal::Clock& clock) : clock_(clock) {}
  hal::CameraIntrinsics intrinsics() const override { return {}; }
  std::optional<hal::Frame> grab(hal::CameraStatus* status) override {
    hal::Frame f(intrinsics().width_px, intrinsics().height_px);
    for (size_t i = 0; i < f.pixels.size(); i += 3) {
      f.pixels[i] = 128;
      f.pixels[i + 1] = 128;
      f.pixels[i + 2] = 128;
    }
    f.timestamp_us = clock_.nowUs();
    f.sequence = grabs++ + skipped;
    if (grabs == skip_after) skipped += 3;  // the driver lost three frames
    if (status != nullptr) *status = hal::CameraStatus::kOk;
    return f;
  }
  hal::CameraPose pose() const override { return {0.2, 0.0, 0.0}; }
  uint32_t grabs = 0;
  uint32_t skip_after = 0;  // 0: never
  uint32_t skipped = 0;

 private:
  const hal::Clock& clock_;
};

class StillLegs final : public hal::Locomotion {
 public:
  hal::HeadLimits headLimits() const override { return {}; }
  hal::HeadAngles head() const override { return head_; }
  void setHead(const hal::HeadAngles& a) override { head_ = a; }
  void walk(const hal::WalkCommand& c) override {
    last_walk = c;
    ++walks;
  }
  hal::Odometry readOdometry() override { return {}; }
  hal::JointStatus status() const override { return hal::JointStatus::kOk; }
  void stop() override { ++stops; }
  hal::WalkCommand last_walk;
  int walks = 0;
  int stops = 0;

 private:
  hal::HeadAngles head_;
};

class FakeRobot final : public hal::RobotHal {
 public:
  hal::Camera* camera() override { return &camera_; }
  hal::Locomotion& locomotion() override { return legs; }
  const hal::Clock& clock() const override { return clock_; }
  void endCycle(double period_s) override {
    periods_s.push_back(period_s);
    clock_.advanceUs(static_cast<int64_t>(period_s * 1e6));
  }
  StillLegs legs;
  std::vector<double> periods_s;
  GreyCamera& greyCamera() { return camera_; }

 private:
  hal::ManualClock clock_;
  GreyCamera camera_{clock_};
};

TEST(LearningRunOnAHal, PacesByEndCycleAndStopsAtTheTimeLimit) {
  const auto world = planning::parseWorld(testing::kSmallWorld, "small");
  ASSERT_TRUE(world) << world.error();
  FakeRobot robot;
  RunOptions options;
  options.max_sim_time_s = 2.0;
  std::vector<double> frame_times_s;
  options.on_frame = [&](const FrameTrace& f) { frame_times_s.push_back(f.sim_time_s); };
  const auto ran =
      runLearning(robot, planning::toWorldModel(world.value()), planning::startPose(world.value()),
                  learningParams(world.value(), options.policy), options);
  ASSERT_TRUE(ran) << ran.error();
  const RunResult& run = ran.value();

  // 30 Hz for 2 s: the clock moves 33 333 us a cycle, so 60 cycles end just
  // short of 2 s and the 62nd frame is the first at or past it; the loop
  // ends after it without ending another cycle.
  EXPECT_FALSE(run.finished);
  ASSERT_EQ(run.frames, 62);
  EXPECT_EQ(robot.periods_s.size(), 61U);
  for (double p : robot.periods_s)
    EXPECT_DOUBLE_EQ(p, 1.0 / 30.0);
  EXPECT_EQ(robot.greyCamera().grabs, 62U);
  ASSERT_EQ(frame_times_s.size(), 62U);
  EXPECT_DOUBLE_EQ(frame_times_s.front(), 0.0);
  EXPECT_LT(frame_times_s[60], 2.0);
  EXPECT_GE(frame_times_s.back(), 2.0);
  EXPECT_NEAR(run.sim_time_s, 2.0, 1.0 / 30.0);
  // A grey wall is no colour: nothing is learnt, and the robot moved (it
  // walks toward its first target), so the loop drove the legs.
  ASSERT_EQ(run.colors.size(), 3U);
  for (const ColorOutcome& c : run.colors)
    EXPECT_FALSE(c.valid) << c.name;
  EXPECT_GT(robot.legs.walks, 0);
}

// A stop request (SIGINT/SIGTERM's flag) ends the run at the next cycle with
// the legs stopped; the watchdog is pinged once per cycle, and the loop's
// timing counts every cycle and the frames the sequence numbers skipped.
TEST(LearningRunOnAHal, StopsOnRequestAndReportsItsCycles) {
  const auto world = planning::parseWorld(testing::kSmallWorld, "small");
  ASSERT_TRUE(world) << world.error();
  FakeRobot robot;
  robot.greyCamera().skip_after = 5;
  std::atomic<bool> stop{false};
  int pings = 0;
  RunOptions options;
  options.stop = &stop;
  options.watchdog = [&] {
    if (++pings == 20) stop = true;
  };
  const auto ran =
      runLearning(robot, planning::toWorldModel(world.value()), planning::startPose(world.value()),
                  learningParams(world.value(), options.policy), options);
  ASSERT_TRUE(ran) << ran.error();
  const RunResult& run = ran.value();
  EXPECT_TRUE(run.interrupted);
  EXPECT_FALSE(run.finished);
  EXPECT_EQ(run.frames, 20);
  EXPECT_EQ(pings, 20);
  // Stopped after the 20th cycle's work and before any further frame.
  EXPECT_EQ(robot.greyCamera().grabs, 20U);
  EXPECT_GE(robot.legs.stops, 1);
  EXPECT_EQ(run.timing.cycles, 20);
  EXPECT_EQ(run.timing.frames_dropped, 3);
  EXPECT_DOUBLE_EQ(run.timing.period_ms, 1000.0 / 30.0);
  EXPECT_LE(run.timing.work_p50_ms, run.timing.work_p99_ms);
  EXPECT_LE(run.timing.work_p99_ms, run.timing.work_max_ms);
  EXPECT_GT(run.timing.work_max_ms, 0.0);
  EXPECT_GT(run.peak_rss_kib, 0);
}

// A request already set before the run: not one frame is taken.
TEST(LearningRunOnAHal, AStopRequestedBeforeTheRunTakesNoFrame) {
  const auto world = planning::parseWorld(testing::kSmallWorld, "small");
  ASSERT_TRUE(world) << world.error();
  FakeRobot robot;
  std::atomic<bool> stop{true};
  RunOptions options;
  options.stop = &stop;
  const auto ran =
      runLearning(robot, planning::toWorldModel(world.value()), planning::startPose(world.value()),
                  learningParams(world.value(), options.policy), options);
  ASSERT_TRUE(ran) << ran.error();
  EXPECT_TRUE(ran.value().interrupted);
  EXPECT_EQ(ran.value().frames, 0);
  EXPECT_EQ(robot.greyCamera().grabs, 0U);
  EXPECT_GE(robot.legs.stops, 1);
}

// Colour learning needs a camera: a robot without one is told so, not run.
TEST(LearningRunOnAHal, ARobotWithoutACameraIsAnError) {
  class Blind final : public hal::RobotHal {
   public:
    hal::Locomotion& locomotion() override { return legs_; }
    const hal::Clock& clock() const override { return clock_; }
    void endCycle(double) override {}

   private:
    StillLegs legs_;
    hal::ManualClock clock_;
  } robot;
  const auto world = planning::parseWorld(testing::kSmallWorld, "small");
  ASSERT_TRUE(world) << world.error();
  const auto ran =
      runLearning(robot, planning::toWorldModel(world.value()), planning::startPose(world.value()),
                  learningParams(world.value(), learning::ModelPolicy::kGaussHist), {});
  ASSERT_FALSE(ran);
  EXPECT_NE(ran.error().find("no camera"), std::string::npos) << ran.error();
}

}  // namespace
}  // namespace autochroma::app
