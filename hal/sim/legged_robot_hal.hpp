// The simulated legged robot as a hal::RobotHal: the world's scene, the
// ray-cast renderer, the ERS-7-like legs and head, and the camera, on a
// manual clock that each control cycle moves on by its period.
//
// What only the simulator knows (the true pose, the last frame's ground
// truth) is here for the observers the simulator side attaches: traces and
// scoring. The firmware sees the RobotHal part alone. The world's lighting
// schedule relights every frame at the clock's time (lighting_schedule.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <utility>

#include "base/expected.hpp"
#include "hal/robot.hpp"
#include "sim/lighting_schedule.hpp"
#include "sim/renderer.hpp"
#include "sim/scene.hpp"
#include "sim/sim_robot.hpp"
#include "world.pb.h"

namespace autochroma::sim {

// Where and what the robot is, as the world file says: the caller reads
// these from the world (the world module's conversions), so hal/sim does not
// depend on it.
struct LeggedRobotSetup {
  hal::CameraIntrinsics camera;
  hal::Pose2D start;
  double lens_height_m = 0.0;
  uint64_t seed = 1;  // the legs draw from seed * 3 + 1, the camera's noise from seed * 3 + 2
};

class LeggedRobotHal final : public hal::RobotHal {
 public:
  static base::Expected<std::unique_ptr<LeggedRobotHal>> build(const world::World& world,
                                                               const LeggedRobotSetup& setup);

  hal::Camera* camera() override { return &camera_; }
  hal::Locomotion& locomotion() override { return robot_; }
  const hal::Clock& clock() const override { return clock_; }
  void endCycle(double period_s) override;

  // The simulator's side.
  const Scene& scene() const { return scene_; }
  SimRobot& robot() { return robot_; }
  const SimRobot& robot() const { return robot_; }
  SimCamera& simCamera() { return camera_; }
  const RenderedView& lastView() const { return camera_.lastView(); }
  const LightingSchedule& lightingSchedule() const { return schedule_; }
  // A schedule in place of the world's, from the next frame on: the lab's
  // illumination experiment starts one when learning has ended, whenever
  // that was (its times are still the clock's since the run began).
  void setLightingSchedule(LightingSchedule schedule) { schedule_ = std::move(schedule); }
  // The factors the last frame was rendered under (all 1 before the first).
  const LightingState& lighting() const { return renderer_.lighting(); }

 private:
  LeggedRobotHal(Scene scene, const world::World& world, const LeggedRobotSetup& setup);

  Scene scene_;  // the robot walks into its solids; declared before what uses it
  Renderer renderer_;
  hal::ManualClock clock_;
  LightingSchedule schedule_;
  SimRobot robot_;
  SimCamera camera_;
};

}  // namespace autochroma::sim
