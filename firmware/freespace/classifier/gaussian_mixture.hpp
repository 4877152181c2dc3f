// A mixture of full-covariance Gaussians over colour features (seed 001 eq. 6):
//   p(x) = Σ_i w_i N(x; μ_i, Σ_i),  Σ_i w_i = 1.
//
// Colour features have one to three dimensions (feature_space.hpp), so a mixture
// has at most kMaxDims: the per-point path then needs no heap and the
// vectorised path unrolls over the dimensions.
//
// Each component keeps the inverse of its Cholesky factor L (Σ = L Lᵀ), so
// the squared Mahalanobis distance is |L⁻¹(x - μ)|², one small triangular
// product, and log |Σ| = 2 Σ log L_jj.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/sample_matrix.hpp"

namespace autochroma::freespace {

class GaussianMixture {
 public:
  static constexpr int kMaxDims = 3;

  // Validates and builds. Errors name the field: weights (empty, negative, not
  // finite, or not summing to 1 within 1e-6), means (not d x K with d in 1..3,
  // not finite), covariances (count, size, not finite, not symmetric, not
  // positive definite). Weights may be 0 (a component that lost all its
  // samples); at least one is then positive because they sum to 1.
  static base::Expected<GaussianMixture> fromParameters(Eigen::VectorXd weights,
                                                        Eigen::MatrixXd means,
                                                        std::vector<Eigen::MatrixXd> covariances);

  int dims() const { return static_cast<int>(means_.rows()); }
  int components() const { return static_cast<int>(weights_.size()); }
  const Eigen::VectorXd& weights() const { return weights_; }
  const Eigen::MatrixXd& means() const { return means_; }  // d x K
  const std::vector<Eigen::MatrixXd>& covariances() const { return covariances_; }

  // Numbers stored: K weights, K d means, K d(d+1)/2 covariance entries (the
  // upper triangle of a symmetric matrix).
  size_t parameterCount() const;
  // For BIC: one fewer, since the weights sum to 1.
  size_t freeParameterCount() const { return parameterCount() - 1; }

  // log p(x) and p(x) for one point of dims() values.
  double logDensity(const double* x) const;
  double density(const double* x) const;

  // out(k, n) = log w_k + log N(x_n; μ_k, Σ_k) for every component and sample,
  // one pass over the samples per component. `samples` has dims() rows and
  // `out` must be components() x samples.cols().
  void componentLogDensities(SampleView samples, SampleBlock out) const;
  // log p(x_n) for every sample, and their mean (the per-sample log-likelihood).
  Eigen::ArrayXd logDensities(SampleView samples) const;
  double meanLogLikelihood(SampleView samples) const;

  // What the log-densities are computed from, per component, for passes of
  // their own (em_pass.hpp): log w_k + log N(x; μ, Σ) = log_norm - ½ |L⁻¹(x - μ)|².
  struct DensityTerms {
    std::array<double, kMaxDims> mean{};
    std::array<double, kMaxDims * kMaxDims> inv_chol{};  // row-major lower triangle of L⁻¹
    double log_norm = 0.0;                               // log w - ½ log|Σ| - (d/2) log 2π
  };
  const std::vector<DensityTerms>& densityTerms() const { return cache_; }

 private:
  GaussianMixture() = default;

  Eigen::VectorXd weights_;
  Eigen::MatrixXd means_;
  std::vector<Eigen::MatrixXd> covariances_;
  std::vector<DensityTerms> cache_;
};

}  // namespace autochroma::freespace
