// World files (worlds/*.textproto, proto/world.proto) and planning
// configurations (worlds/configs/*.textproto): the one header callers include.
// See docs/worlds.md.
//
// The module's parts, one idea each:
//   parse.hpp        text format -> world::World, syntax errors as file:line:column
//   world_checks.hpp the world's semantic checks, naming the field and the object
//   sim_checks.hpp   the sim section's checks (room, appearance, lamps, noise)
//   lighting_checks.hpp the lighting schedule's checks (times, targets, order)
//   wheeled_checks.hpp the wheeled robot's checks (omni camera, laser, route)
//   configs.hpp      planning configurations applied to a base world
//   conversion.hpp   what the robot is told: WorldModel, start pose, intrinsics
// The checks, and check.hpp and geometry.hpp they share, are internal
// (namespace planning::detail); callers use the three headers below.
//
// The functions keep namespace autochroma::planning, where they lived when
// this was firmware/planning/world_file.hpp, so that callers changed only
// their include path when the module moved out of planning (issue 22).
#pragma once

#include "world/configs.hpp"
#include "world/conversion.hpp"
#include "world/parse.hpp"
