// A free-space run on the simulated wheeled robot in a maze world: the
// world's sim HAL, the operator that drives its route (watching the true
// pose, as a person would), the renderer's ground truth for the labels, and
// the firmware's loop (freespace_run.hpp) on them.
#pragma once

#include "app/freespace_run.hpp"
#include "base/expected.hpp"
#include "world.pb.h"

namespace autochroma::app {

// A world with no `wheeled` section or an empty route is an error.
base::Expected<FreeSpaceRun> runFreeSpace(const world::World& world,
                                          const FreeSpaceRunOptions& options);

}  // namespace autochroma::app
