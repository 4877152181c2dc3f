// World files: protobuf text format (worlds/*.textproto, proto/world.proto),
// parsed and checked. See docs/worlds.md.
//
// Errors are one line naming the file. A syntax error names file:line:column;
// a semantic error names the field and the object, e.g.
//   worlds/lab.textproto: objects[3] "ball": color "orang" is not one of colors
//   worlds/lab.textproto: sim.lights[2].intensity: must be >= 0
//   worlds/maze-normal.textproto: wheeled.laser.max_range_m: must be >= 0
#pragma once

#include <google/protobuf/message.h>

#include <string>
#include <string_view>

#include "base/expected.hpp"
#include "world.pb.h"

namespace autochroma::planning {

// Parses and validates; `source` names the text in errors.
base::Expected<world::World> parseWorld(std::string_view text, const std::string& source);
base::Expected<world::World> loadWorld(const std::string& path);

namespace detail {
// Parses text format into `out`; the first syntax error, or "".
std::string parseText(std::string_view text, const std::string& source,
                      google::protobuf::Message* out);
}  // namespace detail

}  // namespace autochroma::planning
