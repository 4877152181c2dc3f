// The run's robot parameters in the state directory: the NAME=VALUE text of
// telemetry/param_file.hpp, sealed (sealed_file.hpp) with the magic
// "ACSTPARM" so that, like every file there, damage is found before use.
// The text is applied by whoever owns the parameter table (the app).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::state {

inline constexpr uint16_t kParamsFileVersion = 1;

std::vector<uint8_t> serializeParamsFile(const std::string& text);
base::Expected<std::string> parseParamsFile(std::span<const uint8_t> bytes,
                                            const std::string& source);

}  // namespace autochroma::state
