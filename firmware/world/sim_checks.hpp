// Checks of the sim section, what only the simulator knows (internal to
// firmware/world): the room, appearances, lamps, camera and motion noise.
#pragma once

#include <set>
#include <string>

#include "world.pb.h"
#include "world/check.hpp"

namespace autochroma::planning::detail {

// The room first: objects and lamps are checked against it.
void checkRoom(const world::World& w, Check& check);
// Appearances (of objects among `labels`), floor, room, light levels, noise,
// lamps and the lighting schedule.
void checkSim(const world::World& w, const std::set<std::string>& labels, Check& check);

}  // namespace autochroma::planning::detail
