#include "freespace/colour_constancy.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace autochroma::freespace {
namespace {

// BT.601 full range (hal/ycbcr.hpp) in float: this runs once per pixel.
struct RgbF {
  float r, g, b;
};

inline RgbF rgbOf(const uint8_t* ycc) {
  const float y = ycc[0];
  const float cb = static_cast<float>(ycc[1]) - 128.0F;
  const float cr = static_cast<float>(ycc[2]) - 128.0F;
  const auto clamp = [](float v) { return std::clamp(v, 0.0F, 255.0F); };
  return {clamp(y + 1.402F * cr), clamp(y - 0.344136F * cb - 0.714136F * cr),
          clamp(y + 1.772F * cb)};
}

inline uint8_t byteOf(float v) {
  return static_cast<uint8_t>(std::clamp(v, 0.0F, 255.0F) + 0.5F);
}

// The reference of each channel (its mean, or its percentile) over the
// usable pixels, and how many there were.
struct Reference {
  std::array<double, 3> rgb{};
  int64_t usable = 0;
  int64_t considered = 0;
};

Reference measure(ColourConstancy constancy, const cv::Mat& view, const cv::Mat& mask,
                  const ConstancyParams& p) {
  Reference ref;
  std::array<double, 3> sum{};
  std::array<std::array<int64_t, 256>, 3> histogram{};
  const bool white = constancy == ColourConstancy::kWhitePatch;
  const auto saturated = static_cast<float>(p.saturated) - 0.5F;
  const auto dark = static_cast<float>(p.dark_sum) - 0.5F;
  const int step = std::max(1, p.sample_stride);
  for (int row = 0; row < view.rows; row += step) {
    const uint8_t* line = view.ptr<uint8_t>(row);
    const uint8_t* ok = mask.empty() ? nullptr : mask.ptr<uint8_t>(row);
    for (int col = 0; col < view.cols; col += step) {
      if (ok != nullptr && ok[col] == 0) continue;
      const uint8_t* px = line + 3 * col;
      ++ref.considered;
      const RgbF c = rgbOf(px);
      if (std::max({c.r, c.g, c.b}) >= saturated || c.r + c.g + c.b < dark) continue;
      ++ref.usable;
      if (white) {
        ++histogram[0][byteOf(c.r)];
        ++histogram[1][byteOf(c.g)];
        ++histogram[2][byteOf(c.b)];
      } else {
        sum[0] += c.r;
        sum[1] += c.g;
        sum[2] += c.b;
      }
    }
  }
  if (ref.usable == 0) return ref;
  for (size_t ch = 0; ch < 3; ++ch) {
    if (!white) {
      ref.rgb[ch] = sum[ch] / static_cast<double>(ref.usable);
      continue;
    }
    // The level below which that share of the pixels lies, interpolated
    // within its histogram bin (the bin [v - 0.5, v + 0.5) of the rounded
    // value v), so that it does not jump by whole levels.
    const double wanted = p.white_percentile * static_cast<double>(ref.usable);
    double below = 0;
    int level = 0;
    for (; level < 255; ++level) {
      const auto here = static_cast<double>(histogram[ch][static_cast<size_t>(level)]);
      if (below + here >= wanted) break;
      below += here;
    }
    const auto here = static_cast<double>(histogram[ch][static_cast<size_t>(level)]);
    ref.rgb[ch] = level - 0.5 + (here > 0 ? (wanted - below) / here : 0.5);
  }
  return ref;
}

}  // namespace

base::Expected<ColourConstancy> parseColourConstancy(std::string_view text) {
  if (text == "none") return ColourConstancy::kNone;
  if (text == "grayworld") return ColourConstancy::kGrayWorld;
  if (text == "whitepatch") return ColourConstancy::kWhitePatch;
  return base::Error{"colour constancy: '" + std::string(text) +
                     "' is not one of none, grayworld, whitepatch"};
}

std::string_view name(ColourConstancy constancy) {
  switch (constancy) {
    case ColourConstancy::kNone:
      return "none";
    case ColourConstancy::kGrayWorld:
      return "grayworld";
    case ColourConstancy::kWhitePatch:
      return "whitepatch";
  }
  return "unknown";
}

base::Expected<ChannelGains> estimateGains(ColourConstancy constancy, const cv::Mat& view,
                                           const cv::Mat& mask, const ConstancyParams& params) {
  if (view.empty() || view.type() != CV_8UC3)
    return base::Error{"colour constancy: the view is not a CV_8UC3 YCbCr image"};
  if (!mask.empty() && (mask.type() != CV_8UC1 || mask.size() != view.size()))
    return base::Error{"colour constancy: the mask is not CV_8UC1 of the view's size"};
  if (constancy == ColourConstancy::kNone) return ChannelGains{};
  const Reference ref = measure(constancy, view, mask, params);
  if (ref.usable < params.min_pixels)
    return base::Error{"colour constancy: " + std::to_string(ref.usable) + " of " +
                       std::to_string(ref.considered) +
                       " pixels are usable (neither dark nor saturated), fewer than " +
                       std::to_string(params.min_pixels)};
  // The reference's own luma (BT.601, as the camera's Y): a cast that keeps
  // the luminance keeps the level.
  const double level = 0.299 * ref.rgb[0] + 0.587 * ref.rgb[1] + 0.114 * ref.rgb[2];
  ChannelGains gains;
  for (size_t ch = 0; ch < 3; ++ch) {
    // A channel with no light at all (percentile 0) gets the largest gain.
    const double g = ref.rgb[ch] > 0 ? level / ref.rgb[ch] : params.max_gain;
    gains.rgb[ch] = std::clamp(g, 1.0 / params.max_gain, params.max_gain);
  }
  return gains;
}

