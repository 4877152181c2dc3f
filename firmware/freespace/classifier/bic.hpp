// Choosing the number of mixture components by the Bayesian information
// criterion, the paper's first item of further work ("for the selection of the
// best number of components ... the Bayesian Information Criteria (BIC)"):
//   BIC = -2 ln L + p ln N,
// with ln L the total log-likelihood of the N samples and p the free
// parameters (GaussianMixture::freeParameterCount). Lower is better.
#pragma once

#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/em_fit.hpp"
#include "freespace/classifier/gaussian_mixture.hpp"

namespace autochroma::freespace {

double bic(const GaussianMixture& mixture, const SampleMatrix& samples);
// The same from a fit's mean log-likelihood, without another pass.
double bic(const EmFit& fit, Eigen::Index sample_count);

struct BicChoice {
  int components = 0;       // the K of the lowest BIC
  std::vector<double> bic;  // bic[K - 1] for K = 1..k_max
  EmFit fit;                // the fit with `components` components
};

// Fits K = 1..k_max with `options` (its `components` ignored) and keeps the
// lowest BIC; ties go to the smaller K. Errors: k_max < 1 or more than the
// samples, and whatever fitGaussianMixture refuses.
base::Expected<BicChoice> chooseComponentsByBic(const SampleMatrix& samples, int k_max,
                                                const EmOptions& options);

}  // namespace autochroma::freespace
