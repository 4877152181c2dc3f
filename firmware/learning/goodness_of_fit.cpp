#include "learning/goodness_of_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace autochroma::learning {
namespace {

using vision::Color3;
using vision::Vec3;

uint8_t toPixel(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// Lower-triangular L with L L^T = C. A channel with no variance left (a flat
// channel, or one fully explained by the others) gets a zero column, so draws
// reproduce the degenerate shape instead of failing.
std::array<Vec3, 3> cholesky(const std::array<Vec3, 3>& c) {
  std::array<Vec3, 3> l{};
  for (size_t j = 0; j < 3; ++j) {
    double d = c[j][j];
    for (size_t k = 0; k < j; ++k)
      d -= l[j][k] * l[j][k];
    l[j][j] = d > 1e-9 * (1.0 + c[j][j]) ? std::sqrt(d) : 0.0;
    for (size_t i = j + 1; i < 3; ++i) {
      double v = c[i][j];
      for (size_t k = 0; k < j; ++k)
        v -= l[i][k] * l[j][k];
      l[i][j] = l[j][j] > 0.0 ? v / l[j][j] : 0.0;
    }
  }
  return l;
}

}  // namespace

int GoodnessOfFit::binsPerChannel(size_t sample_count) const {
  return binsPerChannelFor(sample_count, params_.target_samples_per_cell,
                           params_.min_bins_per_channel, params_.max_bins_per_channel);
}

GoodnessOfFitResult GoodnessOfFit::test(std::span<const Color3> observed, base::Random& rng) {
  GoodnessOfFitResult result;
  const size_t n = observed.size();
  if (n < 2) return result;

  // Step 1: maximum-likelihood Gaussian, two-pass for accuracy.
  Vec3 mean{};
  for (const Color3& s : observed) {
    for (size_t i = 0; i < 3; ++i)
      mean[i] += s.c[i];
  }
  for (double& m : mean)
    m /= static_cast<double>(n);
  std::array<Vec3, 3> cov{};
  for (const Color3& s : observed) {
    const Vec3 d{s.c[0] - mean[0], s.c[1] - mean[1], s.c[2] - mean[2]};
    for (size_t i = 0; i < 3; ++i) {
      for (size_t j = 0; j <= i; ++j)
        cov[i][j] += d[i] * d[j];
    }
  }
  for (size_t i = 0; i < 3; ++i) {
    for (size_t j = 0; j <= i; ++j) {
      cov[i][j] /= static_cast<double>(n);
      cov[j][i] = cov[i][j];
    }
  }
  const Vec3 variance{cov[0][0], cov[1][1], cov[2][2]};
  result.mean = mean;
  result.variance = variance;
  result.covariance = cov;

  const int bins = binsPerChannel(n);
  result.bins_per_channel = bins;
  CellBinning binning;
  binning.bins = bins;
  for (size_t i = 0; i < 3; ++i)
    binning.channel[i] = gaussianQuantileBins(mean[i], std::sqrt(variance[i]), bins);

  // Steps 2 and 4: Data = Observed (first N) then Estimated (next N), as cells.
  data_cells_.resize(2 * n);
  for (size_t k = 0; k < n; ++k)
    data_cells_[k] = binning.cellOf(observed[k]);
  const std::array<Vec3, 3> l = cholesky(cov);
  for (size_t k = 0; k < n; ++k) {
    const Vec3 z{rng.normal(), rng.normal(), rng.normal()};
    Color3 draw;
    for (size_t i = 0; i < 3; ++i) {
      draw.c[i] = toPixel(mean[i] + l[i][0] * z[0] + l[i][1] * z[1] + l[i][2] * z[2]);
    }
    data_cells_[n + k] = binning.cellOf(draw);
  }

  // Steps 3 and 5-9: Dist = KL(Observed || Estimated), and where it lies
  // among the distances of two size-N sets resampled from Data.
  const BootstrapResult boot = bootstrap_.run(data_cells_, n, binning.cellCount(),
                                              params_.num_trials, params_.pseudocount, rng);
  result.distance = boot.distance;
  result.p_value = boot.p_value;
  result.median_bootstrap_distance = boot.median_bootstrap_distance;
  return result;
}

}  // namespace autochroma::learning
