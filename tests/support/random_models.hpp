// Seeded random colour models and frames for tests that compare a fast path
// with its textbook reference.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/random.hpp"
#include "hal/frame.hpp"
#include "vision/color_model.hpp"

namespace autochroma::testing {

inline uint8_t randomPixel(base::Random& rng, double mean, double sigma) {
  return static_cast<uint8_t>(std::clamp(std::lround(rng.normal(mean, sigma)), 0L, 255L));
}

inline vision::GaussianModel randomGaussian(base::Random& rng) {
  vision::Vec3 mean{};
  vision::Vec3 var{};
  for (size_t i = 0; i < 3; ++i) {
    mean[i] = 20.0 + 215.0 * rng.uniform();
    const double sigma = 1.5 + 14.0 * rng.uniform();
    var[i] = sigma * sigma;
  }
  return vision::GaussianModel::fromParameters(mean, var, 1000);
}

// A multi-modal histogram: a few clusters of samples, as a shadowed floor gives.
inline vision::HistogramModel randomHistogram(base::Random& rng, std::array<uint16_t, 3> bins,
                                              vision::HistogramSmoothing smoothing) {
  vision::HistogramModel h(bins, smoothing);
  const int clusters = 1 + static_cast<int>(rng.below(3));
  std::vector<vision::Color3> samples;
  for (int c = 0; c < clusters; ++c) {
    const vision::Vec3 mean{30 + 190 * rng.uniform(), 30 + 190 * rng.uniform(),
                            30 + 190 * rng.uniform()};
    const double sigma = 2.0 + 8.0 * rng.uniform();
    for (int k = 0; k < 1500; ++k) {
      samples.push_back(
          vision::Color3{{randomPixel(rng, mean[0], sigma), randomPixel(rng, mean[1], sigma),
                          randomPixel(rng, mean[2], sigma)}});
    }
  }
  h.add(samples);
  return h;
}

// `colors` models, roughly 3 Gaussians to 1 histogram, some left unlearnt.
inline std::vector<vision::ColorModel> randomModels(base::Random& rng, int colors) {
  std::vector<vision::ColorModel> models(static_cast<size_t>(colors));
  for (auto& m : models) {
    const uint32_t kind = rng.below(8);
    if (kind == 0) continue;  // unlearnt
    if (kind <= 5) {
      m = randomGaussian(rng);
    } else {
      const auto smoothing =
          (kind == 6) ? vision::HistogramSmoothing::kBinomial : vision::HistogramSmoothing::kNone;
      const uint16_t b = static_cast<uint16_t>(16 + 16 * rng.below(4));
      m = randomHistogram(rng, {b, b, static_cast<uint16_t>(b / 2 + 8)}, smoothing);
    }
  }
  return models;
}

inline hal::Frame randomFrame(base::Random& rng, int width, int height) {
  hal::Frame f(width, height);
  for (uint8_t& v : f.pixels)
    v = static_cast<uint8_t>(rng.below(256));
  return f;
}

}  // namespace autochroma::testing
