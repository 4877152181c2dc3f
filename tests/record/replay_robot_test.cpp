// The recording and replaying robots (hal/log) on a scripted robot and a
// scripted "firmware": what is recorded replays with no divergence and the
// same inputs; a different output, a different call, or a call past the
// recording's end is a divergence naming the record, the chunk's byte and
// the cycle; and after one, the devices answer quietly with the clock at the
// stop time so a loop ends at its next time check.
#include "log/replay_robot.hpp"

#include <gtest/gtest.h>

#include "log/recording_robot.hpp"
#include "log_samples.hpp"

namespace autochroma::hal_log {
namespace {

using testing::tempPath;

// A robot whose inputs change every call, so that serving the wrong one shows.
class ScriptedRobot final : public hal::RobotHal {
 public:
  class Cam final : public hal::Camera {
   public:
    explicit Cam(ScriptedRobot& r) : r_(r) {}
    hal::CameraIntrinsics intrinsics() const override {
      hal::CameraIntrinsics c;
      c.width_px = 6;
      c.height_px = 4;
      return c;
    }
    std::optional<hal::Frame> grab(hal::CameraStatus* status) override {
      if (status != nullptr) *status = hal::CameraStatus::kOk;
      hal::Frame f(6, 4);
      for (size_t i = 0; i < f.pixels.size(); ++i)
        f.pixels[i] = static_cast<uint8_t>(i + r_.clock_.nowUs());
      f.timestamp_us = r_.clock_.nowUs();
      f.sequence = seq_++;
      return f;
    }
    hal::CameraPose pose() const override { return {0.2, 0.01 * seq_, 0.0}; }

   private:
    ScriptedRobot& r_;
    uint32_t seq_ = 0;
  };
  class Legs final : public hal::Locomotion {
   public:
    hal::HeadLimits headLimits() const override { return {}; }
    hal::HeadAngles head() const override { return head_; }
    void setHead(const hal::HeadAngles& a) override { head_ = a; }
    void walk(const hal::WalkCommand& c) override { speed_ = c.vx_mps; }
    hal::Odometry readOdometry() override { return {speed_ / 30 + 0.001 * ++reads_, 0.0, 0.0}; }
    hal::JointStatus status() const override { return hal::JointStatus::kOk; }
    void stop() override { speed_ = 0; }

   private:
    hal::HeadAngles head_;
    double speed_ = 0;
    int reads_ = 0;
  };
  class Laser final : public hal::RangeSensor {
   public:
    bool read(hal::RangeScan& scan) override {
      scan.ranges_m.assign(5, 1.5f + 0.1f * static_cast<float>(n_));
      scan.increment_rad = 0.1;
      scan.max_range_m = 8;
      return ++n_ % 2 == 0;
    }

   private:
    int n_ = 0;
  };

  hal::Locomotion& locomotion() override { return legs_; }
  const hal::Clock& clock() const override { return clock_; }
  hal::Camera* camera() override { return &cam_; }
  hal::RangeSensor* rangeSensor() override { return &laser_; }
  void endCycle(double period_s) override { clock_.advanceSeconds(period_s); }

