// A tunable as both ends know it: name, unit, type, range, default and what it
// is for. The firmware binds each spec to the field it sets
// (telemetry::ParamTable); the ground station range-checks a set with it
// before sending, since PARAM_VALUE carries no bounds.
//
// Names are MAVLink param_ids: at most 16 characters. Values are doubles here;
// kInt32 parameters hold whole numbers only.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

#include "base/expected.hpp"

namespace autochroma::wire {

inline constexpr size_t kMaxParamNameLen = 16;  // MAVLink param_id

enum class ParamType : uint8_t { kReal32, kInt32 };

struct ParamSpec {
  std::string name;
  std::string unit;
  ParamType type = ParamType::kReal32;
  double min = 0.0;
  double max = 0.0;
  double default_value = 0.0;
  std::string description;
};

// Fails for a name that is empty or too long, an empty range or a default
// outside it; the error names the parameter.
base::Status validateParamSpec(const ParamSpec& spec);

// "1.5" or "12": how the parameter file and the messages print a value.
std::string formatParamValue(ParamType type, double value);

// The value in PARAM_VALUE / PARAM_SET's float field. REAL32 travels as the
// float itself; INT32 travels bytewise (the int32's four bytes copied into the
// float: MAV_PROTOCOL_CAPABILITY_PARAM_ENCODE_BYTEWISE, as PX4 and
// QGroundControl do), so every int32 is exact.
float encodeParamValue(ParamType type, double value);
double decodeParamValue(ParamType type, float wire);
// MAV_PARAM_TYPE.
uint8_t mavParamType(ParamType type);

}  // namespace autochroma::wire
