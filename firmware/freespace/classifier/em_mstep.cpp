#include "freespace/classifier/em_mstep.hpp"

#include <algorithm>
#include <limits>

namespace autochroma::freespace {

SampleMoments sampleMoments(const SampleMatrix& x) {
  const Eigen::Index d = x.rows();
  const auto n = static_cast<double>(x.cols());
  SampleMoments g;
  g.mean = x.rowwise().sum() / n;
  g.covariance.resize(d, d);
  for (Eigen::Index i = 0; i < d; ++i) {
    for (Eigen::Index j = 0; j <= i; ++j) {
      g.covariance(i, j) =
          ((x.row(i).array() - g.mean[i]) * (x.row(j).array() - g.mean[j])).sum() / n;
      g.covariance(j, i) = g.covariance(i, j);
    }
  }
  return g;
}

MixtureParameters mStep(const Eigen::MatrixXd& sums, Eigen::Index n_samples, double floor,
                        const SampleMoments& all) {
  const Eigen::Index k = sums.cols();
  const Eigen::Index d = all.mean.size();
  const auto n = static_cast<double>(n_samples);
  // OpenCV's threshold for a component with no samples left.
  const double dead = n * std::numeric_limits<double>::epsilon();
  MixtureParameters p;
  p.weights.resize(k);
  p.means.resize(d, k);
  p.covariances.resize(static_cast<size_t>(k));
  for (Eigen::Index c = 0; c < k; ++c) {
    const double nk = sums(0, c);
    Eigen::MatrixXd& cov = p.covariances[static_cast<size_t>(c)];
    if (nk <= dead) {
      p.means.col(c) = all.mean;
      cov = all.covariance;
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
      p.means.col(c) = centred_mean + all.mean;
    }
    cov.diagonal().array() += floor;
    p.weights[c] = std::max(0.0, nk) / n;
  }
  // N_k sums to N up to rounding; make the weights sum to 1 exactly enough.
  p.weights /= p.weights.sum();
  return p;
}

}  // namespace autochroma::freespace
