// The simulated wheeled robot of seed 001 as a hal::RobotHal: the maze's
// scene, a P2DX-like base, the catadioptric omnidirectional camera and the
// SICK-like laser, on a manual clock that each control cycle moves on.
//
// The simulator's side (true pose, each omni frame's ground truth, the time
// the body spent blocked) is here for the observers that judge a run; the
// firmware sees the RobotHal part alone. A setup without the laser is a
// camera-only robot: the same base and camera, no range sensor. The world's lighting schedule
// relights every frame at the clock's time (lamps, ambient light and its colour).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "base/expected.hpp"
#include "hal/bump_sensor.hpp"
#include "hal/robot.hpp"
#include "sim/laser_scanner.hpp"
#include "sim/lighting_schedule.hpp"
#include "sim/omni_renderer.hpp"
#include "sim/scene.hpp"
#include "sim/wheeled_robot.hpp"
#include "world.pb.h"

namespace autochroma::sim {

struct WheeledRobotSetup {
  hal::OmniIntrinsics omni;  // the world's (the world module's omniIntrinsics)
  uint64_t seed = 1;         // the wheels, the camera's noise and the laser's draw from it
  // False: a camera-only robot, with no range sensor (rangeSensor() is nullptr).
  bool laser = true;
  // Where the robot starts instead of the world's start pose (a route elsewhere).
  std::optional<hal::Pose2D> start = std::nullopt;
};

class WheeledRobotHal final : public hal::RobotHal {
 public:
  static base::Expected<std::unique_ptr<WheeledRobotHal>> build(const world::World& world,
                                                                const WheeledRobotSetup& setup);

  hal::Locomotion& locomotion() override { return robot_; }
  const hal::Clock& clock() const override { return clock_; }
  hal::OmniCamera* omniCamera() override { return &camera_; }
  hal::RangeSensor* rangeSensor() override { return has_laser_ ? &laser_ : nullptr; }
  // The bumper ring (not part of hal::RobotHal, which has no bumpers yet).
  hal::BumpSensor& bumper() { return bumper_; }
  // Moves the body by the period, then the clock.
  void endCycle(double period_s) override;

  // The simulator's side.
  const WheeledRobot& robot() const { return robot_; }
  const Scene& scene() const { return scene_; }
  const WheeledParams& wheeledParams() const { return wheeled_; }
  const LaserParams& laserParams() const { return laser_params_; }
  const SimOmniCamera& omni() const { return camera_; }
  const LightingSchedule& lightingSchedule() const { return schedule_; }
  // Simulated seconds the body was blocked while the wheels turned.
  double stalledSeconds() const { return stalled_s_; }

 private:
  WheeledRobotHal(Scene scene, const world::World& world, const WheeledRobotSetup& setup);

  Scene scene_;
  WheeledParams wheeled_;
  LaserParams laser_params_;
  hal::ManualClock clock_;
  LightingSchedule schedule_;
  WheeledRobot robot_;
  OmniRenderer renderer_;
  SimOmniCamera camera_;
  SimLaser laser_;
  SimBumper bumper_;
  bool has_laser_ = true;
  double stalled_s_ = 0.0;
};

}  // namespace autochroma::sim
