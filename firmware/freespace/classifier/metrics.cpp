#include "freespace/classifier/metrics.hpp"

#include <string>

namespace autochroma::freespace {

double Confusion::precision() const {
  if (tp + fp == 0) return 1.0;
  return static_cast<double>(tp) / static_cast<double>(tp + fp);
}

double Confusion::recall() const {
  if (tp + fn == 0) return 1.0;
  return static_cast<double>(tp) / static_cast<double>(tp + fn);
}

double Confusion::f() const {
  const double p = precision();
  const double r = recall();
  if (p + r == 0.0) return 0.0;
  return 2.0 * p * r / (p + r);
}

base::Expected<Confusion> countConfusion(std::span<const uint8_t> predicted,
                                         std::span<const uint8_t> truth,
                                         std::span<const uint8_t> dont_care) {
  if (predicted.size() != truth.size()) {
    return base::Error{"truth: " + std::to_string(truth.size()) + " pixels, predicted has " +
                       std::to_string(predicted.size())};
  }
  if (!dont_care.empty() && dont_care.size() != truth.size()) {
    return base::Error{"dont_care: " + std::to_string(dont_care.size()) + " pixels, truth has " +
                       std::to_string(truth.size())};
  }
  Confusion c;
  for (size_t i = 0; i < truth.size(); ++i) {
    if (!dont_care.empty() && dont_care[i] != 0) continue;
    c.add(predicted[i] != 0, truth[i] != 0);
  }
  return c;
}

}  // namespace autochroma::freespace
