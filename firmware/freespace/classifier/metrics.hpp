// Seed 001's performance measures (section 3.1), counted over pixels whose
// truth comes from the laser:
//   precision = tp / (tp + fp)                                    (eq. 9)
//   recall    = tp / (tp + fn)                                    (eq. 10)
//   F         = 2 precision recall / (precision + recall)         (eq. 11)
//
// The 0/0 cases, chosen so that F rewards exactly what it should:
// - no pixel predicted free (tp + fp = 0): precision 1, no false claim made;
// - no pixel truly free (tp + fn = 0): recall 1, nothing was missed;
// - precision + recall = 0 (no true positive, yet something claimed and
//   something missed): F = 0.
// So an empty prediction on an image with no free space scores F = 1, an
// empty prediction where there is free space scores F = 0 (recall 0), and any
// claim where there is none scores F = 0 (precision 0).
#pragma once

#include <cstdint>
#include <span>

#include "base/expected.hpp"

namespace autochroma::freespace {

struct Confusion {
  uint64_t tp = 0;
  uint64_t fp = 0;
  uint64_t fn = 0;
  uint64_t tn = 0;

  void add(bool predicted_free, bool truly_free) {
    if (predicted_free) {
      truly_free ? ++tp : ++fp;
    } else {
      truly_free ? ++fn : ++tn;
    }
  }
  uint64_t total() const { return tp + fp + fn + tn; }
  double precision() const;
  double recall() const;
  double f() const;
  friend bool operator==(const Confusion&, const Confusion&) = default;
};

// Counts over two masks (non-zero = free); pixels where `dont_care` is
// non-zero are skipped (the robot's body, pixels the laser never saw). An
// empty `dont_care` skips nothing. Errors: sizes differ.
base::Expected<Confusion> countConfusion(std::span<const uint8_t> predicted,
                                         std::span<const uint8_t> truth,
                                         std::span<const uint8_t> dont_care = {});

}  // namespace autochroma::freespace
