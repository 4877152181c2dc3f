// Either free-space classifier, for the code that does not care which:
// lookup-table compilation, threshold choice, the obstacle model.
#pragma once

#include <string_view>
#include <variant>

#include "freespace/classifier/feature_space.hpp"
#include "freespace/classifier/gmm_classifier.hpp"
#include "freespace/classifier/histogram_classifier.hpp"

namespace autochroma::freespace {

using PixelClassifier = std::variant<HistogramClassifier, GmmClassifier>;

// Eq. 4 or the GMM's cell mass (gmm_classifier.hpp), in [0, 1].
double probability(const PixelClassifier& classifier, Rgb rgb);
FeatureSpace space(const PixelClassifier& classifier);
// "hist" or "gmm", as the command line spells them.
std::string_view kindName(const PixelClassifier& classifier);
size_t parameterCount(const PixelClassifier& classifier);

}  // namespace autochroma::freespace
