// The Gaussian-mixture free-space classifier of seed 001, section 2.2.2:
//   P_GMM(rgb) = Σ_i w_i N_i(rgb)     (eq. 6)
//   free  iff  P_GMM(rgb) >= Θ        (eq. 7), with 0 <= Θ <= 1.
//
// Eq. 6 as printed is a density, which is not bounded by 1 and has units (per
// feature volume), while eq. 7 compares it with a Θ in [0, 1] and the paper
// reports best Θs (0.025, 0.03) of the same order as the histogram's (0.003,
// 0.007). It does not say how the two relate. We make P_GMM a probability MASS,
// like the histogram's eq. 4: the mixture's mass in the pixel's cell of a fixed
// grid of kGmmGridCellsPerDim cells per feature dimension over [0, 1]^d,
// approximated by the density at the pixel's feature times the cell volume,
//   P_GMM(rgb) = p(f(rgb)) * 64^-d,
// and capped at 1 (a component narrower than a cell would otherwise claim more
// mass than exists). Then Θ means the same for both classifiers, "this colour's
// cell holds at least a fraction Θ of free space's pixels", and does not change
// when a GMM is swapped for a histogram of 64 bins a channel. The grid is fixed,
// not the histogram's n, so a GMM's probabilities do not depend on a setting
// it has no use for.
#pragma once

#include <cstddef>
#include <span>

#include "base/expected.hpp"
#include "freespace/classifier/em_fit.hpp"
#include "freespace/classifier/feature_space.hpp"
#include "freespace/classifier/gaussian_mixture.hpp"
#include "freespace/classifier/threshold.hpp"

namespace autochroma::freespace {

inline constexpr int kGmmGridCellsPerDim = 64;

// The GMM features (gmmFeature) of the pixels, gmmDims(space) x N.
SampleMatrix gmmSamples(FeatureSpace space, std::span<const Rgb> pixels);

class GmmClassifier {
 public:
  // EM on the features of `free_pixels` (em_fit.hpp for the options and errors).
  static base::Expected<GmmClassifier> train(FeatureSpace space, std::span<const Rgb> free_pixels,
                                             const EmOptions& options);
  // The same, with the number of components chosen by BIC among 1..k_max.
  static base::Expected<GmmClassifier> trainByBic(FeatureSpace space,
                                                  std::span<const Rgb> free_pixels, int k_max,
                                                  const EmOptions& options);
  // A saved mixture: its dimensions must be gmmDims(space).
  static base::Expected<GmmClassifier> fromMixture(FeatureSpace space, GaussianMixture mixture);

  FeatureSpace space() const { return space_; }
  int dims() const { return mixture_.dims(); }
  const GaussianMixture& mixture() const { return mixture_; }
  size_t parameterCount() const { return mixture_.parameterCount(); }
  // 64^-d: the volume of one grid cell in feature units.
  double cellVolume() const { return cell_volume_; }

  double density(Rgb rgb) const;
  // The grid-cell mass described above, in [0, 1].
  double probability(Rgb rgb) const;
  bool isFree(Rgb rgb, Threshold theta) const { return probability(rgb) >= theta.value(); }

 private:
  GmmClassifier(FeatureSpace space, GaussianMixture mixture);

  FeatureSpace space_;
  GaussianMixture mixture_;
  double cell_volume_;
};

}  // namespace autochroma::freespace
