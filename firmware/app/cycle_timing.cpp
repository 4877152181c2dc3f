#include "app/cycle_timing.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::app {
namespace {
const double kLogStep = std::log(1.02);
}

int WorkHistogram::bucketOf(double us) {
  if (!(us > 1.0)) return 0;
  const int b = static_cast<int>(std::ceil(std::log(us) / kLogStep));
  return std::clamp(b, 0, kBuckets - 1);
}

double WorkHistogram::bucketUpperUs(int bucket) {
  return std::exp(bucket * kLogStep);
}

void WorkHistogram::add(double work_us) {
  if (!std::isfinite(work_us) || work_us < 0) work_us = 0;
  ++counts_[static_cast<size_t>(bucketOf(work_us))];
  ++cycles_;
  if (work_us > period_us_) ++overruns_;
  max_us_ = std::max(max_us_, work_us);
}

double WorkHistogram::quantileUs(double q) const {
  if (cycles_ == 0) return 0.0;
  // The smallest bucket holding at least ceil(q * n) cycles, reported as its
  // upper edge (never more than the true maximum).
  const auto need = std::max<int64_t>(1, static_cast<int64_t>(std::ceil(q * cycles_)));
  int64_t seen = 0;
  for (int b = 0; b < kBuckets; ++b) {
    seen += counts_[static_cast<size_t>(b)];
    if (seen >= need) return std::min(bucketUpperUs(b), max_us_);
  }
  return max_us_;
}

CycleTiming WorkHistogram::summary() const {
  CycleTiming t;
  t.cycles = cycles_;
  t.work_p50_ms = quantileUs(0.5) * 1e-3;
  t.work_p99_ms = quantileUs(0.99) * 1e-3;
  t.work_max_ms = max_us_ * 1e-3;
  t.period_ms = period_us_ * 1e-3;
  t.overruns = overruns_;
  t.frames_dropped = dropped_;
  return t;
}

}  // namespace autochroma::app
