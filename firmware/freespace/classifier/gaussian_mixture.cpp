#include "freespace/classifier/gaussian_mixture.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "freespace/classifier/log_sum_exp.hpp"

namespace autochroma::freespace {
namespace {

constexpr double kWeightSumTolerance = 1e-6;
constexpr double kSymmetryTolerance = 1e-9;  // relative to the largest entry

std::string indexed(const char* field, size_t i) {
  return std::string(field) + "[" + std::to_string(i) + "]";
}

}  // namespace

base::Expected<GaussianMixture> GaussianMixture::fromParameters(
    Eigen::VectorXd weights, Eigen::MatrixXd means, std::vector<Eigen::MatrixXd> covariances) {
  const Eigen::Index k = weights.size();
  if (k == 0) return base::Error{"weights: empty, a mixture needs at least one component"};
  if (means.rows() < 1 || means.rows() > kMaxDims) {
    return base::Error{"means: " + std::to_string(means.rows()) +
                       " rows (dimensions), must be 1..3"};
  }
  if (means.cols() != k) {
    return base::Error{"means: " + std::to_string(means.cols()) + " columns, expected one per " +
                       "weight (" + std::to_string(k) + ")"};
  }
  if (static_cast<Eigen::Index>(covariances.size()) != k) {
    return base::Error{"covariances: " + std::to_string(covariances.size()) +
                       " matrices, expected one per weight (" + std::to_string(k) + ")"};
  }
  double sum = 0.0;
  for (Eigen::Index i = 0; i < k; ++i) {
    if (!std::isfinite(weights[i]) || weights[i] < 0.0) {
      return base::Error{indexed("weights", static_cast<size_t>(i)) + ": " +
                         std::to_string(weights[i]) + " is not a finite non-negative number"};
    }
    sum += weights[i];
  }
  if (std::abs(sum - 1.0) > kWeightSumTolerance) {
    return base::Error{"weights: sum to " + std::to_string(sum) + ", must be 1"};
  }
  if (!means.allFinite()) return base::Error{"means: not all finite"};

  const Eigen::Index d = means.rows();
  GaussianMixture m;
  m.cache_.resize(static_cast<size_t>(k));
  for (Eigen::Index c = 0; c < k; ++c) {
    const auto ci = static_cast<size_t>(c);
    const Eigen::MatrixXd& cov = covariances[ci];
    const std::string field = indexed("covariances", ci);
    if (cov.rows() != d || cov.cols() != d) {
      return base::Error{field + ": " + std::to_string(cov.rows()) + "x" +
                         std::to_string(cov.cols()) + ", expected " + std::to_string(d) + "x" +
                         std::to_string(d)};
    }
    if (!cov.allFinite()) return base::Error{field + ": not all finite"};
    const double scale = std::max(1.0, cov.cwiseAbs().maxCoeff());
    if ((cov - cov.transpose()).cwiseAbs().maxCoeff() > kSymmetryTolerance * scale) {
      return base::Error{field + ": not symmetric"};
    }
    const Eigen::LLT<Eigen::MatrixXd> llt(cov);
    const Eigen::MatrixXd l = llt.matrixL();
    if (llt.info() != Eigen::Success || !(l.diagonal().array() > 0.0).all() || !l.allFinite()) {
      return base::Error{field + ": not positive definite"};
    }
    const Eigen::MatrixXd inv =
        l.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(d, d));
    DensityTerms& comp = m.cache_[ci];
    for (Eigen::Index i = 0; i < d; ++i) {
      comp.mean[static_cast<size_t>(i)] = means(i, c);
      for (Eigen::Index j = 0; j <= i; ++j)
        comp.inv_chol[static_cast<size_t>(i * kMaxDims + j)] = inv(i, j);
    }
    const double half_log_det = l.diagonal().array().log().sum();
    comp.log_norm = std::log(weights[c]) - half_log_det -
                    0.5 * static_cast<double>(d) * std::log(2.0 * std::numbers::pi);
  }
  m.weights_ = std::move(weights);
  m.means_ = std::move(means);
  m.covariances_ = std::move(covariances);
  return m;
}

