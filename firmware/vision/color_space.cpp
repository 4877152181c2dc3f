#include "vision/color_space.hpp"

#include <algorithm>
#include <cmath>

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
  const double r = rgb[0];
  const double g = rgb[1];
  const double b = rgb[2];
  const double y = 0.299 * r + 0.587 * g + 0.114 * b;
  const double cb = 128.0 - 0.168736 * r - 0.331264 * g + 0.5 * b;
  const double cr = 128.0 + 0.5 * r - 0.418688 * g - 0.081312 * b;
  return Color3{{clampRound(y), clampRound(cb), clampRound(cr)}};
}

Color3 ycbcrToRgb(Color3 ycbcr) {
  const double y = ycbcr[0];
  const double cb = ycbcr[1] - 128.0;
  const double cr = ycbcr[2] - 128.0;
  const double r = y + 1.402 * cr;
  const double g = y - 0.344136 * cb - 0.714136 * cr;
  const double b = y + 1.772 * cb;
  return Color3{{clampRound(r), clampRound(g), clampRound(b)}};
}

Color3 rgbToNormalizedRgb(Color3 rgb) {
  const int sum = rgb[0] + rgb[1] + rgb[2];
  if (sum == 0) return Color3{{85, 85, 85}};
  const double scale = 255.0 / sum;
  return Color3{{clampRound(rgb[0] * scale), clampRound(rgb[1] * scale),
                 clampRound(rgb[2] * scale)}};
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