void applyGains(const cv::Mat& view, const ChannelGains& gains, cv::Mat& out) {
  if (gains.identity()) {
    view.copyTo(out);
    return;
  }
  // RGB = A (Y, Cb - 128, Cr - 128) is linear, so "to RGB, scale, back" is one
  // 3 x 3 matrix on the YCbCr bytes, T diag(g) T^-1, which cv::transform runs
  // in fixed point: within one level of a per-pixel float round trip, and an
  // order of magnitude faster (colour_constancy_bench: 0.06 ms a 500 x 500
  // view). Channels the gains push past 255 stay past it in YCbCr: the
  // classifiers clamp when they read RGB (ycbcrPixelToRgb, the lookup
  // tables' cells), which is where a clamp here would have put them.
  const cv::Matx33d to_ycc(0.299, 0.587, 0.114, -0.168736, -0.331264, 0.5, 0.5, -0.418688,
                           -0.081312);
  const cv::Matx33d scale(gains.rgb[0], 0, 0, 0, gains.rgb[1], 0, 0, 0, gains.rgb[2]);
  const cv::Matx33d m = to_ycc * scale * to_ycc.inv();
  const cv::Vec3d centre(0, 128, 128);
  const cv::Vec3d offset = centre - m * centre;
  const cv::Matx34d affine(m(0, 0), m(0, 1), m(0, 2), offset[0], m(1, 0), m(1, 1), m(1, 2),
                           offset[1], m(2, 0), m(2, 1), m(2, 2), offset[2]);
  cv::transform(view, out, affine);
}

const cv::Mat& correctedView(ColourConstancy constancy, const cv::Mat& view, const cv::Mat& mask,
                             cv::Mat& storage) {
  if (constancy == ColourConstancy::kNone) return view;
  auto gains = estimateGains(constancy, view, mask);
  if (!gains) return view;
  applyGains(view, gains.value(), storage);
  return storage;
}

base::Expected<SpaceChoice> parseSpaceChoice(std::string_view text) {
  SpaceChoice choice;
  const size_t dash = text.find('-');
  const std::string_view first = text.substr(0, dash);
  if (auto space = parseFeatureSpace(first); space && dash == std::string_view::npos) {
    choice.space = space.value();
    return choice;
  }
  const auto constancy = parseColourConstancy(first);
  if (!constancy || constancy.value() == ColourConstancy::kNone)
    return base::Error{"space: '" + std::string(text) +
                       "' is not one of rgb, nrgb, hs, grayworld, whitepatch, or grayworld-SPACE, "
                       "whitepatch-SPACE"};
  choice.constancy = constancy.value();
  choice.space = FeatureSpace::kRgb;
  if (dash == std::string_view::npos) return choice;
  auto space = parseFeatureSpace(text.substr(dash + 1));
  if (!space) return base::Error{"space: '" + std::string(text) + "': " + space.error()};
  choice.space = space.value();
  return choice;
}

std::string spaceChoiceName(const SpaceChoice& choice) {
  if (choice.constancy == ColourConstancy::kNone) return std::string(name(choice.space));
  if (choice.space == FeatureSpace::kRgb) return std::string(name(choice.constancy));
  return std::string(name(choice.constancy)) + "-" + std::string(name(choice.space));
}

models::FreeSpaceModel::Constancy constancyMessage(ColourConstancy constancy) {
  switch (constancy) {
    case ColourConstancy::kNone:
      return models::FreeSpaceModel::CONSTANCY_NONE;
    case ColourConstancy::kGrayWorld:
      return models::FreeSpaceModel::GRAY_WORLD;
    case ColourConstancy::kWhitePatch:
      return models::FreeSpaceModel::WHITE_PATCH;
  }
  return models::FreeSpaceModel::CONSTANCY_NONE;
}

base::Expected<ColourConstancy> constancyOf(int message_value) {
  switch (message_value) {
    case models::FreeSpaceModel::CONSTANCY_NONE:
      return ColourConstancy::kNone;
    case models::FreeSpaceModel::GRAY_WORLD:
      return ColourConstancy::kGrayWorld;
    case models::FreeSpaceModel::WHITE_PATCH:
      return ColourConstancy::kWhitePatch;
    default:
      return base::Error{"constancy: unknown colour constancy " + std::to_string(message_value)};
  }
}

}  // namespace autochroma::freespace
