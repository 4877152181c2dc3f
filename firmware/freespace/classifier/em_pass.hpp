// One EM iteration's pass over the samples (em_fit.hpp): the E-step of a
// mixture fused with the sums the next M-step needs.
//
// The samples go by in blocks of kPassBlock. Per block:
// - every component's log-term l_kn = log w_k + log N(x_n; μ_k, Σ_k), through
//   its inverse Cholesky factor (gaussian_mixture.hpp);
// - the column maximum m_n, e_kn = exp(l_kn - m_n) and s_n = Σ_k e_kn, so
//   log p(x_n) = m_n + log s_n, summed as logs of products (log_sum_exp.hpp);
// - the responsibilities r_kn = e_kn / s_n, never stored: each is used at once
//   in the responsibility-weighted sums of 1, y and y yᵀ, per component.
// The K x block terms stay in the L1 cache from first to last, and the sums
// stay in registers, four lanes at a time (simd_lanes.hpp).
//
// y = x - c, the samples centred once on their mean c, so the uncentred second
// moments lose no precision to the subtraction of the squared mean.
//
// Deterministic: every sum runs in an order fixed by the block and the four
// lanes, not by the target's SIMD width or cache sizes.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "freespace/classifier/gaussian_mixture.hpp"
#include "freespace/classifier/sample_matrix.hpp"

namespace autochroma::freespace {

// Samples per block: K x 256 terms of 8 bytes are 16 KB at K = 8.
inline constexpr Eigen::Index kPassBlock = 256;

// Rows of one component's sums: the mass Σ r, the first moments Σ r y_i, then
// the second moments Σ r y_i y_j for i <= j, row by row ((0,0), (0,1), ...).
constexpr Eigen::Index momentRows(Eigen::Index dims) {
  return 1 + dims + dims * (dims + 1) / 2;
}

class EmPass {
 public:
  // `samples` d x N (d in 1..3, N >= 1), centred on `centre` in a copy.
  EmPass(const SampleMatrix& samples, const Eigen::VectorXd& centre);

  Eigen::Index dims() const { return centred_.rows(); }
  Eigen::Index samples() const { return samples_; }
  const Eigen::VectorXd& centre() const { return centre_; }

  // The E-step of `model` (in the samples' units, not centred): fills `sums`
  // (momentRows(d) x K, one column per component) and returns Σ_n log p(x_n).
  double eStep(const GaussianMixture& model, Eigen::MatrixXd& sums);

  // The same sums for hard responsibilities: sample n counts for component
  // labels[n] alone (the M-step after k-means). Labels must be in 0..k-1.
  Eigen::MatrixXd hardSums(const std::vector<int>& labels, int k) const;

 private:
  Eigen::Index samples_;
  Eigen::VectorXd centre_;
  // d x N rounded up to whole lanes; the padding is masked out of every sum.
  SampleMatrix centred_;
  std::vector<double> terms_;  // K x kPassBlock
};

}  // namespace autochroma::freespace
