#include "freespace/classifier/em_extrapolation.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <limits>

namespace autochroma::freespace {
namespace {

Eigen::Index perComponent(Eigen::Index d) {
  return 1 + d + d * (d + 1) / 2;
}

// log 0 would make every difference NaN; e^-700 is 0 to any weight sum.
constexpr double kLogWeightFloor = -700.0;

}  // namespace

Eigen::VectorXd toUnconstrained(const MixtureParameters& p) {
  const Eigen::Index k = p.weights.size();
  const Eigen::Index d = p.means.rows();
  Eigen::VectorXd v(k * perComponent(d));
  Eigen::Index at = 0;
  for (Eigen::Index c = 0; c < k; ++c) {
    v[at++] = std::max(kLogWeightFloor, std::log(p.weights[c]));
    for (Eigen::Index i = 0; i < d; ++i)
      v[at++] = p.means(i, c);
    const Eigen::LLT<Eigen::MatrixXd> llt(p.covariances[static_cast<size_t>(c)]);
    if (llt.info() != Eigen::Success) return {};
    const Eigen::MatrixXd l = llt.matrixL();
    for (Eigen::Index i = 0; i < d; ++i) {
      for (Eigen::Index j = 0; j < i; ++j)
        v[at++] = l(i, j);
      if (!(l(i, i) > 0.0)) return {};
      v[at++] = std::log(l(i, i));
    }
  }
  return v;
}

MixtureParameters fromUnconstrained(const Eigen::VectorXd& v, Eigen::Index k, Eigen::Index d) {
  MixtureParameters p;
  p.weights.resize(k);
  p.means.resize(d, k);
  p.covariances.resize(static_cast<size_t>(k));
  double max_log_weight = -std::numeric_limits<double>::infinity();
  for (Eigen::Index c = 0; c < k; ++c)
    max_log_weight = std::max(max_log_weight, v[c * perComponent(d)]);
  Eigen::Index at = 0;
  for (Eigen::Index c = 0; c < k; ++c) {
    p.weights[c] = std::exp(v[at++] - max_log_weight);
    for (Eigen::Index i = 0; i < d; ++i)
      p.means(i, c) = v[at++];
    Eigen::MatrixXd l = Eigen::MatrixXd::Zero(d, d);
    for (Eigen::Index i = 0; i < d; ++i) {
      for (Eigen::Index j = 0; j < i; ++j)
        l(i, j) = v[at++];
      l(i, i) = std::exp(v[at++]);
    }
    // L Lᵀ entry by entry, each computed once for both halves: exactly symmetric.
    Eigen::MatrixXd& cov = p.covariances[static_cast<size_t>(c)];
    cov.resize(d, d);
    for (Eigen::Index i = 0; i < d; ++i) {
      for (Eigen::Index j = 0; j <= i; ++j) {
        double s = 0.0;
        for (Eigen::Index m = 0; m <= j; ++m)
          s += l(i, m) * l(j, m);
        cov(i, j) = s;
        cov(j, i) = s;
      }
    }
  }
  p.weights /= p.weights.sum();
  return p;
}

Extrapolation extrapolation(const Eigen::VectorXd& theta0, const Eigen::VectorXd& theta1,
                            const Eigen::VectorXd& theta2) {
  Extrapolation e;
  e.origin = theta0;
  e.r = theta1 - theta0;
  e.v = theta2 - theta1 - e.r;
  const double rn = e.r.norm();
  const double vn = e.v.norm();
  // A NaN (a zero or infinite norm) compares false: plain EM.
  const double alpha = -rn / vn;
  if (alpha < -1.0 && std::isfinite(alpha)) e.alpha = alpha;
  return e;
}

}  // namespace autochroma::freespace
