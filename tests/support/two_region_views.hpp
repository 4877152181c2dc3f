// Synthetic laser-labelled views for the free-space tests: a floor colour the
// laser called free left of a column, a wall colour it called obstacle from
// it on, each jittered. What they hold is known exactly. One copy, for the
// trainer's and the model file's tests.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "base/random.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/trainer.hpp"
#include "hal/ycbcr.hpp"

namespace autochroma::testing {

inline constexpr int kViewSize = 32;
inline constexpr freespace::Rgb kFloorRgb{110, 120, 130};  // greyish blue: the free colour
inline constexpr freespace::Rgb kWallRgb{180, 60, 40};     // brick: the obstacle colour
inline constexpr int kJitter = 6;                          // per channel, either way

inline void putRgb(uint8_t* ycc, int r, int g, int b) {
  const auto v = hal::rgbToYcbcrExact(r, g, b);
  for (int c = 0; c < 3; ++c)
    ycc[c] = static_cast<uint8_t>(std::clamp(std::lround(v[static_cast<size_t>(c)]), 0L, 255L));
}

inline void putJittered(uint8_t* ycc, freespace::Rgb rgb, base::Random& random) {
  const auto jitter = [&](uint8_t v) {
    return std::clamp(v + static_cast<int>(random.below(2 * kJitter + 1)) - kJitter, 0, 255);
  };
  putRgb(ycc, jitter(rgb.r), jitter(rgb.g), jitter(rgb.b));
}

// Floor left of column `split` (labelled free), wall from it on (obstacle);
// the truth is the labels.
inline freespace::LabelledView twoRegionView(int split, uint64_t seed,
                                             freespace::Rgb floor = kFloorRgb,
                                             freespace::Rgb wall = kWallRgb) {
  base::Random random(seed);
  freespace::LabelledView v;
  v.view.create(kViewSize, kViewSize, CV_8UC3);
  v.labels.create(kViewSize, kViewSize, CV_8UC1);
  for (int row = 0; row < kViewSize; ++row) {
    for (int col = 0; col < kViewSize; ++col) {
      const bool free = col < split;
      putJittered(v.view.ptr<uint8_t>(row) + 3 * col, free ? floor : wall, random);
      v.labels.at<uint8_t>(row, col) = free ? freespace::kFree : freespace::kObstacle;
    }
  }
  v.truth = v.labels.clone();
  return v;
}

// Every pixel of a view valid.
inline cv::Mat allValid() {
  return cv::Mat::ones(kViewSize, kViewSize, CV_8UC1);
}

}  // namespace autochroma::testing
