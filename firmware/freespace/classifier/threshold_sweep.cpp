#include "freespace/classifier/threshold_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "freespace/classifier/threshold.hpp"

namespace autochroma::freespace {

namespace {

// The Θs ascending, remembering where each came from, and the buckets of
// pixels by how many of them each passes.
class Buckets {
 public:
  static base::Expected<Buckets> make(std::span<const double> thetas) {
    if (thetas.empty()) return base::Error{"thetas: empty"};
    for (size_t i = 0; i < thetas.size(); ++i) {
      auto ok = Threshold::make(thetas[i], "thetas[" + std::to_string(i) + "]");
      if (!ok) return base::Error{ok.error()};
    }
    Buckets b;
    const size_t t = thetas.size();
    b.order_.resize(t);
    std::iota(b.order_.begin(), b.order_.end(), size_t{0});
    std::stable_sort(b.order_.begin(), b.order_.end(),
                     [&](size_t x, size_t y) { return thetas[x] < thetas[y]; });
    b.sorted_.resize(t);
    for (size_t i = 0; i < t; ++i)
      b.sorted_[i] = thetas[b.order_[i]];
    b.free_in_.assign(t + 1, 0);
    b.other_in_.assign(t + 1, 0);
    return b;
  }

  // Bucket j: the pixel passes exactly the j smallest Θs (free at sorted[0..j)).
  void add(double p, uint64_t free, uint64_t other) {
    // NaN compares false with every Θ, so it is never free.
    const auto j = std::isnan(p)
                       ? size_t{0}
                       : static_cast<size_t>(std::upper_bound(sorted_.begin(), sorted_.end(), p) -
                                             sorted_.begin());
    free_in_[j] += free;
    other_in_[j] += other;
  }

  // Predicted free at sorted[k]: every bucket j > k.
  std::vector<SweepPoint> points() const {
    const uint64_t all_free = std::accumulate(free_in_.begin(), free_in_.end(), uint64_t{0});
    const uint64_t all_other = std::accumulate(other_in_.begin(), other_in_.end(), uint64_t{0});
    const size_t t = sorted_.size();
    std::vector<SweepPoint> out(t);
    uint64_t tp = 0;
    uint64_t fp = 0;
    for (size_t k = t; k-- > 0;) {
      tp += free_in_[k + 1];
      fp += other_in_[k + 1];
      SweepPoint& point = out[order_[k]];
      point.theta = sorted_[k];
      point.counts = Confusion{tp, fp, all_free - tp, all_other - fp};
    }
    return out;
  }

 private:
  std::vector<size_t> order_;
  std::vector<double> sorted_;
  std::vector<uint64_t> free_in_;
  std::vector<uint64_t> other_in_;
};

}  // namespace

base::Expected<std::vector<SweepPoint>> sweepThresholds(std::span<const float> probability,
                                                        std::span<const uint8_t> truth,
                                                        std::span<const uint8_t> dont_care,
                                                        std::span<const double> thetas) {
  if (probability.size() != truth.size()) {
    return base::Error{"truth: " + std::to_string(truth.size()) + " pixels, probability has " +
                       std::to_string(probability.size())};
  }
  if (!dont_care.empty() && dont_care.size() != truth.size()) {
    return base::Error{"dont_care: " + std::to_string(dont_care.size()) + " pixels, truth has " +
                       std::to_string(truth.size())};
  }
  auto buckets = Buckets::make(thetas);
  if (!buckets) return base::Error{buckets.error()};
  Buckets& b = buckets.value();
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!dont_care.empty() && dont_care[i] != 0) continue;
    const bool free = truth[i] != 0;
    b.add(probability[i], free ? 1 : 0, free ? 0 : 1);
  }
  return b.points();
}

base::Expected<std::vector<SweepPoint>> sweepCountedThresholds(
    std::span<const float> probability, std::span<const uint32_t> free_count,
    std::span<const uint32_t> other_count, std::span<const double> thetas) {
  if (free_count.size() != probability.size()) {
    return base::Error{"free_count: " + std::to_string(free_count.size()) +
                       " entries, probability has " + std::to_string(probability.size())};
  }
  if (other_count.size() != probability.size()) {
    return base::Error{"other_count: " + std::to_string(other_count.size()) +
                       " entries, probability has " + std::to_string(probability.size())};
  }
  auto buckets = Buckets::make(thetas);
  if (!buckets) return base::Error{buckets.error()};
  Buckets& b = buckets.value();
  for (size_t i = 0; i < probability.size(); ++i)
    b.add(probability[i], free_count[i], other_count[i]);
  return b.points();
}

base::Expected<std::vector<double>> logSpace(double lo, double hi, size_t count) {
  if (!(lo > 0.0) || !std::isfinite(lo)) return base::Error{"lo: must be positive and finite"};
  if (!(hi > 0.0) || !std::isfinite(hi)) return base::Error{"hi: must be positive and finite"};
  if (count == 0) return base::Error{"count: must be at least 1"};
  std::vector<double> out(count);
  if (count == 1) {
    out[0] = lo;
    return out;
  }
  const double a = std::log(lo);
  const double step = (std::log(hi) - a) / static_cast<double>(count - 1);
  for (size_t i = 0; i < count; ++i)
    out[i] = std::exp(a + step * static_cast<double>(i));
  out.front() = lo;  // exactly, whatever exp(log(x)) rounds to
  out.back() = hi;
  return out;
}

}  // namespace autochroma::freespace
