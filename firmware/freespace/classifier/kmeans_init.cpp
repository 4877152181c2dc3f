#include "freespace/classifier/kmeans_init.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "freespace/classifier/simd_lanes.hpp"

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

// The nearest centre's index for every sample, the first on ties, two samples
// at a time. The squared distance sums the dimensions in order, so it is the
// same number squaredDistances gives.
template <int D>
void assignNearestIn(const SampleMatrix& x, const Eigen::MatrixXd& centres,
                     std::vector<int>& labels) {
  using simd::LaneMask;
  using simd::Lanes;
  const Eigen::Index n = x.cols();
  const Eigen::Index k = centres.cols();
  Eigen::Index i = 0;
  for (; i + simd::kLanes <= n; i += simd::kLanes) {
    std::array<Lanes, D> xi;
    for (int j = 0; j < D; ++j)
      xi[static_cast<size_t>(j)] = simd::load(x.row(j).data() + i);
    Lanes best = simd::splat(std::numeric_limits<double>::infinity());
    LaneMask label = {0, 0};
    for (Eigen::Index c = 0; c < k; ++c) {
      Lanes diff = xi[0] - simd::splat(centres(0, c));
      Lanes d2 = diff * diff;
      for (int j = 1; j < D; ++j) {
        diff = xi[static_cast<size_t>(j)] - simd::splat(centres(j, c));
        d2 += diff * diff;
      }
      const LaneMask nearer = d2 < best;
      best = simd::select(nearer, d2, best);
      label = (label & ~nearer) | (LaneMask{c, c} & nearer);
    }
    labels[static_cast<size_t>(i)] = static_cast<int>(label[0]);
    labels[static_cast<size_t>(i) + 1] = static_cast<int>(label[1]);
  }
  for (; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    int label = 0;
    for (Eigen::Index c = 0; c < k; ++c) {
      double diff = x(0, i) - centres(0, c);
      double d2 = diff * diff;
      for (int j = 1; j < D; ++j) {
        diff = x(j, i) - centres(j, c);
        d2 += diff * diff;
      }
      if (d2 < best) {
        best = d2;
        label = static_cast<int>(c);
      }
    }
    labels[static_cast<size_t>(i)] = label;
  }
}

void assignNearest(const SampleMatrix& x, const Eigen::MatrixXd& centres,
                   std::vector<int>& labels) {
  switch (x.rows()) {
    case 1:
      return assignNearestIn<1>(x, centres, labels);
    case 2:
      return assignNearestIn<2>(x, centres, labels);
    default:
      return assignNearestIn<3>(x, centres, labels);
  }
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
  std::vector<double> sums(static_cast<size_t>(d * k));
  std::vector<double> counts(static_cast<size_t>(k));
  for (int it = 0; it < std::max(1, lloyd_iterations); ++it) {
    assignNearest(samples, result.centres, labels);
    const bool changed = labels != result.labels;
    result.labels.swap(labels);
    ++result.iterations;
    if (!changed || it + 1 >= lloyd_iterations) break;
    // Update, one sample at a time in order.
    std::fill(sums.begin(), sums.end(), 0.0);
    std::fill(counts.begin(), counts.end(), 0.0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const auto c = static_cast<size_t>(result.labels[static_cast<size_t>(i)]);
      for (Eigen::Index j = 0; j < d; ++j)
        sums[c * static_cast<size_t>(d) + static_cast<size_t>(j)] += samples(j, i);
      counts[c] += 1.0;
    }
    for (int c = 0; c < k; ++c) {
      const auto ci = static_cast<size_t>(c);
      if (counts[ci] > 0.0) {
        for (Eigen::Index j = 0; j < d; ++j)
          result.centres(j, c) =
              sums[ci * static_cast<size_t>(d) + static_cast<size_t>(j)] / counts[ci];
      }
    }
  }
  return result;
}

}  // namespace autochroma::freespace
