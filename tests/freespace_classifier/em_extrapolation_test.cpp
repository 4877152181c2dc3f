// Squared extrapolation (em_extrapolation.hpp): the unconstrained form of a
// mixture's parameters, and the SqS3 step along a sequence of EM points.
#include "freespace/classifier/em_extrapolation.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "base/random.hpp"
#include "freespace/classifier/gaussian_mixture.hpp"

namespace autochroma::freespace {
namespace {

MixtureParameters someParameters(base::Random& rng) {
  MixtureParameters p;
  p.weights = Eigen::Vector3d(0.5, 0.3, 0.2);
  p.means = Eigen::MatrixXd(3, 3);
  for (Eigen::Index i = 0; i < p.means.size(); ++i)
    p.means.data()[i] = rng.uniform();
  for (int c = 0; c < 3; ++c) {
    Eigen::MatrixXd a(3, 3);
    for (Eigen::Index i = 0; i < a.size(); ++i)
      a.data()[i] = 0.05 * rng.normal();
    p.covariances.push_back(a * a.transpose() + 1e-4 * Eigen::MatrixXd::Identity(3, 3));
  }
  return p;
}

void expectNear(const MixtureParameters& a, const MixtureParameters& b, double tolerance) {
  EXPECT_LT((a.weights - b.weights).cwiseAbs().maxCoeff(), tolerance);
  EXPECT_LT((a.means - b.means).cwiseAbs().maxCoeff(), tolerance);
  for (size_t c = 0; c < a.covariances.size(); ++c)
    EXPECT_LT((a.covariances[c] - b.covariances[c]).cwiseAbs().maxCoeff(), tolerance) << c;
}

TEST(EmExtrapolation, TheUnconstrainedFormRoundTrips) {
  base::Random rng(31);
  const MixtureParameters p = someParameters(rng);
  const Eigen::VectorXd v = toUnconstrained(p);
  ASSERT_EQ(v.size(), 3 * (1 + 3 + 6));
  expectNear(fromUnconstrained(v, 3, 3), p, 1e-14);
}

TEST(EmExtrapolation, AZeroWeightStaysFiniteAndZero) {
  base::Random rng(32);
  MixtureParameters p = someParameters(rng);
  p.weights << 0.6, 0.4, 0.0;  // a parked component
  const Eigen::VectorXd v = toUnconstrained(p);
  ASSERT_TRUE(v.allFinite());
  EXPECT_LT(fromUnconstrained(v, 3, 3).weights[2], 1e-300);
}

TEST(EmExtrapolation, RefusesACovarianceThatIsNotPositiveDefinite) {
  base::Random rng(33);
  MixtureParameters p = someParameters(rng);
  p.covariances[1] = -Eigen::MatrixXd::Identity(3, 3);
  EXPECT_EQ(toUnconstrained(p).size(), 0);
}

TEST(EmExtrapolation, JumpsToTheLimitOfAGeometricSequence) {
  // θ_k = θ0 + u (1 + ρ + ... + ρ^(k-1)): EM's slow linear convergence. SqS3
  // lands on the limit θ0 + u / (1 - ρ) from the first three points.
  const double rho = 0.9;
  const Eigen::Vector3d theta0(1.0, -2.0, 0.5);
  const Eigen::Vector3d u(0.01, 0.02, -0.03);
  const Extrapolation line = extrapolation(theta0, theta0 + u, theta0 + (1.0 + rho) * u);
  EXPECT_NEAR(line.alpha, -1.0 / (1.0 - rho), 1e-9);
  EXPECT_LT((line.at(line.alpha) - (theta0 + u / (1.0 - rho))).cwiseAbs().maxCoeff(), 1e-12);
  // Step -1 is the second EM step itself.
  EXPECT_LT((line.at(-1.0) - (theta0 + (1.0 + rho) * u)).cwiseAbs().maxCoeff(), 1e-15);
}

TEST(EmExtrapolation, GrowingOrEqualStepsAreNotExtrapolated) {
  const Eigen::Vector3d theta0(0.0, 0.0, 0.0);
  const Eigen::Vector3d u(1.0, 0.0, 0.0);
  // Steps that grow (the second twice the first): |v| > |r|, α > -1, plain EM.
  EXPECT_EQ(extrapolation(theta0, theta0 + u, theta0 + 3.0 * u).alpha, -1.0);
  // A fixed point: r = v = 0.
  EXPECT_EQ(extrapolation(theta0, theta0, theta0).alpha, -1.0);
}

// Small EM-like steps from p: every weight, mean and covariance entry moved
// by up to `scale` relative.
MixtureParameters nudged(const MixtureParameters& p, double scale, base::Random& rng) {
  MixtureParameters q = p;
  for (Eigen::Index c = 0; c < q.weights.size(); ++c)
    q.weights[c] *= 1.0 + scale * rng.normal();
  q.weights /= q.weights.sum();
  q.means.array() *= 1.0 + scale * q.means.array().unaryExpr([&](double) { return rng.normal(); });
  for (Eigen::MatrixXd& cov : q.covariances)
    cov *= 1.0 + scale * rng.normal();
  return q;
}

TEST(EmExtrapolation, LongJumpsFromSmallStepsAreStillMixtures) {
  base::Random rng(34);
  const MixtureParameters p0 = someParameters(rng);
  const MixtureParameters p1 = nudged(p0, 0.01, rng);
  const MixtureParameters p2 = nudged(p1, 0.01, rng);
  const Extrapolation line =
      extrapolation(toUnconstrained(p0), toUnconstrained(p1), toUnconstrained(p2));
  for (double step : {-1.0, -4.0, -16.0, -64.0}) {
    MixtureParameters p = fromUnconstrained(line.at(step), 3, 3);
    auto m = GaussianMixture::fromParameters(p.weights, p.means, p.covariances);
    EXPECT_TRUE(m.ok()) << step << ": " << (m ? "" : m.error());
  }
}

TEST(EmExtrapolation, AJumpPastOverflowIsRefusedNotUsed) {
  // Far along a line between unrelated mixtures the log-diagonals overflow:
  // fromParameters refuses the result, and EmRun treats that as a failed jump.
  base::Random rng(35);
  const MixtureParameters p0 = someParameters(rng);
  const MixtureParameters p1 = someParameters(rng);
  const MixtureParameters p2 = someParameters(rng);
  const Extrapolation line =
      extrapolation(toUnconstrained(p0), toUnconstrained(p1), toUnconstrained(p2));
  MixtureParameters p = fromUnconstrained(line.at(-1e4), 3, 3);
  EXPECT_FALSE(GaussianMixture::fromParameters(p.weights, p.means, p.covariances).ok());
}

}  // namespace
}  // namespace autochroma::freespace
