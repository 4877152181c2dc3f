#include "freespace/classifier/em_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "base/random.hpp"
#include "freespace/classifier/kmeans_init.hpp"
#include "freespace/classifier/log_sum_exp.hpp"

namespace autochroma::freespace {
namespace {

// Mean and covariance of all samples, centred in a second pass.
struct Global {
  Eigen::VectorXd mean;
  Eigen::MatrixXd cov;
};

Global globalMoments(const SampleMatrix& x) {
  const Eigen::Index d = x.rows();
  const auto n = static_cast<double>(x.cols());
  Global g;
  g.mean = x.rowwise().sum() / n;
  g.cov.resize(d, d);
  for (Eigen::Index i = 0; i < d; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      g.cov(i, j) = ((x.row(i).array() - g.mean[i]) * (x.row(j).array() - g.mean[j])).sum() / n;
      g.cov(j, i) = g.cov(i, j);
    }
  }
  return g;
}

// The M-step needs, per component k, Σ_n r_kn z_n for z = (1, x, x_i x_j):
// the responsibility mass, the first moments and the second moments. Those are
// the rows of one matrix product Z Rᵀ, computed by Eigen's cache-blocked GEMM
// for all components at once. Z is built once per fit from the samples
// centred on their global mean, so the second moments lose no precision to
// the subtraction of the squared mean.
SampleMatrix momentFeatures(const SampleMatrix& x, const Eigen::VectorXd& centre) {
  const Eigen::Index d = x.rows();
  SampleMatrix z(1 + d + d * (d + 1) / 2, x.cols());
  z.row(0).setOnes();
  for (Eigen::Index i = 0; i < d; ++i)
    z.row(1 + i) = x.row(i).array() - centre[i];
  Eigen::Index row = 1 + d;
  for (Eigen::Index i = 0; i < d; ++i) {
    for (Eigen::Index j = i; j < d; ++j)
      z.row(row++) = z.row(1 + i).array() * z.row(1 + j).array();
  }
  return z;
}

struct Parameters {
  Eigen::VectorXd weights;
  Eigen::MatrixXd means;
  std::vector<Eigen::MatrixXd> covariances;
};

// Parameters from the responsibility-weighted sums of z (one column per component).
Parameters mStep(const Eigen::MatrixXd& sums, Eigen::Index n_samples, double floor,
                 const Global& global) {
  const Eigen::Index k = sums.cols();
  const Eigen::Index d = global.mean.size();
  const auto n = static_cast<double>(n_samples);
  // OpenCV's threshold for a component with no samples left.
  const double dead = n * std::numeric_limits<double>::epsilon();
  Parameters p;
  p.weights.resize(k);
  p.means.resize(d, k);
  p.covariances.resize(static_cast<size_t>(k));
  for (Eigen::Index c = 0; c < k; ++c) {
    const double nk = sums(0, c);
    Eigen::MatrixXd& cov = p.covariances[static_cast<size_t>(c)];
    if (nk <= dead) {
      p.means.col(c) = global.mean;
      cov = global.cov;
    } else {
      const Eigen::VectorXd centred_mean = sums.col(c).segment(1, d) / nk;
      cov.resize(d, d);
      Eigen::Index row = 1 + d;
      for (Eigen::Index i = 0; i < d; ++i) {
        for (Eigen::Index j = i; j < d; ++j) {
          cov(i, j) = sums(row++, c) / nk - centred_mean[i] * centred_mean[j];
          cov(j, i) = cov(i, j);
        }
      }
      p.means.col(c) = centred_mean + global.mean;
    }
    cov.diagonal().array() += floor;
    p.weights[c] = std::max(0.0, nk) / n;
  }
  // N_k sums to N up to rounding; make the weights sum to 1 exactly enough.
  p.weights /= p.weights.sum();
  return p;
}

// The sums of z over each k-means cluster: the M-step of hard responsibilities.
Eigen::MatrixXd clusterSums(const SampleMatrix& z, const std::vector<int>& labels, int k) {
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(z.rows(), k);
  for (Eigen::Index i = 0; i < z.cols(); ++i)
    sums.col(labels[static_cast<size_t>(i)]) += z.col(i);
  return sums;
}

// One E-step of `model` fused with the sums the next M-step needs, a block of
// samples at a time so that the K x block responsibilities stay in cache
// between being computed, normalised and summed. Returns the mean
// log-likelihood of `model`.
double eStepSums(const GaussianMixture& model, const SampleMatrix& x, const SampleMatrix& z,
                 SampleMatrix& block_buffer, Eigen::MatrixXd& sums) {
  const Eigen::Index n = x.cols();
  sums.setZero(z.rows(), model.components());
  double ll = 0.0;
  for (Eigen::Index start = 0; start < n; start += kSampleBlock) {
    const Eigen::Index len = std::min(kSampleBlock, n - start);
    auto resp = block_buffer.leftCols(len);
    model.componentLogDensities(x.middleCols(start, len), resp);
    ll += normaliseColumns(resp);
    sums.noalias() += z.middleCols(start, len) * resp.transpose();
  }
  return ll / static_cast<double>(n);
}

base::Status validate(const SampleMatrix& samples, const EmOptions& o) {
  if (samples.cols() == 0) return base::Error{"samples: no samples to fit"};
  if (samples.rows() < 1 || samples.rows() > GaussianMixture::kMaxDims) {
    return base::Error{"samples: " + std::to_string(samples.rows()) +
                       " rows (dimensions), must be 1..3"};
  }
  // Widened first: Eigen::Index is 32 bits on 32-bit ARM.
  if (static_cast<uint64_t>(samples.cols()) > std::numeric_limits<uint32_t>::max()) {
    return base::Error{"samples: more than 2^32 - 1 samples"};
  }
  if (!samples.allFinite()) return base::Error{"samples: not all finite"};
  if (o.components < 1) {
    return base::Error{"components: " + std::to_string(o.components) + ", must be at least 1"};
  }
  if (o.components > samples.cols()) {
    return base::Error{"components: " + std::to_string(o.components) + " exceeds the " +
                       std::to_string(samples.cols()) + " samples"};
  }
  if (o.restarts < 1) return base::Error{"restarts: must be at least 1"};
  if (o.max_iterations < 1) return base::Error{"max_iterations: must be at least 1"};
  if (o.kmeans_iterations < 0) return base::Error{"kmeans_iterations: must not be negative"};
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance)) {
    return base::Error{"tolerance: must be a finite number >= 0"};
  }
  if (!(o.covariance_floor > 0.0) || !std::isfinite(o.covariance_floor)) {
    return base::Error{"covariance_floor: must be a finite number > 0"};
  }
  return base::Ok{};
}

}  // namespace

