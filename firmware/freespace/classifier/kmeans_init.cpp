#include "freespace/classifier/kmeans_init.hpp"

#include <algorithm>
#include <limits>

namespace autochroma::freespace {
namespace {

// Squared distance of every sample to `centre`, one pass per dimension, into
// a buffer the caller reuses (fresh pages cost a fault each).
void squaredDistances(const SampleMatrix& x, const Eigen::VectorXd& centre, Eigen::ArrayXd& d2) {
  d2 = (x.row(0).array() - centre[0]).square().transpose();
  for (Eigen::Index i = 1; i < x.rows(); ++i)
    d2 += (x.row(i).array() - centre[i]).square().transpose();
}

Eigen::Index drawProportional(const Eigen::ArrayXd& weights, base::Random& rng) {
  const Eigen::Index n = weights.size();
  const double total = weights.sum();
  if (!(total > 0.0)) return static_cast<Eigen::Index>(rng.below(static_cast<uint32_t>(n)));
  const double target = rng.uniform() * total;
  double cumulative = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    cumulative += weights[i];
    if (cumulative > target) return i;
  }
  // Rounding left the target past the last positive weight: take that one.
  for (Eigen::Index i = n - 1; i > 0; --i) {
    if (weights[i] > 0.0) return i;
  }
  return 0;
}

}  // namespace

KMeansResult kmeansPlusPlus(const SampleMatrix& samples, int k, int lloyd_iterations,
                            base::Random& rng) {
  const Eigen::Index n = samples.cols();
  const Eigen::Index d = samples.rows();
  KMeansResult result;
  result.centres.resize(d, k);

  // Seeding.
  const auto first = static_cast<Eigen::Index>(rng.below(static_cast<uint32_t>(n)));
  result.centres.col(0) = samples.col(first);
  Eigen::ArrayXd nearest;
  Eigen::ArrayXd d2;
  squaredDistances(samples, result.centres.col(0), nearest);
  for (int c = 1; c < k; ++c) {
    result.centres.col(c) = samples.col(drawProportional(nearest, rng));
    squaredDistances(samples, result.centres.col(c), d2);
    nearest = nearest.min(d2);
  }

  // Lloyd iterations.
  result.labels.assign(static_cast<size_t>(n), -1);
  std::vector<int> labels(static_cast<size_t>(n), 0);
  Eigen::ArrayXd& best = nearest;
  Eigen::MatrixXd sums(d, k);
  Eigen::VectorXd counts(k);
  for (int it = 0; it < std::max(1, lloyd_iterations); ++it) {
    // Assignment: the first nearest centre wins ties, so identical centres
    // leave the later ones empty.
    best.setConstant(std::numeric_limits<double>::infinity());
    for (int c = 0; c < k; ++c) {
      squaredDistances(samples, result.centres.col(c), d2);
      for (Eigen::Index i = 0; i < n; ++i) {
        if (d2[i] < best[i]) {
          best[i] = d2[i];
          labels[static_cast<size_t>(i)] = c;
        }
      }
    }
    const bool changed = labels != result.labels;
    result.labels.swap(labels);
    ++result.iterations;
    if (!changed || it + 1 >= lloyd_iterations) break;
    // Update.
    sums.setZero();
    counts.setZero();
    for (Eigen::Index i = 0; i < n; ++i) {
      const int c = result.labels[static_cast<size_t>(i)];
      sums.col(c) += samples.col(i);
      counts[c] += 1.0;
    }
    for (int c = 0; c < k; ++c) {
      if (counts[c] > 0.0) result.centres.col(c) = sums.col(c) / counts[c];
    }
  }
  return result;
}

}  // namespace autochroma::freespace
