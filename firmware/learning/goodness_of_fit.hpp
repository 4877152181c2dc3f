// PossibleGaussianFit (seed 000, Algorithm 1 line 10), computed exactly as
// Algorithm 2: a bootstrap test of whether the samples of a candidate region are
// a 3-D Gaussian with independent channels, with KL divergence as the distance.
//
//   1. ML Gaussian of Observed: mean and full 3x3 covariance.
//   2. Estimated = N draws from it, N = |Observed|, rounded to 8-bit pixel
//      values as a camera would deliver them.
//   3. Dist = KL(Observed || Estimated) on 3-D histograms of the two sets.
//   4. Data = Observed + Estimated, 2N items.
//   5-8. NumTrials times: Set1 = N items drawn with replacement from Data, Set2 =
//      the remaining N items of the 2N-item resample (Efron & Tibshirani 1993,
//      Algorithm 16.1, the two-sample bootstrap the paper cites), and
//      Dist_i = KL(Set1 || Set2).
//   9. p = (1 + #{Dist_i >= Dist}) / (1 + NumTrials): where Dist lies in the
//      bootstrap distribution, with the +1 that keeps a Monte Carlo p-value valid.
//
// Why a full covariance in step 1, when the colour model itself keeps channels
// independent (eq. 2): the question Algorithm 2 answers is whether the colour is
// one Gaussian blob or not (shadows and highlights make it multi-modal), and
// the answer picks Gaussian or histogram. Camera noise arises in the sensor's
// RGB, so YCbCr channels of a perfectly uniform patch are correlated (about
// -0.45 between Y and Cb for equal RGB noise). Testing against an independent
// Gaussian would reject every real colour for that correlation alone, and the
// robot would learn nothing but histograms. The k-sigma gate and the ellipsoid
// of eq. 2 still cover a correlated blob; they cannot cover two blobs.
//
// Binning and smoothing of the KL, and why:
//   - B bins per channel at the quantiles j/B of the fitted Gaussian's
//     marginals, so under the null every bin of each channel expects the same
//     count (and every one of the B^3 cells does when the channels are
//     uncorrelated). Equal-width
//     bins would leave the tails nearly empty, where the smoothing then
//     dominates, and the centre coarse, where a second mode shows.
//   - B = round(cbrt(N / target_samples_per_cell)), clamped to [2, 8], with
//     about 18 expected samples a cell: B = 3 at N = 500, B = 5 at N = 2000.
//     Measured at N = 500 (tests/learning/goodness_of_fit_test.cpp): with 18 a
//     cell a two-mode colour (modes 4 sigma apart) is rejected in 97-98 % of
//     draws; with 8 a cell (B = 4) in only 72-79 %, the KL then being mostly
//     sampling noise.
//   - The test is conservative, and that is Algorithm 2's, not the binning's:
//     Estimated is drawn from the Gaussian fitted to Observed, whose 9
//     parameters pull the two histograms together (the Pearson-Fisher loss of
//     degrees of freedom), so about 2.5 % of Gaussian samples fall below
//     p = 0.05 at N = 500, not 5 %. Drawing Estimated from the true Gaussian
//     instead gives 5.2 % with the same bins. Fewer cells weigh the loss more,
//     which is the price of the power above.
//   - The joint 3-D histogram, not three marginals, so that two modes apart
//     along a diagonal of colour space show as clearly as along an axis.
//   - One bin layout for Dist and every Dist_i, fixed by the fit to Observed,
//     so all distances are measured with the same ruler.
//   - Add-1/2 (Jeffreys / Krichevsky-Trofimov) pseudocounts in every cell of
//     both histograms, so KL is finite when a cell is empty in one set.
// The binning, the KL and the bootstrap are learning/binned_divergence.hpp's,
// shared with the map-health monitor.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/random.hpp"
#include "learning/binned_divergence.hpp"
#include "vision/color_space.hpp"
#include "vision/gaussian_model.hpp"

namespace autochroma::learning {

struct GoodnessOfFitParams {
  int num_trials = 100;  // NumTrials of Algorithm 2
  double target_samples_per_cell = 18.0;
  int min_bins_per_channel = 2;
  int max_bins_per_channel = 8;
  double pseudocount = 0.5;
};

struct GoodnessOfFitResult {
  double p_value = 1.0;
  double distance = 0.0;                   // Dist = KL(Observed || Estimated), nats
  double median_bootstrap_distance = 0.0;  // median of the Dist_i
  int bins_per_channel = 0;
  vision::Vec3 mean{};
  vision::Vec3 variance{};                   // ML, unfloored (the diagonal of `covariance`)
  std::array<vision::Vec3, 3> covariance{};  // ML
};

class GoodnessOfFit {
 public:
  explicit GoodnessOfFit(GoodnessOfFitParams params = {}) : params_(params) {}

  // Runs Algorithm 2 on `observed` with draws from `rng`. Needs at least 2
  // samples; fewer return p = 1 (nothing to reject). Reuses internal buffers.
  GoodnessOfFitResult test(std::span<const vision::Color3> observed, base::Random& rng);

  const GoodnessOfFitParams& params() const { return params_; }
  int binsPerChannel(size_t sample_count) const;

 private:
  GoodnessOfFitParams params_;
  std::vector<uint16_t> data_cells_;  // histogram cell of each of the 2N items
  BinnedBootstrap bootstrap_;
};

}  // namespace autochroma::learning