 private:
  hal::ManualClock clock_{1000};
  Cam cam_{*this};
  Legs legs_;
  Laser laser_;
};

// What a "firmware" saw, to compare the run with its replay.
struct Seen {
  std::vector<int64_t> clock;
  std::vector<double> odometry;
  std::vector<uint32_t> sequences;
  std::vector<std::vector<uint8_t>> pixels;
  std::vector<bool> scans;
  bool operator==(const Seen&) const = default;
};

// Control cycles first..first + cycles - 1; on cycle `odd_cycle` it walks at
// `odd_speed`.
Seen firmware(hal::RobotHal& robot, int cycles, int odd_cycle = -1, double odd_speed = 0.0,
              int first = 0) {
  Seen seen;
  hal::RangeScan scan;
  for (int c = first; c < first + cycles; ++c) {
    seen.clock.push_back(robot.clock().nowUs());
    hal::CameraStatus status{};
    if (auto f = robot.camera()->grab(&status)) {
      seen.sequences.push_back(f->sequence);
      seen.pixels.push_back(f->pixels);
    }
    (void)robot.camera()->intrinsics();
    (void)robot.camera()->pose();
    seen.odometry.push_back(robot.locomotion().readOdometry().dx_m);
    (void)robot.locomotion().status();
    seen.scans.push_back(robot.rangeSensor()->read(scan));
    robot.locomotion().setHead({0.1 * c, -0.1});
    robot.locomotion().walk({c == odd_cycle ? odd_speed : 0.2, 0.0, 0.1});
    if (c % 3 == 2) robot.locomotion().stop();
    robot.endCycle(1.0 / 30);
  }
  return seen;
}

std::string recordScript(const std::string& name, int cycles, Seen* seen) {
  const std::string path = tempPath(name);
  auto writer = LogWriter::open(path).value();
  ScriptedRobot inner;
  RecordingRobotHal robot(inner, *writer);
  *seen = firmware(robot, cycles);
  EXPECT_EQ(robot.cycles(), static_cast<uint64_t>(cycles));
  EXPECT_EQ(robot.frames(), static_cast<uint64_t>(cycles));
  EXPECT_TRUE(writer->close().ok());
  // One chunk a cycle.
  EXPECT_EQ(writer->chunks(), static_cast<uint64_t>(cycles));
  return path;
}

ReplaySource sourceFor(const std::string& path) {
  return ReplaySource(LogReader::open(path).value(), UINT64_MAX);
}

TEST(ReplayRobot, ServesEveryInputAsRecordedAndAcceptsTheSameOutputs) {
  Seen recorded;
  const std::string path = recordScript("script.log", 12, &recorded);
  ReplaySource source = sourceFor(path);
  ReplayRobotHal robot(source, {true, true, false});
  const Seen replayed = firmware(robot, 12);
  EXPECT_FALSE(source.diverged()) << source.divergence();
  EXPECT_EQ(replayed, recorded);
  EXPECT_EQ(source.cycles(), 12U);
  EXPECT_EQ(source.peek(), nullptr) << "nothing left over";
  EXPECT_EQ(robot.omniCamera(), nullptr);
}

TEST(ReplayRobot, ADifferentOutputIsADivergenceNamingTheRecordAndCycle) {
  Seen recorded;
  const std::string path = recordScript("script_walk.log", 12, &recorded);
  ReplaySource source = sourceFor(path);
  ReplayRobotHal robot(source, {true, true, false});
  (void)firmware(robot, 12, 5, 0.25);
  ASSERT_TRUE(source.diverged());
  // 10 records a cycle, 11 with a stop (cycle 2): cycle 5 begins at record
  // 51 and its walk is its 9th; it was called at 1000 us + 5 periods.
  const std::string& d = source.divergence();
  EXPECT_NE(d.find("record 59 (chunk at byte "), std::string::npos) << d;
  EXPECT_NE(d.find(", cycle 5, t 0.167665 s): the firmware gave walk(vx 0.25, vy 0, omega 0.1), "
                   "where the recording has walk(vx 0.2, vy 0, omega 0.1)"),
            std::string::npos)
      << d;
  // After it the loop is asked to stop, the clock stays where it was, and
  // nothing more is taken.
  EXPECT_TRUE(source.stopFlag()->load());
  const uint64_t taken = source.taken();
  EXPECT_EQ(robot.clock().nowUs(), recorded.clock[5]);
  EXPECT_EQ(robot.camera()->grab(nullptr), std::nullopt);
  EXPECT_EQ(source.taken(), taken);
}

TEST(ReplayRobot, ADifferentCallIsADivergence) {
  Seen recorded;
  const std::string path = recordScript("script_call.log", 3, &recorded);
  ReplaySource source = sourceFor(path);
  ReplayRobotHal robot(source, {true, true, false});
  (void)robot.clock().nowUs();
  (void)robot.locomotion().readOdometry();  // the recording grabbed a frame here
  ASSERT_TRUE(source.diverged());
  EXPECT_NE(source.divergence().find("record 1 (chunk at byte 16, cycle 0, t 0.001000 s): the "
                                     "firmware read odometry, where the recording has camera "
                                     "grab(status 0, frame 0 6x4 at 1000 us)"),
            std::string::npos)
      << source.divergence();
}

TEST(ReplayRobot, ACallPastTheRecordingsEndIsADivergence) {
  Seen recorded;
  const std::string path = recordScript("script_short.log", 2, &recorded);
  ReplaySource source = sourceFor(path);
  ReplayRobotHal robot(source, {true, true, false});
  (void)firmware(robot, 3);
  ASSERT_TRUE(source.diverged());
  // Two cycles of 10 records; the time is the last clock read's.
  EXPECT_NE(source.divergence().find("record 20 (chunk at byte 473, cycle 2, t 0.034333 s): the "
                                     "firmware read the clock, but "
                                     "the recording of this run ends here"),
            std::string::npos)
      << source.divergence();
}

TEST(ReplayRobot, ACutRecordingStopsTheLoopAtTheEndOfItsLastWholeCycle) {
  Seen recorded;
  const std::string path = recordScript("script_cut.log", 4, &recorded);
  // Served to the end of cycle 2 (records 0..30), as if cut inside cycle 3.
  ReplaySource source(LogReader::open(path).value(), 31);
  source.endLikeAStop();
  ReplayRobotHal robot(source, {true, true, false});
  (void)firmware(robot, 2);
  EXPECT_FALSE(source.stopFlag()->load()) << "cycle 2 is still to come";
  (void)firmware(robot, 1, -1, 0.0, 2);
  EXPECT_TRUE(source.stopFlag()->load());
  EXPECT_FALSE(source.diverged()) << source.divergence();
  // What a stop does past the end is not checked: motion stopped, the clock read.
  robot.locomotion().stop();
  EXPECT_EQ(robot.clock().nowUs(), recorded.clock[2]);
  EXPECT_FALSE(source.diverged()) << source.divergence();
  // An input is: there is none to serve.
  (void)robot.locomotion().readOdometry();
  EXPECT_TRUE(source.diverged());
}

TEST(ReplayRobot, AStopRequestIsRecordedAsACycleEndsAndStopsTheReplayThere) {
  const std::string path = tempPath("script_stop.log");
  std::atomic<bool> signal{false};
  Seen before;
  {
    auto writer = LogWriter::open(path).value();
    ScriptedRobot inner;
    RecordingRobotHal robot(inner, *writer);
    const std::atomic<bool>* stop = robot.mirrorStop(&signal);
    before = firmware(robot, 3);
    signal = true;  // a SIGTERM during cycle 3
    EXPECT_FALSE(stop->load()) << "seen only as the cycle ends";
    (void)firmware(robot, 1, -1, 0.0, 3);
    EXPECT_TRUE(stop->load());
    robot.locomotion().stop();  // what the loop does when it sees it
    ASSERT_TRUE(writer->close().ok());
  }
  ReplaySource source = sourceFor(path);
  ReplayRobotHal robot(source, {true, true, false});
  (void)firmware(robot, 3);
  EXPECT_FALSE(source.stopFlag()->load());
  (void)firmware(robot, 1, -1, 0.0, 3);
  EXPECT_TRUE(source.stopFlag()->load());
  EXPECT_TRUE(source.stopRequested());
  robot.locomotion().stop();
  EXPECT_FALSE(source.diverged()) << source.divergence();
  EXPECT_EQ(source.peek(), nullptr);
}

}  // namespace
}  // namespace autochroma::hal_log
