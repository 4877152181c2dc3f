#include "freespace/classifier/feature_space.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

namespace autochroma::freespace {

base::Expected<FeatureSpace> parseFeatureSpace(std::string_view text) {
  if (text == "rgb") return FeatureSpace::kRgb;
  if (text == "nrgb") return FeatureSpace::kNormalizedRgb;
  if (text == "hs") return FeatureSpace::kHueSaturation;
  return base::Error{"color space: '" + std::string(text) + "' is not one of rgb, nrgb, hs"};
}

std::string_view name(FeatureSpace space) {
  switch (space) {
    case FeatureSpace::kRgb:
      return "rgb";
    case FeatureSpace::kNormalizedRgb:
      return "nrgb";
    case FeatureSpace::kHueSaturation:
      return "hs";
  }
  return "unknown";
}

std::array<double, 3> normalizedRgb(Rgb rgb) {
  const int sum = rgb.r + rgb.g + rgb.b;
  if (sum == 0) return {85.0, 85.0, 85.0};
  const double scale = 255.0 / sum;
  return {rgb.r * scale, rgb.g * scale, rgb.b * scale};
}

HueSaturation hueSaturation(Rgb rgb) {
  const int r = rgb.r;
  const int g = rgb.g;
  const int b = rgb.b;
  const int max = std::max({r, g, b});
  const int min = std::min({r, g, b});
  const int chroma = max - min;
  if (chroma == 0) return {0.0, 0.0};  // greys (and black): hue undefined
  // The hexagonal HSV hue: which channel is largest picks a sixth of the turn.
  double sixths = 0.0;
  if (max == r) {
    sixths = static_cast<double>(g - b) / chroma;  // in [-1, 1]
    if (sixths < 0.0) sixths += 6.0;
  } else if (max == g) {
    sixths = 2.0 + static_cast<double>(b - r) / chroma;
  } else {
    sixths = 4.0 + static_cast<double>(r - g) / chroma;
  }
  double hue = sixths / 6.0;
  if (hue >= 1.0) hue -= 1.0;  // keep [0, 1): 6.0 / 6 is red again
  return {hue, static_cast<double>(chroma) / max};
}

int histogramDims(FeatureSpace space) {
  return space == FeatureSpace::kHueSaturation ? 2 : 3;
}

int gmmDims(FeatureSpace space) {
  return space == FeatureSpace::kRgb ? 3 : 2;
}

Feature histogramFeature(FeatureSpace space, Rgb rgb) {
  switch (space) {
    case FeatureSpace::kRgb:
      return {rgb.r / 255.0, rgb.g / 255.0, rgb.b / 255.0};
    case FeatureSpace::kNormalizedRgb: {
      const auto n = normalizedRgb(rgb);
      return {n[0] / 255.0, n[1] / 255.0, n[2] / 255.0};
    }
    case FeatureSpace::kHueSaturation: {
      const HueSaturation hs = hueSaturation(rgb);
      return {hs.hue, hs.saturation, 0.0};
    }
  }
  return {};
}

Feature gmmFeature(FeatureSpace space, Rgb rgb) {
  switch (space) {
    case FeatureSpace::kRgb:
      return {rgb.r / 255.0, rgb.g / 255.0, rgb.b / 255.0};
    case FeatureSpace::kNormalizedRgb: {
      const auto n = normalizedRgb(rgb);
      return {n[0] / 255.0, n[1] / 255.0, 0.0};
    }
    case FeatureSpace::kHueSaturation: {
      const HueSaturation hs = hueSaturation(rgb);
      const double angle = 2.0 * std::numbers::pi * hs.hue;
      return {0.5 + 0.5 * hs.saturation * std::cos(angle),
              0.5 + 0.5 * hs.saturation * std::sin(angle), 0.0};
    }
  }
  return {};
}

}  // namespace autochroma::freespace
