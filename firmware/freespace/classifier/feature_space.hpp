// The colour features the free-space classifiers learn on (seed 001, section
// 2.2.3 and eq. 8), all computed from the RGB byte triple of a bird-eye pixel.
//
// Every feature is scaled to [0, 1] per dimension, so bin edges, covariance
// floors and the GMM's probability grid (gmm_classifier.hpp) mean the same in
// every space.
//
// | space | histogram features (dims)      | GMM features (dims)                    |
// |-------|--------------------------------|----------------------------------------|
// | rgb   | r, g, b / 255 (3)              | the same (3)                           |
// | nrgb  | eq. 8 r, g, b / 255 (3)        | eq. 8 r, g / 255 (2)                   |
// | hs    | hue, saturation (2)            | the hue-saturation disc x, y (2)       |
//
// nrgb: the paper keeps three histogram dimensions ("the histogram method keeps
// three dimensions but effectively uses only part of its bins": the
// normalised colours lie on the plane r + g + b = 255) and trains the mixture on
// two of the three channels, since b_norm = 255 - r_norm - g_norm carries no
// information and would make every covariance singular.
//
// Hue is circular. The histogram bins hue in [0, 1) turns directly: bins
// partition the circle, so the seam at red (hue 0) separates nothing that
// belongs together. A Gaussian on a linear hue axis would cut every reddish
// cluster in two at the seam, and hue is meaningless noise for greys, where
// saturation is 0. So the GMM sees hue and saturation as a point of the HSV
// colour disc (saturation the radius, hue the angle), x = (1 + s cos 2πh) / 2,
// y = (1 + s sin 2πh) / 2: continuous across the seam, and all greys at the
// centre whatever their hue.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

#include "base/expected.hpp"

namespace autochroma::freespace {

// An 8-bit RGB pixel (the camera's YCbCr through hal/ycbcr.hpp, rounded).
struct Rgb {
  uint8_t r = 0;
  uint8_t g = 0;
  uint8_t b = 0;
  friend constexpr bool operator==(const Rgb&, const Rgb&) = default;
};

// The space a classifier learns in: which features of an RGB pixel, scaled to
// [0, 1]. Not vision::ColorSpace, which says how a pixel's three bytes are
// encoded (YCbCr, RGB, rounded normalised RGB): hue-saturation is no pixel
// encoding, YCbCr is no feature space here, the nrgb features are unrounded
// and the GMM's have two dimensions; and both reach files with their own
// numbers (the colour map file's space byte; models.FreeSpaceModel.Space).
enum class FeatureSpace : uint8_t {
  kRgb = 0,
  kNormalizedRgb = 1,  // eq. 8
  kHueSaturation = 2,  // HSV hue and saturation
};

// "rgb", "nrgb" or "hs"; anything else is an error naming the value.
base::Expected<FeatureSpace> parseFeatureSpace(std::string_view text);
// The inverse of parseFeatureSpace.
std::string_view name(FeatureSpace space);

// Eq. 8: {r, g, b} * 255 / (r + g + b), unrounded, each in [0, 255]. The
// equation is undefined for black. Black has no chromaticity; it is the limit
// of the greys, which all map to the achromatic point, so black maps there too:
// {85, 85, 85} (= 255 / 3 each).
std::array<double, 3> normalizedRgb(Rgb rgb);

// HSV hue as a fraction of a turn in [0, 1) (0 red, 1/3 green, 2/3 blue) and
// saturation (max - min) / max in [0, 1]. Greys, including black, have
// saturation 0 and, by convention, hue 0.
struct HueSaturation {
  double hue = 0.0;
  double saturation = 0.0;
};
HueSaturation hueSaturation(Rgb rgb);

// Up to three features in [0, 1]; only the first histogramDims / gmmDims are used.
using Feature = std::array<double, 3>;

int histogramDims(FeatureSpace space);
int gmmDims(FeatureSpace space);
Feature histogramFeature(FeatureSpace space, Rgb rgb);
Feature gmmFeature(FeatureSpace space, Rgb rgb);

}  // namespace autochroma::freespace
