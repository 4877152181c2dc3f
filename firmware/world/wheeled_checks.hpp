// Checks of the wheeled robot (seed 001; internal to firmware/world): its body,
// omnidirectional camera, laser, motion and the operator's route.
#pragma once

#include "world.pb.h"
#include "world/check.hpp"

namespace autochroma::planning::detail {

// Nothing to check without a `wheeled` section.
void checkWheeled(const world::World& w, Check& check);

}  // namespace autochroma::planning::detail
