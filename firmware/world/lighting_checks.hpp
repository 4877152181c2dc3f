// Checks of sim.lighting_schedule (internal to firmware/world): each event's
// times and factors, its target, and that each light's events are in time
// order. Errors name the event: "sim.lighting_schedule[3].lamp: 7 is not a
// lamp (sim.lights has 4)".
#pragma once

#include "world.pb.h"
#include "world/check.hpp"

namespace autochroma::planning::detail {

// After the lamps themselves are checked (sim_checks.hpp).
void checkLightingSchedule(const world::World& w, Check& check);

}  // namespace autochroma::planning::detail
