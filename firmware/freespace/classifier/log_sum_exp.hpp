// Log-sum-exp down the columns of a K x N block of log terms, the inner loop
// of the E-step: per sample, log Σ_k exp(l_k), and optionally the normalised
// weights exp(l_k - lse) (the responsibilities). Subtracting the column
// maximum first keeps exp from underflowing to 0/0 far from every component.
//
// exp runs only on arguments <= 0 (after the maximum is subtracted), with
// the table-driven lanes of simd_exp.hpp. And the E-step needs Σ_n log s_n,
// not each log: the s_n are in [1, K], so the product of a few hundred of
// them cannot overflow and costs one log. (EM's own pass, em_pass.hpp, fuses
// the same steps with the M-step's sums; these are the general forms.)
#pragma once

#include "freespace/classifier/sample_matrix.hpp"

namespace autochroma::freespace {

// values[i] = exp(values[i]) for values <= 0 (and -inf -> 0); within 1 ulp,
// 0 below -708 where exp is subnormal. NaN stays NaN.
void expNonPositive(double* values, Eigen::Index count);

// Per column, log Σ_k exp(log_terms(k, n)). With `normalise`, `log_terms` is
// replaced by the responsibilities.
Eigen::ArrayXd logSumExpColumns(SampleBlock log_terms, bool normalise);

// The E-step form: replaces `log_terms` by the responsibilities and returns
// Σ_n log Σ_k exp(log_terms(k, n)), the block's log-likelihood.
double normaliseColumns(SampleBlock log_terms);

}  // namespace autochroma::freespace
