// The colour-histogram free-space classifier of seed 001, section 2.2.1:
//   P_HIST(rgb) = c[rgb] / T_c        (eq. 4)
//   free  iff  P_HIST(rgb) >= Θ       (eq. 5)
// trained on the colours of pixels the laser saw as free.
//
// Bins: n per feature dimension, any n in 1..256 (the paper's best rgb and nrgb
// settings are 12 and 7 bins a channel, not powers of two). Features are in
// [0, 1] (feature_space.hpp), and the bin of a feature f is floor(f * n), with the
// last bin closed so f = 1 falls in bin n - 1. Counts are dense: n^d 32-bit
// words, the paper's "as many parameters as bins".
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/feature_space.hpp"
#include "freespace/classifier/threshold.hpp"

namespace autochroma::freespace {

class HistogramClassifier {
 public:
  static constexpr int kMaxBinsPerChannel = 256;

  // Counts the features of `free_pixels`. Errors: bins outside 1..256, an
  // empty training set, or more pixels than a 32-bit count holds.
  static base::Expected<HistogramClassifier> train(FeatureSpace space, int bins_per_channel,
                                                   std::span<const Rgb> free_pixels);

  // Rebuilds a saved histogram: `counts` has bins_per_channel^histogramDims(space)
  // entries, channel 0 the slowest axis, and must not all be zero.
  static base::Expected<HistogramClassifier> fromCounts(FeatureSpace space, int bins_per_channel,
                                                        std::vector<uint32_t> counts);

  FeatureSpace space() const { return space_; }
  int binsPerChannel() const { return bins_; }
  int dims() const { return histogramDims(space_); }
  const std::vector<uint32_t>& counts() const { return counts_; }
  uint64_t total() const { return total_; }  // T_c of eq. 4
  // The paper counts one parameter per bin.
  size_t parameterCount() const { return counts_.size(); }

  uint32_t binIndex(Rgb rgb) const;
  // Eq. 4.
  double probability(Rgb rgb) const { return counts_[binIndex(rgb)] * inv_total_; }
  // Eq. 5.
  bool isFree(Rgb rgb, Threshold theta) const { return probability(rgb) >= theta.value(); }

 private:
  HistogramClassifier(FeatureSpace space, int bins, std::vector<uint32_t> counts, uint64_t total);

  FeatureSpace space_;
  int bins_;
  std::vector<uint32_t> counts_;
  uint64_t total_;
  double inv_total_;
};

}  // namespace autochroma::freespace
