// The devices one robot has, as the firmware sees them: what a backend builds
// (hal/sim from a world and a seed; a real robot from its description) and
// the firmware's loops take. Nothing here says which backend it is, so the
// same loop runs on the simulator and on a robot.
#pragma once

#include <cstdint>

#include "hal/camera.hpp"
#include "hal/clock.hpp"
#include "hal/joints.hpp"
#include "hal/omni_camera.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::hal {

class RobotHal {
 public:
  virtual ~RobotHal() = default;

  virtual Locomotion& locomotion() = 0;
  virtual const Clock& clock() const = 0;
  // Devices not every robot has: nullptr when this one has none. The legged
  // robot of seed 000 has a camera; the wheeled one of seed 001 an
  // omnidirectional camera and a laser.
  virtual Camera* camera() { return nullptr; }
  virtual RangeSensor* rangeSensor() { return nullptr; }
  virtual OmniCamera* omniCamera() { return nullptr; }

  // Ends one control cycle of `period_s`. The simulator moves its world and
  // its clock on by the period, so a run takes as long as the computer needs;
  // a real robot waits for the wall clock. The loop calls it after the
  // cycle's work and never sleeps itself.
  virtual void endCycle(double period_s) = 0;
};

}  // namespace autochroma::hal
