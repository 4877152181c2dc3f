// Planning configurations (worlds/configs/*.textproto): a base world with
// some objects moved and another start pose. See docs/worlds.md.
#pragma once

#include <string>
#include <string_view>

#include "base/expected.hpp"
#include "world.pb.h"

namespace autochroma::planning {

// A Config's own checks (name, base, placement labels present); `source`
// names the text in errors.
base::Expected<world::Config> parseConfig(std::string_view text, const std::string& source);
// `base` with the config's start and placements applied, re-validated and
// named after the config. A placement moves an object and its parts
// (Object.part_of) rigidly. Errors name `source` and the placement index.
base::Expected<world::World> applyConfig(world::World base, const world::Config& config,
                                         const std::string& source);
// Parses the config at `path`, loads its base relative to the config's
// directory and applies it.
base::Expected<world::World> loadConfig(const std::string& path);
// A world file, or a config (one with a top-level `base:`) applied to its base.
base::Expected<world::World> loadWorldOrConfig(const std::string& path);

}  // namespace autochroma::planning
