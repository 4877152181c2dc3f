// Every parameter the robot's firmware serves, as data: what the ground
// station shows and range-checks, and what the firmware binds by name to the
// field each one sets (firmware/app/robot_params.cpp; a test fails when a
// spec has no binding or a binding no spec). docs/telemetry.md lists them.
//
// The defaults are the defaults of the structs they bind to (a test checks
// it), written out here because the wire may not depend on the firmware.
#pragma once

#include <span>
#include <string_view>

#include "wire/param_spec.hpp"

namespace autochroma::wire {

// In the order the robot numbers them (param_index).
std::span<const ParamSpec> robotParamSpecs();
// nullptr for a name the robot does not have.
const ParamSpec* findRobotParamSpec(std::string_view name);

}  // namespace autochroma::wire
