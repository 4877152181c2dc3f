// PossibleGaussianFit (seed 000, Algorithm 1 line 10), computed exactly as
// Algorithm 2: a bootstrap test of whether the samples of a candidate region are
// a 3-D Gaussian with independent channels, with KL divergence as the distance.
//
//   1. ML Gaussian (mean, variance per channel) of Observed.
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
// Binning and smoothing of the KL, and why:
//   - B bins per channel at the quantiles j/B of the fitted Gaussian, so under
//     the null every one of the B^3 cells expects the same count. Equal-width
//     bins would leave the tails nearly empty, where the smoothing then
//     dominates, and the centre coarse, where a second mode shows.
//   - B = round(cbrt(N / target_samples_per_cell)), clamped to [2, 8], with
//     about 18 expected samples a cell: B = 3 at N = 500, B = 5 at N = 2000.
//     Measured at N = 500 (tests/learning/goodness_of_fit_test.cpp): with 18 a
//     cell a two-mode colour (modes 4 sigma apart) is rejected in 97-99 % of
//     draws; with 8 a cell (B = 4) in only ~80 %, the KL then being mostly
//     sampling noise. The price of fewer cells is a slightly conservative test
//     (about 3 % of Gaussian samples fall below p = 0.05, not 5 %): the fitted
//     Gaussian's 6 parameters pull Observed's histogram toward Estimated's, the
//     Pearson-Fisher loss of degrees of freedom, which weighs more the fewer
//     cells there are.
//   - One bin layout for Dist and every Dist_i, fixed by the fit to Observed,
//     so all distances are measured with the same ruler.
//   - The joint 3-D histogram, not three marginals: the model assumes the
//     channels independent, and a correlated colour breaks that too.
//   - Add-1/2 (Jeffreys / Krichevsky-Trofimov) pseudocounts in every cell of
//     both histograms, so KL is finite when a cell is empty in one set.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "util/random.hpp"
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
  double distance = 0.0;  // Dist = KL(Observed || Estimated), nats
  double median_bootstrap_distance = 0.0;  // median of the Dist_i
  int bins_per_channel = 0;
  vision::Vec3 mean{};
  vision::Vec3 variance{};  // ML, unfloored
};

class GoodnessOfFit {
 public:
  explicit GoodnessOfFit(GoodnessOfFitParams params = {}) : params_(params) {}

  // Runs Algorithm 2 on `observed` with draws from `rng`. Needs at least 2
  // samples; fewer return p = 1 (nothing to reject). Reuses internal buffers.
  GoodnessOfFitResult test(std::span<const vision::Color3> observed, util::Random& rng);

  const GoodnessOfFitParams& params() const { return params_; }
  int binsPerChannel(size_t sample_count) const;

 private:
  // KL(a || b) for two histograms of equal total `n`, using the log table.
  double klDivergence(const uint32_t* a, const uint32_t* b, size_t n) const;

  GoodnessOfFitParams params_;
  std::vector<uint16_t> data_cells_;  // histogram cell of each of the 2N items
  std::vector<uint32_t> counts_a_;
  std::vector<uint32_t> counts_b_;
  std::vector<double> log_count_;  // log(c + pseudocount) for c in 0..2N
  std::vector<double> bootstrap_;
};

// Quantile of the standard normal distribution, for probability p in (0, 1).
double inverseNormalCdf(double p);

// KL(P || Q) in nats between two histograms over the same cells, each smoothed
// with `pseudocount` added to every cell: p_k = (a_k + alpha) / (sum a + alpha K).
// GoodnessOfFit computes the same quantity through a log table.
double smoothedKlDivergence(std::span<const uint32_t> a, std::span<const uint32_t> b,
                            double pseudocount);

}  // namespace autochroma::learning
