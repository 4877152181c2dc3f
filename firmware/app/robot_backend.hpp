// `autochroma run --robot FILE` on a real robot: the backend that builds the
// robot's HAL from its description (hal/linux/linux_robot.hpp). No ground
// truth exists on a real robot, so its verdict is the firmware's own report:
// the run, the loop's budget, and what the camera accepted and how it fared.
// Linked into every firmware build, with or without the simulator.
#pragma once

#include "app/run_backend.hpp"

namespace autochroma::app {

RunBackend& robotRunBackend();

}  // namespace autochroma::app
