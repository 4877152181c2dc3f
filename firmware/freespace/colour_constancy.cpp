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

inline void ycbcrOf(float r, float g, float b, uint8_t* ycc) {
  ycc[0] = byteOf(0.299F * r + 0.587F * g + 0.114F * b);
  ycc[1] = byteOf(128.0F - 0.168736F * r - 0.331264F * g + 0.5F * b);
  ycc[2] = byteOf(128.0F + 0.5F * r - 0.418688F * g - 0.081312F * b);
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
  for (int row = 0; row < view.rows; ++row) {
    const uint8_t* px = view.ptr<uint8_t>(row);
    const uint8_t* ok = mask.empty() ? nullptr : mask.ptr<uint8_t>(row);
    for (int col = 0; col < view.cols; ++col, px += 3) {
      if (ok != nullptr && ok[col] == 0) continue;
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
    // The smallest level with at least that share of the pixels at or below it.
    const auto wanted =
        static_cast<int64_t>(std::ceil(p.white_percentile * static_cast<double>(ref.usable)));
    int64_t below = 0;
    int level = 0;
    for (; level < 255; ++level) {
      below += histogram[ch][static_cast<size_t>(level)];
      if (below >= wanted) break;
    }
    ref.rgb[ch] = level;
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
  out.create(view.rows, view.cols, CV_8UC3);
  if (gains.identity()) {
    view.copyTo(out);
    return;
  }
  const auto gr = static_cast<float>(gains.rgb[0]);
  const auto gg = static_cast<float>(gains.rgb[1]);
  const auto gb = static_cast<float>(gains.rgb[2]);
  for (int row = 0; row < view.rows; ++row) {
    const uint8_t* in = view.ptr<uint8_t>(row);
    uint8_t* to = out.ptr<uint8_t>(row);
    for (int col = 0; col < view.cols; ++col, in += 3, to += 3) {
      const RgbF c = rgbOf(in);
      ycbcrOf(std::min(c.r * gr, 255.0F), std::min(c.g * gg, 255.0F), std::min(c.b * gb, 255.0F),
              to);
    }
  }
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
