#include "freespace/classifier/gaussian_mixture.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/random.hpp"
#include "freespace/classifier/log_sum_exp.hpp"

namespace autochroma::freespace {
namespace {

GaussianMixture twoComponents2d() {
  Eigen::VectorXd w(2);
  w << 0.3, 0.7;
  Eigen::MatrixXd mu(2, 2);
  mu << 0.2, 0.6,  //
      0.4, 0.5;
  Eigen::MatrixXd c0(2, 2);
  c0 << 0.01, 0.004,  //
      0.004, 0.02;
  Eigen::MatrixXd c1(2, 2);
  c1 << 0.03, -0.01,  //
      -0.01, 0.015;
  return GaussianMixture::fromParameters(w, mu, {c0, c1}).value();
}

// Eq. 6 written out with the textbook normal density.
double referenceDensity(const GaussianMixture& m, const Eigen::VectorXd& x) {
  double p = 0.0;
  const int d = m.dims();
  for (int k = 0; k < m.components(); ++k) {
    const Eigen::MatrixXd& cov = m.covariances()[static_cast<size_t>(k)];
    const Eigen::VectorXd diff = x - m.means().col(k);
    const double q = diff.dot(cov.inverse() * diff);
    p += m.weights()[k] * std::exp(-0.5 * q) /
         std::sqrt(std::pow(2.0 * std::numbers::pi, d) * cov.determinant());
  }
  return p;
}

TEST(GaussianMixture, OneDimensionalDensityByHand) {
  Eigen::VectorXd w(1);
  w << 1.0;
  const Eigen::MatrixXd mu = Eigen::MatrixXd::Zero(1, 1);
  const Eigen::MatrixXd var = Eigen::MatrixXd::Constant(1, 1, 4.0);
  auto m = GaussianMixture::fromParameters(w, mu, {var});
  ASSERT_TRUE(m.ok()) << m.error();
  const double zero = 0.0;
  const double two = 2.0;
  EXPECT_NEAR(m.value().density(&zero), 1.0 / std::sqrt(2.0 * std::numbers::pi * 4.0), 1e-15);
  EXPECT_NEAR(m.value().logDensity(&two), -0.5 * std::log(2.0 * std::numbers::pi * 4.0) - 0.5,
              1e-14);
}

TEST(GaussianMixture, MatchesTheTextbookDensity) {
  const GaussianMixture m = twoComponents2d();
  base::Random rng(1);
  for (int i = 0; i < 200; ++i) {
    Eigen::VectorXd x(2);
    x << rng.uniform(), rng.uniform();
    EXPECT_NEAR(m.density(x.data()), referenceDensity(m, x), 1e-12 * referenceDensity(m, x));
  }
}

TEST(GaussianMixture, VectorisedPathsEqualThePerPointOne) {
  base::Random rng(2);
  for (int d = 1; d <= 3; ++d) {
    const int k = 3;
    Eigen::VectorXd w = Eigen::VectorXd::Constant(k, 1.0 / k);
    Eigen::MatrixXd mu(d, k);
    std::vector<Eigen::MatrixXd> covs;
    for (int c = 0; c < k; ++c) {
      Eigen::MatrixXd a(d, d);
      for (int i = 0; i < d; ++i) {
        mu(i, c) = rng.uniform();
        for (int j = 0; j < d; ++j)
          a(i, j) = rng.normal(0.0, 0.1);
      }
      covs.push_back(a * a.transpose() + 0.001 * Eigen::MatrixXd::Identity(d, d));
    }
    auto m = GaussianMixture::fromParameters(w, mu, covs);
    ASSERT_TRUE(m.ok()) << m.error();
    SampleMatrix x(d, 500);
    for (Eigen::Index i = 0; i < x.size(); ++i)
      x.data()[i] = rng.uniform();
    const Eigen::ArrayXd fast = m.value().logDensities(x);
    double mean = 0.0;
    for (Eigen::Index n = 0; n < x.cols(); ++n) {
      const Eigen::VectorXd point = x.col(n);
      const double slow = m.value().logDensity(point.data());
      ASSERT_NEAR(fast[n], slow, 1e-10) << "d=" << d << " n=" << n;
      mean += slow / static_cast<double>(x.cols());
    }
    EXPECT_NEAR(m.value().meanLogLikelihood(x), mean, 1e-10);
  }
}

TEST(GaussianMixture, CountsParameters) {
  const GaussianMixture m = twoComponents2d();
  EXPECT_EQ(m.parameterCount(), 2U + 2U * 2 + 2U * 3);
  EXPECT_EQ(m.freeParameterCount(), m.parameterCount() - 1);
  // The paper's one-component RGB model: 3 means and the covariance.
  Eigen::VectorXd w(1);
  w << 1.0;
  auto one = GaussianMixture::fromParameters(w, Eigen::MatrixXd::Zero(3, 1),
                                             {Eigen::MatrixXd::Identity(3, 3)});
  EXPECT_EQ(one.value().parameterCount(), 1U + 3U + 6U);
}

TEST(GaussianMixture, ZeroWeightComponentsAreIgnored) {
  Eigen::VectorXd w(2);
  w << 1.0, 0.0;
  Eigen::MatrixXd mu(1, 2);
  mu << 0.0, 5.0;
  const Eigen::MatrixXd one = Eigen::MatrixXd::Identity(1, 1);
  auto m = GaussianMixture::fromParameters(w, mu, {one, one});
  ASSERT_TRUE(m.ok());
  const double x = 5.0;
  EXPECT_NEAR(m.value().logDensity(&x), -0.5 * std::log(2.0 * std::numbers::pi) - 12.5, 1e-12);
  SampleMatrix s(1, 1);
  s(0, 0) = x;
  EXPECT_NEAR(m.value().logDensities(s)[0], m.value().logDensity(&x), 1e-12);
}

TEST(GaussianMixture, LogSumExpIsStableFarFromEveryComponent) {
  SampleMatrix l(2, 1);
  l << -1000.0, -1001.0;
  const Eigen::ArrayXd lse = logSumExpColumns(l, true);
  EXPECT_NEAR(lse[0], -1000.0 + std::log1p(std::exp(-1.0)), 1e-12);
  EXPECT_NEAR(l(0, 0) + l(1, 0), 1.0, 1e-15);
  EXPECT_NEAR(l(0, 0), 1.0 / (1.0 + std::exp(-1.0)), 1e-15);
}

TEST(LogSumExp, FastExpMatchesTheLibraryToAFewUlps) {
  base::Random rng(3);
  std::vector<double> x;
  for (int i = 0; i < 100000; ++i)
    x.push_back(-rng.uniform() * (i % 2 ? 40.0 : 708.0));
  x.insert(x.end(), {0.0, -0.0, -1e-300, -0.5 * std::log(2.0), -std::log(2.0), -707.9});
  std::vector<double> y = x;
  expNonPositive(y.data(), static_cast<Eigen::Index>(y.size()));
  for (size_t i = 0; i < x.size(); ++i) {
    const double want = std::exp(x[i]);
    ASSERT_NEAR(y[i], want, 4e-16 * want) << x[i];
  }
  std::vector<double> edge{-709.0, -1e6, -std::numeric_limits<double>::infinity(), std::nan("")};
  expNonPositive(edge.data(), 4);
  EXPECT_EQ(edge[0], 0.0);
  EXPECT_EQ(edge[1], 0.0);
  EXPECT_EQ(edge[2], 0.0);
  EXPECT_TRUE(std::isnan(edge[3]));
}

TEST(LogSumExp, TheEStepFormSumsTheColumnLogs) {
  base::Random rng(4);
  for (int k : {1, 2, 7, 300}) {
    SampleMatrix l(k, 1000);
    for (Eigen::Index i = 0; i < l.size(); ++i)
      l.data()[i] = rng.normal(0.0, 30.0);
    SampleMatrix a = l;
    SampleMatrix b = l;
    const double per_column = logSumExpColumns(a, true).sum();
    const double summed = normaliseColumns(b);
    EXPECT_NEAR(summed, per_column, 1e-9 * std::abs(per_column)) << k;
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_LT((b.colwise().sum().array() - 1.0).abs().maxCoeff(), 1e-14);
  }
}

struct Malformed {
  const char* what;
  Eigen::VectorXd w;
  Eigen::MatrixXd mu;
  std::vector<Eigen::MatrixXd> covs;
  const char* field;
};

TEST(GaussianMixture, FromParametersRefusesMalformedInput) {
  const Eigen::MatrixXd i2 = Eigen::MatrixXd::Identity(2, 2);
  auto vec = [](std::initializer_list<double> v) {
    Eigen::VectorXd out(static_cast<Eigen::Index>(v.size()));
    Eigen::Index i = 0;
    for (double x : v)
      out[i++] = x;
    return out;
  };
  Eigen::MatrixXd not_pd(2, 2);
  not_pd << 1.0, 2.0,  //
      2.0, 1.0;
  Eigen::MatrixXd asym(2, 2);
  asym << 1.0, 0.1,  //
      0.0, 1.0;
  Eigen::MatrixXd nan = i2;
  nan(1, 1) = std::nan("");
  Eigen::MatrixXd mu_nan = Eigen::MatrixXd::Zero(2, 2);
  mu_nan(0, 1) = std::nan("");
  const Malformed cases[] = {
      {"no components", Eigen::VectorXd(0), Eigen::MatrixXd(2, 0), {}, "weights"},
      {"sum 0.9", vec({0.4, 0.5}), Eigen::MatrixXd::Zero(2, 2), {i2, i2}, "weights"},
      {"negative", vec({1.5, -0.5}), Eigen::MatrixXd::Zero(2, 2), {i2, i2}, "weights[1]"},
      {"NaN weight", vec({std::nan(""), 1.0}), Eigen::MatrixXd::Zero(2, 2), {i2, i2}, "weights[0]"},
      {"means columns", vec({0.5, 0.5}), Eigen::MatrixXd::Zero(2, 3), {i2, i2}, "means"},
      {"four dims",
       vec({1.0}),
       Eigen::MatrixXd::Zero(4, 1),
       {Eigen::MatrixXd::Identity(4, 4)},
       "means"},
      {"NaN mean", vec({0.5, 0.5}), mu_nan, {i2, i2}, "means"},
      {"covariance count", vec({0.5, 0.5}), Eigen::MatrixXd::Zero(2, 2), {i2}, "covariances"},
      {"covariance size",
       vec({0.5, 0.5}),
       Eigen::MatrixXd::Zero(2, 2),
       {i2, Eigen::MatrixXd::Identity(3, 3)},
       "covariances[1]"},
      {"not positive definite",
       vec({0.5, 0.5}),
       Eigen::MatrixXd::Zero(2, 2),
       {i2, not_pd},
       "covariances[1]: not positive definite"},
      {"zero covariance",
       vec({0.5, 0.5}),
       Eigen::MatrixXd::Zero(2, 2),
       {Eigen::MatrixXd::Zero(2, 2), i2},
       "covariances[0]: not positive definite"},
      {"asymmetric",
       vec({0.5, 0.5}),
       Eigen::MatrixXd::Zero(2, 2),
       {asym, i2},
       "covariances[0]: not symmetric"},
      {"NaN covariance", vec({0.5, 0.5}), Eigen::MatrixXd::Zero(2, 2), {i2, nan}, "covariances[1]"},
  };
  for (const Malformed& c : cases) {
    auto m = GaussianMixture::fromParameters(c.w, c.mu, c.covs);
    ASSERT_FALSE(m.ok()) << c.what;
    EXPECT_NE(m.error().find(c.field), std::string::npos) << c.what << ": " << m.error();
  }
}

}  // namespace
}  // namespace autochroma::freespace
