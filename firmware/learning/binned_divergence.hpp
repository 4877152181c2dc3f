// The KL divergence of two pixel sets on a 3-D histogram and its two-sample
// bootstrap (Efron & Tibshirani 1993, Algorithm 16.1): the machinery of
// Algorithm 2 (learning/goodness_of_fit.hpp), shared with the map-health
// monitor (learning/map_health.hpp), which asks the same question of a window
// of pixels and the samples a colour was learnt from.
//
// Cells are B bins per channel, B^3 in all, each channel's bins set by a
// table of its 256 values; both sets are smoothed with the same pseudocount
// in every cell (Jeffreys / Krichevsky-Trofimov at 1/2) so that KL stays
// finite where one set has nothing.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "base/random.hpp"
#include "vision/color_space.hpp"

namespace autochroma::learning {

// Quantile of the standard normal distribution, for probability p in (0, 1).
double inverseNormalCdf(double p);

// KL(P || Q) in nats between two histograms over the same cells, each smoothed
// with `pseudocount` added to every cell: p_k = (a_k + alpha) / (sum a + alpha K).
// BinnedBootstrap computes the same quantity through a log table.
double smoothedKlDivergence(std::span<const uint32_t> a, std::span<const uint32_t> b,
                            double pseudocount);

// Per channel, the bin of every 8-bit value.
using ChannelBins = std::array<uint8_t, 256>;

inline constexpr int kMaxBinsPerChannel = 8;

// Bins between a Gaussian's quantiles j / B, j = 1 .. B-1: under the Gaussian
// every bin expects the same count.
ChannelBins gaussianQuantileBins(double mean, double sigma, int bins);
// Bins at a sample's quantiles, from its 256-value histogram `counts`: each
// value goes to the bin its mid-rank falls in, so that every bin holds about
// 1/B of the sample (ties permitting) whatever the distribution's shape.
ChannelBins sampleQuantileBins(std::span<const uint32_t, 256> counts, int bins);

// B for a set of `sample_count` items: about `target_per_cell` expected in
// each of the B^3 cells, clamped to [min_bins, max_bins] within [2, 8].
int binsPerChannelFor(size_t sample_count, double target_per_cell, int min_bins, int max_bins);

struct CellBinning {
  std::array<ChannelBins, 3> channel{};
  int bins = 2;

  size_t cellCount() const { return static_cast<size_t>(bins) * bins * bins; }
  uint16_t cellOf(vision::Color3 s) const {
    return static_cast<uint16_t>((channel[0][s.c[0]] * bins + channel[1][s.c[1]]) * bins +
                                 channel[2][s.c[2]]);
  }
};

struct BootstrapResult {
  double distance = 0.0;  // KL(A || B), nats
  double p_value = 1.0;
  double median_bootstrap_distance = 0.0;  // of the trials run
  int trials = 0;                          // run
};

// Algorithm 2's steps 3 and 5-9 on two sets already binned: `cells` holds A's
// cells (the first n_a) then B's. Dist = KL(A || B); then `trials` times,
// Set1 = n_a items and Set2 = the other n_b items drawn with replacement from
// all n_a + n_b, Dist_i = KL(Set1 || Set2); p = (1 + #{Dist_i >= Dist}) /
// (1 + trials). Reuses its buffers: no allocation once they have grown.
//
// With `stop_at` > 0 it stops at the stop_at-th Dist_i >= Dist, and p is
// then stop_at / (trials run): Besag & Clifford's (1991) sequential Monte
// Carlo p-value, valid as it stands. A caller that only asks whether p <
// alpha sets stop_at = ceil(alpha * (1 + trials)): the answer is the full
// test's, and when the sets do not differ it comes after a few trials.
class BinnedBootstrap {
 public:
  BootstrapResult run(std::span<const uint16_t> cells, size_t n_a, size_t cell_count, int trials,
                      double pseudocount, base::Random& rng, int stop_at = 0);

 private:
  // KL(a || b) for histograms of totals n_a and n_b, through the log table.
  double klDivergence(size_t n_a, size_t n_b) const;

  double pseudocount_ = 0.5;
  std::vector<uint32_t> counts_a_;
  std::vector<uint32_t> counts_b_;
  std::vector<double> log_count_;  // log(c + pseudocount) for c in 0..max(n_a, n_b)
  std::vector<double> bootstrap_;
};

}  // namespace autochroma::learning
