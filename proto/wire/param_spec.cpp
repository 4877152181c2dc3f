#include "wire/param_spec.hpp"

#include <bit>
#include <cmath>
#include <cstdio>

#include "wire/mav_constants.hpp"

namespace autochroma::wire {

base::Status validateParamSpec(const ParamSpec& spec) {
  if (spec.name.empty() || spec.name.size() > kMaxParamNameLen) {
    return base::Error{"parameter '" + spec.name + "': name must be 1-16 characters"};
  }
  if (!(spec.min <= spec.max)) return base::Error{"parameter '" + spec.name + "': empty range"};
  if (spec.default_value < spec.min || spec.default_value > spec.max)
    return base::Error{"parameter '" + spec.name + "': default outside its range"};
  return base::Ok{};
}

std::string formatParamValue(ParamType type, double value) {
  char text[40];
  if (type == ParamType::kInt32) {
    std::snprintf(text, sizeof text, "%lld", static_cast<long long>(std::llround(value)));
  } else {
    // 9 significant digits: a float (the wire type) survives the round trip.
    std::snprintf(text, sizeof text, "%.9g", value);
  }
  return text;
}

float encodeParamValue(ParamType type, double value) {
  if (type == ParamType::kInt32)
    return std::bit_cast<float>(static_cast<int32_t>(std::llround(value)));
  return static_cast<float>(value);
}

double decodeParamValue(ParamType type, float wire) {
  if (type == ParamType::kInt32) return static_cast<double>(std::bit_cast<int32_t>(wire));
  return static_cast<double>(wire);
}

uint8_t mavParamType(ParamType type) {
  return type == ParamType::kInt32 ? mav::kParamTypeInt32 : mav::kParamTypeReal32;
}

}  // namespace autochroma::wire
