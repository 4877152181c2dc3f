// A robot for tests of the learning loop without the simulator: a camera
// that shows a grey wall (no colour is ever found), legs that go nowhere,
// and a clock only endCycle moves.
#pragma once

#include <optional>

#include "hal/clock.hpp"
#include "hal/robot.hpp"

namespace autochroma::testing {

class GreyWallCamera final : public hal::Camera {
 public:
  explicit GreyWallCamera(const hal::Clock& clock) : clock_(clock) {}
  hal::CameraIntrinsics intrinsics() const override { return {}; }
  std::optional<hal::Frame> grab(hal::CameraStatus* status) override {
    hal::Frame f(intrinsics().width_px, intrinsics().height_px);
    for (uint8_t& p : f.pixels)
      p = 128;
    f.timestamp_us = clock_.nowUs();
    f.sequence = sequence_++;
    if (status != nullptr) *status = hal::CameraStatus::kOk;
    return f;
  }
  hal::CameraPose pose() const override { return {0.2, 0.0, 0.0}; }

 private:
  const hal::Clock& clock_;
  uint32_t sequence_ = 0;
};

class GoNowhereLegs final : public hal::Locomotion {
 public:
  hal::HeadLimits headLimits() const override { return {}; }
  hal::HeadAngles head() const override { return head_; }
  void setHead(const hal::HeadAngles& a) override { head_ = a; }
  void walk(const hal::WalkCommand&) override {}
  hal::Odometry readOdometry() override { return {}; }
  hal::JointStatus status() const override { return hal::JointStatus::kOk; }
  void stop() override {}

 private:
  hal::HeadAngles head_;
};

class GreyRobot final : public hal::RobotHal {
 public:
  hal::Camera* camera() override { return &camera_; }
  hal::Locomotion& locomotion() override { return legs_; }
  const hal::Clock& clock() const override { return clock_; }
  void endCycle(double period_s) override {
    clock_.advanceUs(static_cast<int64_t>(period_s * 1e6));
  }

 private:
  hal::ManualClock clock_;
  GreyWallCamera camera_{clock_};
  GoNowhereLegs legs_;
};

}  // namespace autochroma::testing
