#include "freespace/classifier/bic.hpp"

#include <cmath>
#include <optional>
#include <string>

namespace autochroma::freespace {

double bic(const EmFit& fit, Eigen::Index sample_count) {
  const auto n = static_cast<double>(sample_count);
  return -2.0 * fit.mean_log_likelihood * n +
         static_cast<double>(fit.mixture.freeParameterCount()) * std::log(n);
}

double bic(const GaussianMixture& mixture, const SampleMatrix& samples) {
  const auto n = static_cast<double>(samples.cols());
  return -2.0 * mixture.meanLogLikelihood(samples) * n +
         static_cast<double>(mixture.freeParameterCount()) * std::log(n);
}

base::Expected<BicChoice> chooseComponentsByBic(const SampleMatrix& samples, int k_max,
                                                const EmOptions& options) {
  if (k_max < 1) return base::Error{"k_max: " + std::to_string(k_max) + ", must be at least 1"};
  if (k_max > samples.cols()) {
    return base::Error{"k_max: " + std::to_string(k_max) + " exceeds the " +
                       std::to_string(samples.cols()) + " samples"};
  }
  std::vector<double> scores;
  std::optional<EmFit> best;
  int best_k = 0;
  for (int k = 1; k <= k_max; ++k) {
    EmOptions o = options;
    o.components = k;
    auto fit = fitGaussianMixture(samples, o);
    if (!fit) return base::Error{fit.error()};
    const double score = bic(fit.value(), samples.cols());
    scores.push_back(score);
    if (!best || score < scores[static_cast<size_t>(best_k - 1)]) {
      best = std::move(fit).value();
      best_k = k;
    }
  }
  return BicChoice{best_k, std::move(scores), std::move(*best)};
}

}  // namespace autochroma::freespace
