#include "freespace/classifier/pixel_classifier.hpp"

namespace autochroma::freespace {

double probability(const PixelClassifier& classifier, Rgb rgb) {
  return std::visit([rgb](const auto& c) { return c.probability(rgb); }, classifier);
}

FeatureSpace space(const PixelClassifier& classifier) {
  return std::visit([](const auto& c) { return c.space(); }, classifier);
}

std::string_view kindName(const PixelClassifier& classifier) {
  return std::holds_alternative<HistogramClassifier>(classifier) ? "hist" : "gmm";
}

size_t parameterCount(const PixelClassifier& classifier) {
  return std::visit([](const auto& c) { return c.parameterCount(); }, classifier);
}

}  // namespace autochroma::freespace
