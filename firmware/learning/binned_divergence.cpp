#include "learning/binned_divergence.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace autochroma::learning {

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

ChannelBins gaussianQuantileBins(double mean, double sigma, int bins) {
  bins = std::clamp(bins, 1, kMaxBinsPerChannel);
  std::array<double, kMaxBinsPerChannel> edges{};
  for (int j = 1; j < bins; ++j) {
    edges[static_cast<size_t>(j - 1)] =
        mean + sigma * inverseNormalCdf(static_cast<double>(j) / bins);
  }
  ChannelBins table{};
  for (int v = 0; v < 256; ++v) {
    int b = 0;
    while (b < bins - 1 && static_cast<double>(v) >= edges[static_cast<size_t>(b)])
      ++b;
    table[static_cast<size_t>(v)] = static_cast<uint8_t>(b);
  }
  return table;
}

ChannelBins sampleQuantileBins(std::span<const uint32_t, 256> counts, int bins) {
  bins = std::clamp(bins, 1, kMaxBinsPerChannel);
  double total = 0.0;
  for (uint32_t c : counts)
    total += c;
  ChannelBins table{};
  if (total <= 0.0) return table;
  double below = 0.0;  // items with a smaller value
  for (size_t v = 0; v < 256; ++v) {
    // Values the sample never took go where their neighbours' ranks put
    // them: below its least value to bin 0, above its greatest to B - 1.
    const double mid_rank = (below + 0.5 * counts[v]) / total;
    table[v] = static_cast<uint8_t>(std::min(bins - 1, static_cast<int>(mid_rank * bins)));
    below += counts[v];
  }
  return table;
}

int binsPerChannelFor(size_t sample_count, double target_per_cell, int min_bins, int max_bins) {
  // Bad parameters cannot make the tables overflow: 2..8 bins, whatever is set.
  const int lo = std::clamp(min_bins, 2, kMaxBinsPerChannel);
  const int hi = std::clamp(max_bins, lo, kMaxBinsPerChannel);
  const double per_cell = std::max(target_per_cell, 1e-9);
  const double b = std::round(std::cbrt(static_cast<double>(sample_count) / per_cell));
  return static_cast<int>(std::clamp(b, static_cast<double>(lo), static_cast<double>(hi)));
}

double BinnedBootstrap::klDivergence(size_t n_a, size_t n_b) const {
  // With the smoothed probabilities p_k = (a_k + alpha) / D_a and q_k likewise,
  // KL = sum_k (a_k + alpha) / D_a * (log(a_k + alpha) - log(b_k + alpha))
  //      + log(D_b / D_a); the last term is 0 for equal totals.
  const size_t cells = counts_a_.size();
  double sum = 0.0;
  for (size_t k = 0; k < cells; ++k) {
    sum += (counts_a_[k] + pseudocount_) * (log_count_[counts_a_[k]] - log_count_[counts_b_[k]]);
  }
  const double smoothing = pseudocount_ * static_cast<double>(cells);
  const double da = static_cast<double>(n_a) + smoothing;
  const double db = static_cast<double>(n_b) + smoothing;
  return sum / da + (n_a == n_b ? 0.0 : std::log(db / da));
}

BootstrapResult BinnedBootstrap::run(std::span<const uint16_t> cells, size_t n_a, size_t cell_count,
                                     int trials, double pseudocount, base::Random& rng,
                                     int stop_at) {
  BootstrapResult result;
  n_a = std::min(n_a, cells.size());
  const size_t n_b = cells.size() - n_a;
  if (n_a == 0 || n_b == 0 || cell_count == 0) return result;
  pseudocount_ = pseudocount;
  counts_a_.assign(cell_count, 0);
  counts_b_.assign(cell_count, 0);
  const size_t most = std::max(n_a, n_b);
  log_count_.resize(most + 1);
  for (size_t c = 0; c <= most; ++c)
    log_count_[c] = std::log(static_cast<double>(c) + pseudocount);

  // Dist = KL(A || B).
  for (size_t k = 0; k < n_a; ++k)
    ++counts_a_[cells[k]];
  for (size_t k = n_a; k < cells.size(); ++k)
    ++counts_b_[cells[k]];
  result.distance = klDivergence(n_a, n_b);

  // The distance between two sets of the same sizes drawn from the pool.
  const auto pool = static_cast<uint32_t>(cells.size());
  bootstrap_.resize(static_cast<size_t>(std::max(trials, 0)));
  int at_least_as_far = 0;
  size_t run = 0;
  for (double& dist_i : bootstrap_) {
    ++run;
    std::fill(counts_a_.begin(), counts_a_.end(), 0);
    std::fill(counts_b_.begin(), counts_b_.end(), 0);
    for (size_t k = 0; k < n_a; ++k)
      ++counts_a_[cells[rng.below(pool)]];
    for (size_t k = 0; k < n_b; ++k)
      ++counts_b_[cells[rng.below(pool)]];
    dist_i = klDivergence(n_a, n_b);
    if (dist_i >= result.distance) ++at_least_as_far;
    if (stop_at > 0 && at_least_as_far >= stop_at) break;
  }

  result.trials = static_cast<int>(run);
  if (stop_at > 0 && at_least_as_far >= stop_at) {
    result.p_value = static_cast<double>(at_least_as_far) / static_cast<double>(run);
  } else {
    result.p_value = (1.0 + at_least_as_far) / (1.0 + static_cast<double>(run));
  }
  if (run > 0) {
    const auto end = bootstrap_.begin() + static_cast<std::ptrdiff_t>(run);
    auto mid = bootstrap_.begin() + static_cast<std::ptrdiff_t>(run / 2);
    std::nth_element(bootstrap_.begin(), mid, end);
    result.median_bootstrap_distance = *mid;
  }
  return result;
}

}  // namespace autochroma::learning
