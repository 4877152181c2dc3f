#include "freespace/model_selection_folds.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace autochroma::freespace {

base::Expected<std::vector<Fold>> routeBlockFolds(std::span<const double> route_m, int folds,
                                                  int gap_views) {
  const size_t views = route_m.size();
  if (folds < 2) return base::Error{"folds: " + std::to_string(folds) + ", must be at least 2"};
  if (static_cast<size_t>(folds) > views) {
    return base::Error{"folds: " + std::to_string(folds) + " folds need as many views, there are " +
                       std::to_string(views)};
  }
  if (gap_views < 0)
    return base::Error{"gap_views: " + std::to_string(gap_views) + ", must not be negative"};
  for (size_t i = 0; i < views; ++i) {
    if (!std::isfinite(route_m[i]))
      return base::Error{"route_m[" + std::to_string(i) + "]: not a finite distance"};
  }
  std::vector<size_t> order(views);
  std::iota(order.begin(), order.end(), size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return route_m[a] < route_m[b]; });
  const auto k = static_cast<size_t>(folds);
  std::vector<Fold> out(k);
  for (size_t f = 0; f < k; ++f) {
    // Block f is positions [views f / k, views (f + 1) / k) of the route order.
    const size_t begin = views * f / k;
    const size_t end = views * (f + 1) / k;
    const size_t gap = static_cast<size_t>(gap_views);
    for (size_t p = 0; p < views; ++p) {
      if (p >= begin && p < end)
        out[f].held_out.push_back(order[p]);
      else if (p + gap < begin || p >= end + gap)
        out[f].train.push_back(order[p]);
    }
    if (out[f].train.empty()) {
      return base::Error{"gap_views: " + std::to_string(gap_views) + " leaves fold " +
                         std::to_string(f) + " no view to train on"};
    }
  }
  return out;
}

}  // namespace autochroma::freespace
