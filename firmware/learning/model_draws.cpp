#include "learning/model_draws.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::learning {
namespace {

uint8_t toPixel(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

void drawGaussian(const vision::GaussianModel& g, size_t n, base::Random& rng,
                  std::vector<vision::Color3>& out) {
  const vision::Vec3 sigma = g.sigma();
  for (size_t i = 0; i < n; ++i) {
    vision::Color3 c{};
    for (int k = 0; k < 3; ++k) {
      const auto i_k = static_cast<size_t>(k);
      c[k] = toPixel(rng.normal(g.mean()[i_k], sigma[i_k]));
    }
    out.push_back(c);
  }
}

void drawHistogram(const vision::HistogramModel& h, size_t n, base::Random& rng,
                   std::vector<vision::Color3>& out) {
  std::vector<vision::HistogramModel::Bin> bins;
  std::vector<uint64_t> cumulative;
  uint64_t total = 0;
  h.forEachBin([&](const vision::HistogramModel::Bin& b) {
    bins.push_back(b);
    total += b.count;
    cumulative.push_back(total);
  });
  if (total == 0) return;
  const std::array<uint16_t, 3>& per = h.bins();
  for (size_t i = 0; i < n; ++i) {
    const auto pick = static_cast<uint64_t>(rng.uniform() * static_cast<double>(total));
    const size_t b = static_cast<size_t>(
        std::upper_bound(cumulative.begin(), cumulative.end(), pick) - cumulative.begin());
    uint32_t index = bins[std::min(b, bins.size() - 1)].index;
    std::array<uint32_t, 3> cell{};
    cell[2] = index % per[2];
    index /= per[2];
    cell[1] = index % per[1];
    cell[0] = index / per[1];
    vision::Color3 c{};
    for (int k = 0; k < 3; ++k) {
      // Bin b of B holds the values v with v B / 256 = b (integer division):
      // [ceil(256 b / B), ceil(256 (b + 1) / B)).
      const auto i_k = static_cast<size_t>(k);
      const uint32_t lo = (256U * cell[i_k] + per[i_k] - 1) / per[i_k];
      const uint32_t hi = (256U * (cell[i_k] + 1) + per[i_k] - 1) / per[i_k];
      c[k] = static_cast<uint8_t>(lo + rng.below(std::max(hi - lo, 1U)));
    }
    out.push_back(c);
  }
}

}  // namespace

std::vector<vision::Color3> drawFromModel(const vision::ColorModel& model, size_t n,
                                          base::Random& rng) {
  std::vector<vision::Color3> out;
  out.reserve(n);
  if (const auto* g = std::get_if<vision::GaussianModel>(&model)) drawGaussian(*g, n, rng, out);
  if (const auto* h = std::get_if<vision::HistogramModel>(&model)) drawHistogram(*h, n, rng, out);
  return out;
}

}  // namespace autochroma::learning
