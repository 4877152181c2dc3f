// The simulated robot: legs and head joints (hal::Locomotion) and the camera
// (hal::Camera) of an ERS-7-like legged robot in a rendered world.
//
// The legs are what makes dead reckoning hard. Each step loses a random share
// of the commanded motion to slippage (mean `slippage`), the odometry the legs
// report carries its own noise, and walking into an object stalls the body
// while the legs keep reporting motion. The head bobs with the gait and jerks
// while walking, so the camera is never quite where the joints say. None of
// this is visible to the robot except through its sensors.
//
// Deterministic: one seeded generator drives the motion, one the sensor noise.
#pragma once

#include <cstdint>
#include <optional>

#include "base/random.hpp"
#include "hal/camera.hpp"
#include "hal/clock.hpp"
#include "hal/joints.hpp"
#include "sim/lighting_schedule.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"
#include "world.pb.h"

namespace autochroma::sim {

struct SimRobotParams {
  double slippage = 0.05;          // mean fraction of commanded motion lost
  double odometry_noise = 0.05;    // sigma of the reported motion, per unit moved
  double head_jitter_rad = 0.017;  // sigma of the head's jerk per frame while walking
  double gait_hz = 2.0;            // the head bobs at the step frequency
  double bob_rad = 0.02;           // amplitude of the bob in tilt
  double max_speed_mps = 0.3;      // the legs saturate here
  double max_turn_radps = 1.5;
  double head_rate_radps = 3.0;  // how fast the head joints move
  double body_radius_m = 0.12;   // for collisions with solids and walls
};

// The motion parameters a world file's sim section sets.
SimRobotParams simRobotParams(const world::World& world);

class SimRobot final : public hal::Locomotion {
 public:
  SimRobot(const Scene& scene, const SimRobotParams& params, const hal::Pose2D& start,
           double lens_height_m, uint64_t seed);

  // hal::Locomotion.
  hal::HeadLimits headLimits() const override { return {}; }
  hal::HeadAngles head() const override { return head_; }
  void setHead(const hal::HeadAngles& angles) override { head_target_ = angles; }
  void walk(const hal::WalkCommand& command) override { command_ = command; }
  hal::Odometry readOdometry() override;
  hal::JointStatus status() const override { return status_; }
  std::string faultReason() const override {
    return status_ == hal::JointStatus::kFault ? "sim: joints set to fault (injected)" : "";
  }
  void stop() override { command_ = {}; }

  // Moves the world on by dt: the body, the head, the odometry.
  void advance(double dt_s);
  // Puts the robot somewhere else without telling it (kidnapping, test points).
  void teleport(const hal::Pose2D& pose);
  void setStatus(hal::JointStatus status) { status_ = status; }

  const hal::Pose2D& truePose() const { return pose_; }
  // Where the lens really is, bob and jerk included.
  ViewPose lens() const;
  // What the head joints report.
  hal::CameraPose cameraPose() const { return {lens_height_m_, head_.pan_rad, head_.tilt_rad}; }
  bool stalled() const { return stalled_; }

 private:
  // How deep the body's disc at (x, y) is in the room's walls or a solid (0 if
  // clear), and the unit normal pointing out of the deepest contact.
  struct Contact {
    double depth = 0.0;
    double nx = 0.0;
    double ny = 0.0;
  };
  Contact contact(double x, double y) const;

  const Scene& scene_;
  SimRobotParams params_;
  double lens_height_m_;
  base::Random rng_;
  hal::Pose2D pose_;
  hal::WalkCommand command_;
  hal::HeadAngles head_;
  hal::HeadAngles head_target_;
  hal::Odometry odometry_;  // accumulated since the last read
  hal::JointStatus status_ = hal::JointStatus::kOk;
  double gait_phase_ = 0.0;
  double jerk_pan_ = 0.0;
  double jerk_tilt_ = 0.0;
  bool stalled_ = false;
};

// The camera over the renderer. With a lighting schedule, each frame is
// rendered under the light in force at the clock's time.
class SimCamera final : public hal::Camera {
 public:
  SimCamera(Renderer& renderer, const SimRobot& robot, const hal::Clock& clock, uint64_t seed,
            const LightingSchedule* schedule = nullptr);

  hal::CameraIntrinsics intrinsics() const override { return renderer_.camera(); }
  std::optional<hal::Frame> grab(hal::CameraStatus* status = nullptr) override;
  hal::CameraPose pose() const override { return robot_.cameraPose(); }

  // The ground truth of the last frame grabbed.
  const RenderedView& lastView() const { return view_; }
  // Frames from now on fail with `status` (kOk restores them): fault injection.
  void setFailure(hal::CameraStatus status) { failure_ = status; }

 private:
  Renderer& renderer_;
  const SimRobot& robot_;
  const hal::Clock& clock_;
  base::Random noise_;
  const LightingSchedule* schedule_;
  RenderedView view_;
  // The lens at the last frame, for the motion blur of the next.
  ViewPose last_lens_;
  int64_t last_us_ = 0;
  bool has_last_ = false;
  uint32_t sequence_ = 0;
  hal::CameraStatus failure_ = hal::CameraStatus::kOk;
};

}  // namespace autochroma::sim