size_t GaussianMixture::parameterCount() const {
  const auto k = static_cast<size_t>(components());
  const auto d = static_cast<size_t>(dims());
  return k + k * d + k * d * (d + 1) / 2;
}

double GaussianMixture::logDensity(const double* x) const {
  const int d = dims();
  // One-pass log-sum-exp: the running maximum rescales the running sum.
  double max = -std::numeric_limits<double>::infinity();
  double sum = 0.0;
  for (const DensityTerms& c : cache_) {
    double mahalanobis = 0.0;
    for (int i = 0; i < d; ++i) {
      double y = 0.0;
      for (int j = 0; j <= i; ++j) {
        y += c.inv_chol[static_cast<size_t>(i * kMaxDims + j)] *
             (x[j] - c.mean[static_cast<size_t>(j)]);
      }
      mahalanobis += y * y;
    }
    const double l = c.log_norm - 0.5 * mahalanobis;
    if (l == -std::numeric_limits<double>::infinity()) continue;  // a zero weight
    if (l > max) {
      sum = sum * std::exp(max - l) + 1.0;
      max = l;
    } else {
      sum += std::exp(l - max);
    }
  }
  return max + std::log(sum);
}

double GaussianMixture::density(const double* x) const {
  return std::exp(logDensity(x));
}

void GaussianMixture::componentLogDensities(SampleView samples, SampleBlock out) const {
  for (size_t k = 0; k < cache_.size(); ++k) {
    const DensityTerms& c = cache_[k];
    const auto& a = c.inv_chol;
    const auto& mu = c.mean;
    auto row = out.row(static_cast<Eigen::Index>(k)).array();
    // L⁻¹(x - μ) = L⁻¹x - L⁻¹μ: the offsets b_i are per component, so each row
    // of the product is one fused pass over the samples.
    switch (dims()) {
      case 1: {
        const double b0 = a[0] * mu[0];
        row = c.log_norm - 0.5 * (a[0] * samples.row(0).array() - b0).square();
        break;
      }
      case 2: {
        const double b0 = a[0] * mu[0];
        const double b1 = a[3] * mu[0] + a[4] * mu[1];
        const auto x0 = samples.row(0).array();
        const auto x1 = samples.row(1).array();
        row =
            c.log_norm - 0.5 * ((a[0] * x0 - b0).square() + (a[3] * x0 + a[4] * x1 - b1).square());
        break;
      }
      default: {
        const double b0 = a[0] * mu[0];
        const double b1 = a[3] * mu[0] + a[4] * mu[1];
        const double b2 = a[6] * mu[0] + a[7] * mu[1] + a[8] * mu[2];
        const auto x0 = samples.row(0).array();
        const auto x1 = samples.row(1).array();
        const auto x2 = samples.row(2).array();
        row =
            c.log_norm - 0.5 * ((a[0] * x0 - b0).square() + (a[3] * x0 + a[4] * x1 - b1).square() +
                                (a[6] * x0 + a[7] * x1 + a[8] * x2 - b2).square());
        break;
      }
    }
  }
}

Eigen::ArrayXd GaussianMixture::logDensities(SampleView samples) const {
  const Eigen::Index n = samples.cols();
  Eigen::ArrayXd out(n);
  SampleMatrix terms(components(), std::min(n, kSampleBlock));
  for (Eigen::Index start = 0; start < n; start += kSampleBlock) {
    const Eigen::Index len = std::min(kSampleBlock, n - start);
    auto block = terms.leftCols(len);
    componentLogDensities(samples.middleCols(start, len), block);
    out.segment(start, len) = logSumExpColumns(block, false);
  }
  return out;
}

double GaussianMixture::meanLogLikelihood(SampleView samples) const {
  return logDensities(samples).mean();
}

}  // namespace autochroma::freespace
