// F as a function of Θ (the paper's figures 5 and 6 plot F against log Θ), for
// a whole list of Θs in one pass over the pixels.
//
// A pixel of probability p is predicted free at every Θ <= p (eqs. 5, 7). With
// the Θs sorted, a binary search puts each pixel in the bucket of the number of
// Θs it passes; suffix sums of the buckets then give tp and fp at every Θ.
// Cost O(N log T + T) instead of O(N T) for re-scanning per Θ.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/metrics.hpp"

namespace autochroma::freespace {

struct SweepPoint {
  double theta = 0.0;
  Confusion counts;
  double f() const { return counts.f(); }
};

// One point per Θ, in the order given. `truth` is non-zero for free pixels;
// pixels where `dont_care` is non-zero are skipped (empty: none). Errors name
// the argument: sizes differ, a Θ outside [0, 1] (thetas[i]), no Θ.
base::Expected<std::vector<SweepPoint>> sweepThresholds(std::span<const float> probability,
                                                        std::span<const uint8_t> truth,
                                                        std::span<const uint8_t> dont_care,
                                                        std::span<const double> thetas);

// The same for pixels grouped by colour: entry i stands for free_count[i]
// free and other_count[i] other pixels, all of probability[i]. Selection
// scores each distinct colour once (a fold of 700 000 pixels holds 20 000 to
// 100 000 colours). Errors: sizes differ, and as above for the Θs.
base::Expected<std::vector<SweepPoint>> sweepCountedThresholds(
    std::span<const float> probability, std::span<const uint32_t> free_count,
    std::span<const uint32_t> other_count, std::span<const double> thetas);

// `count` values from lo to hi (both included) evenly spaced in log: the
// paper's log Θ axis. Errors: lo or hi not positive and finite, count 0.
// count 1 gives {lo}.
base::Expected<std::vector<double>> logSpace(double lo, double hi, size_t count);

}  // namespace autochroma::freespace
