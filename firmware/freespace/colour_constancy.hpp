// Colour constancy for the bird-eye views (seed 001, section 5: "normalisation
// based on the gray world assumption or the white patch assumption [is] able
// to remove the effect of a changing illuminance"; issue 28, item 3).
//
// Normalised RGB (eq. 8) removes a change of the light's intensity, not of its
// colour: warmer lamps move every chromaticity. Both methods here assume the
// von Kries model, a light whose colour scales each RGB channel by its own
// factor, and undo it with one gain per channel per view:
//   - gray world: the mean of the view is grey, so each channel's gain makes
//     its mean equal to the luma of the three means;
//   - white patch: the brightest surfaces are white, so each channel's gain
//     makes a high percentile (the 95th, not the single maximum, which one hot
//     or noisy pixel decides) equal to the luma of the three percentiles.
// The grey or white is made at the reference's own luma (BT.601's Y) rather
// than at a fixed level (128, 255): the camera's exposure is fixed, the
// classifiers learn brightness too in RGB, and a fixed target would brighten
// a dark view until its walls clip. Under a cast that keeps the luminance,
// as lamps of another colour temperature do, the level barely moves.
//
// What is averaged: the robot does not know which pixels are floor when it
// corrects (a camera-only robot has no laser), so it is every pixel of the
// view's valid area (the floor seen through the mirror, BirdEyeView::
// validMask), less the ones whose colour is not the surface's: saturated
// pixels (a channel at or above `saturated`, clipped, so their ratios are
// wrong) and very dark ones (r + g + b below `dark_sum`, where noise and
// rounding decide the ratios). Gains are bounded to [1/max_gain, max_gain] so
// that a view of one strongly coloured surface is not turned grey.
//
// Views are the camera's YCbCr bytes (CV_8UC3); the correction works in RGB
// (hal/ycbcr.hpp, as the classifiers see a pixel) and writes YCbCr again, so
// that the lookup tables indexed by YCbCr serve corrected views unchanged.
#pragma once

#include <array>
#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>

#include "base/expected.hpp"
#include "freespace/classifier/feature_space.hpp"
#include "models.pb.h"

namespace autochroma::freespace {

enum class ColourConstancy : uint8_t {
  kNone = 0,
  kGrayWorld = 1,
  kWhitePatch = 2,
};

// "none", "grayworld" or "whitepatch"; anything else is an error naming it.
base::Expected<ColourConstancy> parseColourConstancy(std::string_view text);
std::string_view name(ColourConstancy constancy);

struct ConstancyParams {
  int saturated = 250;  // a pixel with a channel at or above this is skipped
  int dark_sum = 30;    // a pixel with r + g + b below this is skipped
  // The 95th, not the 99th: in the maze the top 1 % is a few lamp-lit
  // patches that change from view to view and that the warmer light pushes
  // into clipping, and its gains' sd over the training views was 0.03
  // against 0.013 at the 95th (seed 1 of maze-normal-lamp-colour, a seed
  // the reported figures do not use).
  double white_percentile = 0.95;
  double max_gain = 4.0;
  int min_pixels = 64;  // fewer usable pixels: no estimate
  // Every so many rows and columns are sampled: at 2 the gains of the maze's
  // 500 x 500 views move by under 0.001, for a quarter of the cost.
  int sample_stride = 2;
};

// Per-channel factors on r, g, b.
struct ChannelGains {
  std::array<double, 3> rgb{1.0, 1.0, 1.0};
  bool identity() const { return rgb == std::array<double, 3>{1.0, 1.0, 1.0}; }
};

// The gains that `constancy` (not kNone) finds in `view` (CV_8UC3 YCbCr)
// over the pixels where `mask` (CV_8UC1 of the view's size; empty: all) is
// non-zero, every sample_stride-th row and column. An error, saying how many
// of the sampled pixels were usable, when fewer than min_pixels are; a bad
// view or mask is an error naming it.
base::Expected<ChannelGains> estimateGains(ColourConstancy constancy, const cv::Mat& view,
                                           const cv::Mat& mask, const ConstancyParams& params = {});

// `view` with every pixel's r, g, b times `gains`, into `out` (CV_8UC3
// YCbCr; may not be `view`): as RGB clamped to 0..255 reads it, within one
// level. Identity gains copy the view.
void applyGains(const cv::Mat& view, const ChannelGains& gains, cv::Mat& out);

// What the trainer and a camera-only robot do to each view: kNone returns
// `view` itself; otherwise the view corrected into `storage` and returned.
// A view with too few usable pixels (a black frame, the lights out) passes
// through uncorrected: no estimate is better than a wild one.
const cv::Mat& correctedView(ColourConstancy constancy, const cv::Mat& view, const cv::Mat& mask,
                             cv::Mat& storage);

// The command line's --space: a feature space ("rgb", "nrgb", "hs"), a
// constancy whose views are then classified in RGB ("grayworld",
// "whitepatch"), or both joined by a dash ("grayworld-nrgb").
struct SpaceChoice {
  ColourConstancy constancy = ColourConstancy::kNone;
  FeatureSpace space = FeatureSpace::kNormalizedRgb;
};
base::Expected<SpaceChoice> parseSpaceChoice(std::string_view text);
// The inverse: "nrgb", "grayworld", "whitepatch-nrgb".
std::string spaceChoiceName(const SpaceChoice& choice);

// The model file's field (models.FreeSpaceModel.constancy).
models::FreeSpaceModel::Constancy constancyMessage(ColourConstancy constancy);
// An unknown value is an error naming the field.
base::Expected<ColourConstancy> constancyOf(int message_value);

}  // namespace autochroma::freespace
