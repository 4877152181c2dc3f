#include "learning/goodness_of_fit.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace autochroma::learning {
namespace {

using vision::Color3;
using vision::Vec3;

// Per channel, the bin of every 8-bit value: bins are the intervals between the
// fitted Gaussian's quantiles j / B, j = 1 .. B-1.
using BinTable = std::array<uint8_t, 256>;

BinTable quantileBins(double mean, double sigma, int bins) {
  std::array<double, 8> edges{};
  for (int j = 1; j < bins; ++j) {
    edges[static_cast<size_t>(j - 1)] =
        mean + sigma * inverseNormalCdf(static_cast<double>(j) / bins);
  }
  BinTable table{};
  for (int v = 0; v < 256; ++v) {
    int b = 0;
    while (b < bins - 1 && static_cast<double>(v) >= edges[static_cast<size_t>(b)])
      ++b;
    table[static_cast<size_t>(v)] = static_cast<uint8_t>(b);
  }
  return table;
}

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

double inverseNormalCdf(double p) {
  // Bisection on the CDF via erfc: slow per call but exact to double precision,
  // and Algorithm 2 needs at most 21 quantiles per test.
  double lo = -40.0;
  double hi = 40.0;
  for (int i = 0; i < 200 && hi - lo > 1e-12; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double cdf = 0.5 * std::erfc(-mid / std::numbers::sqrt2);
    (cdf < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

double smoothedKlDivergence(std::span<const uint32_t> a, std::span<const uint32_t> b,
                            double pseudocount) {
  const size_t cells = std::min(a.size(), b.size());
  double total_a = 0.0;
  double total_b = 0.0;
  for (size_t k = 0; k < cells; ++k) {
    total_a += a[k];
    total_b += b[k];
  }
  const double da = total_a + pseudocount * static_cast<double>(cells);
  const double db = total_b + pseudocount * static_cast<double>(cells);
  double kl = 0.0;
  for (size_t k = 0; k < cells; ++k) {
    const double p = (a[k] + pseudocount) / da;
    const double q = (b[k] + pseudocount) / db;
    if (p > 0.0) kl += p * std::log(p / q);
  }
  return kl;
}

int GoodnessOfFit::binsPerChannel(size_t sample_count) const {
  // Bad parameters cannot make the tables overflow: 2..8 bins, whatever is set.
  const int lo = std::clamp(params_.min_bins_per_channel, 2, 8);
  const int hi = std::clamp(params_.max_bins_per_channel, lo, 8);
  const double per_cell = std::max(params_.target_samples_per_cell, 1e-9);
  const double b = std::round(std::cbrt(static_cast<double>(sample_count) / per_cell));
  return static_cast<int>(std::clamp(b, static_cast<double>(lo), static_cast<double>(hi)));
}

double GoodnessOfFit::klDivergence(const uint32_t* a, const uint32_t* b, size_t n) const {
  // With equal totals the smoothed probabilities share one denominator D, so
  // KL = sum_k (a_k + alpha) / D * (log(a_k + alpha) - log(b_k + alpha)).
  const size_t cells = counts_a_.size();
  double sum = 0.0;
  for (size_t k = 0; k < cells; ++k) {
    sum += (a[k] + params_.pseudocount) * (log_count_[a[k]] - log_count_[b[k]]);
  }
  const double denominator =
      static_cast<double>(n) + params_.pseudocount * static_cast<double>(cells);
  return sum / denominator;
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
  std::array<BinTable, 3> table;
  Vec3 sigma{};
  for (size_t i = 0; i < 3; ++i) {
    sigma[i] = std::sqrt(variance[i]);
    table[i] = quantileBins(mean[i], sigma[i], bins);
  }
  auto cellOf = [&](Color3 s) {
    return static_cast<uint16_t>((table[0][s.c[0]] * bins + table[1][s.c[1]]) * bins +
                                 table[2][s.c[2]]);
  };

  // Steps 2 and 4: Data = Observed (first N) then Estimated (next N), as cells.
  data_cells_.resize(2 * n);
  for (size_t k = 0; k < n; ++k)
    data_cells_[k] = cellOf(observed[k]);
  const std::array<Vec3, 3> l = cholesky(cov);
  for (size_t k = 0; k < n; ++k) {
    const Vec3 z{rng.normal(), rng.normal(), rng.normal()};
    Color3 draw;
    for (size_t i = 0; i < 3; ++i) {
      draw.c[i] = toPixel(mean[i] + l[i][0] * z[0] + l[i][1] * z[1] + l[i][2] * z[2]);
    }
    data_cells_[n + k] = cellOf(draw);
  }

  const size_t cells = static_cast<size_t>(bins) * bins * bins;
  counts_a_.assign(cells, 0);
  counts_b_.assign(cells, 0);
  log_count_.resize(n + 1);
  for (size_t c = 0; c <= n; ++c)
    log_count_[c] = std::log(static_cast<double>(c) + params_.pseudocount);

  // Step 3: Dist = KL(Observed || Estimated).
  for (size_t k = 0; k < n; ++k) {
    ++counts_a_[data_cells_[k]];
    ++counts_b_[data_cells_[n + k]];
  }
  result.distance = klDivergence(counts_a_.data(), counts_b_.data(), n);

  // Steps 5-8: bootstrap the distance between two size-N sets from the pool.
  const auto pool = static_cast<uint32_t>(2 * n);
  bootstrap_.resize(static_cast<size_t>(std::max(params_.num_trials, 0)));
  int at_least_as_far = 0;
  for (double& dist_i : bootstrap_) {
    std::fill(counts_a_.begin(), counts_a_.end(), 0);
    std::fill(counts_b_.begin(), counts_b_.end(), 0);
    for (size_t k = 0; k < n; ++k)
      ++counts_a_[data_cells_[rng.below(pool)]];
    for (size_t k = 0; k < n; ++k)
      ++counts_b_[data_cells_[rng.below(pool)]];
    dist_i = klDivergence(counts_a_.data(), counts_b_.data(), n);
    if (dist_i >= result.distance) ++at_least_as_far;
  }

  // Step 9.
  result.p_value = (1.0 + at_least_as_far) / (1.0 + static_cast<double>(bootstrap_.size()));
  if (!bootstrap_.empty()) {
    auto mid = bootstrap_.begin() + static_cast<std::ptrdiff_t>(bootstrap_.size() / 2);
    std::nth_element(bootstrap_.begin(), mid, bootstrap_.end());
    result.median_bootstrap_distance = *mid;
  }
  return result;
}

}  // namespace autochroma::learning
