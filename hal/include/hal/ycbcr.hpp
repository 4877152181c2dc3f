// The camera's colour encoding: BT.601 full range (JFIF), as hal::Frame carries.
// Unrounded, so callers choose where to add noise, round and clamp.
#pragma once

#include <array>

namespace autochroma::hal {

constexpr std::array<double, 3> rgbToYcbcrExact(double r, double g, double b) {
  return {0.299 * r + 0.587 * g + 0.114 * b,  //
          128.0 - 0.168736 * r - 0.331264 * g + 0.5 * b,
          128.0 + 0.5 * r - 0.418688 * g - 0.081312 * b};
}

constexpr std::array<double, 3> ycbcrToRgbExact(double y, double cb, double cr) {
  return {y + 1.402 * (cr - 128.0),  //
          y - 0.344136 * (cb - 128.0) - 0.714136 * (cr - 128.0), y + 1.772 * (cb - 128.0)};
}

}  // namespace autochroma::hal