base::Expected<EmFit> fitGaussianMixture(const SampleMatrix& samples, const EmOptions& options) {
  if (auto ok = validate(samples, options); !ok) return base::Error{ok.error()};
  const Eigen::Index n = samples.cols();
  const int k = options.components;

  const Global global = globalMoments(samples);
  const SampleMatrix z = momentFeatures(samples, global.mean);

  base::Random rng(options.seed);
  const int restarts = k == 1 ? 1 : options.restarts;
  SampleMatrix block_buffer(k, std::min(n, kSampleBlock));
  Eigen::MatrixXd sums;
  std::optional<EmFit> best;
  int total_iterations = 0;
  for (int restart = 0; restart < restarts; ++restart) {
    // K = 1 needs no clustering: every sample is in the one cluster.
    const std::vector<int> labels =
        k == 1 ? std::vector<int>(static_cast<size_t>(n), 0)
               : kmeansPlusPlus(samples, k, options.kmeans_iterations, rng).labels;
    Parameters params = mStep(clusterSums(z, labels, k), n, options.covariance_floor, global);

    double previous = -std::numeric_limits<double>::infinity();
    for (int it = 0;; ++it) {
      auto model =
          GaussianMixture::fromParameters(params.weights, params.means, params.covariances);
      if (!model) return base::Error{"EM: iteration " + std::to_string(it) + ": " + model.error()};
      const double ll = eStepSums(model.value(), samples, z, block_buffer, sums);
      if (!std::isfinite(ll)) {
        return base::Error{"EM: the log-likelihood is not finite at iteration " +
                           std::to_string(it)};
      }
      // EM never lowers the likelihood (the floor aside), so a gain below the
      // tolerance, or a loss, means the fit has converged.
      const bool converged = it > 0 && ll - previous < options.tolerance;
      if ((converged && options.stop_when_converged) || it + 1 >= options.max_iterations) {
        total_iterations += it + 1;
        if (!best || ll > best->mean_log_likelihood) {
          best = EmFit{std::move(model).value(), ll, it + 1, converged, restart};
        }
        break;
      }
      previous = ll;
      params = mStep(sums, n, options.covariance_floor, global);
    }
  }
  best->total_iterations = total_iterations;
  return std::move(*best);
}

}  // namespace autochroma::freespace
