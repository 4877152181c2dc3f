// A RobotHal served from a recording (ReplaySource): each device call takes
// the next record, an input's value is what the recording holds, and an
// output is checked against it. `autochroma replay` runs the same firmware
// loop on it as `run` did on the robot, so a recording of a run reproduces
// the run exactly, and the first call that differs is reported.
#pragma once

#include <optional>

#include "hal/robot.hpp"
#include "log/replay_source.hpp"

namespace autochroma::hal_log {

// Which devices the recorded robot had (a recording's header says).
struct ReplayDevices {
  bool camera = true;
  bool range_sensor = false;
  bool omni_camera = false;
};

class ReplayClock final : public hal::Clock {
 public:
  explicit ReplayClock(ReplaySource& source) : source_(source) {}
  int64_t nowUs() const override { return source_.readClock(); }

 private:
  ReplaySource& source_;
};

// The last value served, without taking a record: for observers.
class PassiveReplayClock final : public hal::Clock {
 public:
  explicit PassiveReplayClock(const ReplaySource& source) : source_(source) {}
  int64_t nowUs() const override { return source_.lastClockUs(); }

 private:
  const ReplaySource& source_;
};

class ReplayCamera final : public hal::Camera {
 public:
  explicit ReplayCamera(ReplaySource& source) : source_(source) {}
  hal::CameraIntrinsics intrinsics() const override;
  std::optional<hal::Frame> grab(hal::CameraStatus* status) override;
  hal::CameraPose pose() const override;

 private:
  ReplaySource& source_;
  // After a divergence: the last values served, so the firmware sees a
  // camera that stopped delivering, not one that changed.
  mutable hal::CameraIntrinsics intrinsics_;
  mutable hal::CameraPose pose_;
};

class ReplayLocomotion final : public hal::Locomotion {
 public:
  explicit ReplayLocomotion(ReplaySource& source) : source_(source) {}
  hal::HeadLimits headLimits() const override;
  hal::HeadAngles head() const override;
  void setHead(const hal::HeadAngles& angles) override;
  void walk(const hal::WalkCommand& command) override;
  hal::Odometry readOdometry() override;
  hal::JointStatus status() const override;
  void stop() override;

 private:
  ReplaySource& source_;
  mutable hal::HeadLimits limits_;
  mutable hal::HeadAngles head_;
};

class ReplayRangeSensor final : public hal::RangeSensor {
 public:
  explicit ReplayRangeSensor(ReplaySource& source) : source_(source) {}
  bool read(hal::RangeScan& scan) override;

 private:
  ReplaySource& source_;
};

class ReplayOmniCamera final : public hal::OmniCamera {
 public:
  explicit ReplayOmniCamera(ReplaySource& source) : source_(source) {}
  hal::OmniIntrinsics intrinsics() const override;
  std::optional<hal::Frame> grab() override;

 private:
  ReplaySource& source_;
  mutable hal::OmniIntrinsics intrinsics_;
};

class ReplayRobotHal final : public hal::RobotHal {
 public:
  ReplayRobotHal(ReplaySource& source, const ReplayDevices& devices);

  hal::Locomotion& locomotion() override { return locomotion_; }
  const hal::Clock& clock() const override { return clock_; }
  hal::Camera* camera() override { return camera_ ? &*camera_ : nullptr; }
  hal::RangeSensor* rangeSensor() override { return range_ ? &*range_ : nullptr; }
  hal::OmniCamera* omniCamera() override { return omni_ ? &*omni_ : nullptr; }
  // Checked against the recording; a replay never waits.
  void endCycle(double period_s) override;

  const hal::Clock& passiveClock() const { return passive_clock_; }

 private:
  ReplaySource& source_;
  ReplayClock clock_;
  PassiveReplayClock passive_clock_;
  ReplayLocomotion locomotion_;
  std::optional<ReplayCamera> camera_;
  std::optional<ReplayRangeSensor> range_;
  std::optional<ReplayOmniCamera> omni_;
};

}  // namespace autochroma::hal_log
