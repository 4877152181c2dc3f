#include "vision/color_space.hpp"

#include <algorithm>
#include <cmath>

#include "hal/ycbcr.hpp"

namespace autochroma::vision {
namespace {

uint8_t clampRound(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

std::string_view toString(ColorSpace space) {
  switch (space) {
    case ColorSpace::kYCbCr:
      return "ycbcr";
    case ColorSpace::kRgb:
      return "rgb";
    case ColorSpace::kNormalizedRgb:
      return "nrgb";
  }
  return "unknown";
}

Color3 rgbToYcbcr(Color3 rgb) {
  const auto v = hal::rgbToYcbcrExact(rgb[0], rgb[1], rgb[2]);
  return Color3{{clampRound(v[0]), clampRound(v[1]), clampRound(v[2])}};
}

Color3 ycbcrToRgb(Color3 ycbcr) {
  const auto v = hal::ycbcrToRgbExact(ycbcr[0], ycbcr[1], ycbcr[2]);
  return Color3{{clampRound(v[0]), clampRound(v[1]), clampRound(v[2])}};
}

Color3 rgbToNormalizedRgb(Color3 rgb) {
  const int sum = rgb[0] + rgb[1] + rgb[2];
  if (sum == 0) return Color3{{85, 85, 85}};
  const double scale = 255.0 / sum;
  return Color3{
      {clampRound(rgb[0] * scale), clampRound(rgb[1] * scale), clampRound(rgb[2] * scale)}};
}

Color3 convert(Color3 color, ColorSpace from, ColorSpace to) {
  if (from == to) return color;
  // Everything goes through RGB; normalised RGB is treated as RGB on the way in.
  const Color3 rgb = (from == ColorSpace::kYCbCr) ? ycbcrToRgb(color) : color;
  switch (to) {
    case ColorSpace::kYCbCr:
      return rgbToYcbcr(rgb);
    case ColorSpace::kRgb:
      return rgb;
    case ColorSpace::kNormalizedRgb:
      return rgbToNormalizedRgb(rgb);
  }
  return rgb;
}

}  // namespace autochroma::vision
