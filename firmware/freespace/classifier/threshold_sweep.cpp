#include "freespace/classifier/threshold_sweep.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "freespace/classifier/threshold.hpp"

namespace autochroma::freespace {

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
  if (thetas.empty()) return base::Error{"thetas: empty"};
  for (size_t i = 0; i < thetas.size(); ++i) {
    auto ok = Threshold::make(thetas[i], "thetas[" + std::to_string(i) + "]");
    if (!ok) return base::Error{ok.error()};
  }

  // Θs ascending, remembering where each came from.
  const size_t t = thetas.size();
  std::vector<size_t> order(t);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return thetas[a] < thetas[b]; });
  std::vector<double> sorted(t);
  for (size_t i = 0; i < t; ++i)
    sorted[i] = thetas[order[i]];

  // bucket j: the pixel passes exactly the j smallest Θs (free at sorted[0..j)).
  std::vector<uint64_t> free_in(t + 1, 0);
  std::vector<uint64_t> other_in(t + 1, 0);
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!dont_care.empty() && dont_care[i] != 0) continue;
    const double p = probability[i];
    // NaN compares false with every Θ, so it is never free.
    const auto j = std::isnan(p)
                       ? size_t{0}
                       : static_cast<size_t>(std::upper_bound(sorted.begin(), sorted.end(), p) -
                                             sorted.begin());
    (truth[i] != 0 ? free_in : other_in)[j] += 1;
  }
  const uint64_t all_free = std::accumulate(free_in.begin(), free_in.end(), uint64_t{0});
  const uint64_t all_other = std::accumulate(other_in.begin(), other_in.end(), uint64_t{0});

  // Predicted free at sorted[k]: every bucket j > k.
  std::vector<SweepPoint> out(t);
  uint64_t tp = 0;
  uint64_t fp = 0;
  for (size_t k = t; k-- > 0;) {
    tp += free_in[k + 1];
    fp += other_in[k + 1];
    SweepPoint& point = out[order[k]];
    point.theta = sorted[k];
    point.counts = Confusion{tp, fp, all_free - tp, all_other - fp};
  }
  return out;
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
