#include "freespace/classifier/gmm_classifier.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "freespace/classifier/bic.hpp"

namespace autochroma::freespace {

SampleMatrix gmmSamples(FeatureSpace space, std::span<const Rgb> pixels) {
  const int d = gmmDims(space);
  SampleMatrix x(d, static_cast<Eigen::Index>(pixels.size()));
  for (size_t i = 0; i < pixels.size(); ++i) {
    const Feature f = gmmFeature(space, pixels[i]);
    for (int j = 0; j < d; ++j)
      x(j, static_cast<Eigen::Index>(i)) = f[static_cast<size_t>(j)];
  }
  return x;
}

GmmClassifier::GmmClassifier(FeatureSpace space, GaussianMixture mixture)
    : space_(space),
      mixture_(std::move(mixture)),
      cell_volume_(std::pow(static_cast<double>(kGmmGridCellsPerDim), -mixture_.dims())) {}

base::Expected<GmmClassifier> GmmClassifier::fromMixture(FeatureSpace space,
                                                         GaussianMixture mixture) {
  if (mixture.dims() != gmmDims(space)) {
    return base::Error{"mixture: " + std::to_string(mixture.dims()) + " dimensions, the " +
                       std::string(name(space)) + " space needs " + std::to_string(gmmDims(space))};
  }
  return GmmClassifier(space, std::move(mixture));
}

base::Expected<GmmClassifier> GmmClassifier::train(FeatureSpace space,
                                                   std::span<const Rgb> free_pixels,
                                                   const EmOptions& options) {
  if (free_pixels.empty()) return base::Error{"free_pixels: the training set is empty"};
  auto fit = fitGaussianMixture(gmmSamples(space, free_pixels), options);
  if (!fit) return base::Error{fit.error()};
  return GmmClassifier(space, std::move(fit.value().mixture));
}

base::Expected<GmmClassifier> GmmClassifier::trainByBic(FeatureSpace space,
                                                        std::span<const Rgb> free_pixels, int k_max,
                                                        const EmOptions& options) {
  if (free_pixels.empty()) return base::Error{"free_pixels: the training set is empty"};
  auto choice = chooseComponentsByBic(gmmSamples(space, free_pixels), k_max, options);
  if (!choice) return base::Error{choice.error()};
  return GmmClassifier(space, std::move(choice.value().fit.mixture));
}

double GmmClassifier::density(Rgb rgb) const {
  const Feature f = gmmFeature(space_, rgb);
  return mixture_.density(f.data());
}

double GmmClassifier::probability(Rgb rgb) const {
  return std::min(1.0, density(rgb) * cell_volume_);
}

}  // namespace autochroma::freespace
