#include "freespace/classifier/em_fit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "freespace/classifier/kmeans_init.hpp"
#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

SampleMatrix floorSamples(size_t n, uint64_t seed) {
  base::Random rng(seed);
  return testing::sampleMixture(testing::threeFloorColours(), n, rng);
}

TEST(EmFit, OneComponentIsTheSampleMeanAndCovariance) {
  const SampleMatrix x = floorSamples(5000, 1);
  EmOptions o;
  o.components = 1;
  auto fit = fitGaussianMixture(x, o);
  ASSERT_TRUE(fit.ok()) << fit.error();
  const Eigen::MatrixXd xm = x;
  const Eigen::VectorXd mean = xm.rowwise().mean();
  const Eigen::MatrixXd centred = xm.colwise() - mean;
  const Eigen::MatrixXd cov = centred * centred.transpose() / static_cast<double>(x.cols()) +
                              o.covariance_floor * Eigen::MatrixXd::Identity(3, 3);
  EXPECT_LT((fit.value().mixture.means().col(0) - mean).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LT((fit.value().mixture.covariances()[0] - cov).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_TRUE(fit.value().converged);
  EXPECT_EQ(fit.value().iterations, 2);  // one M-step, then a second E-step sees no gain
  EXPECT_NEAR(fit.value().mean_log_likelihood, fit.value().mixture.meanLogLikelihood(x), 1e-12);
}

TEST(EmFit, RecoversAKnownMixture) {
  const SampleMatrix x = floorSamples(20000, 2);
  EmOptions o;
  o.components = 3;
  auto fit = fitGaussianMixture(x, o);
  ASSERT_TRUE(fit.ok()) << fit.error();
  const GaussianMixture& m = fit.value().mixture;
  EXPECT_TRUE(fit.value().converged);
  for (const auto& truth : testing::threeFloorColours()) {
    // The fitted component nearest this true mean.
    int best = 0;
    for (int k = 1; k < 3; ++k) {
      if ((m.means().col(k) - truth.mean).norm() < (m.means().col(best) - truth.mean).norm())
        best = k;
    }
    EXPECT_LT((m.means().col(best) - truth.mean).cwiseAbs().maxCoeff(), 0.005);
    EXPECT_NEAR(m.weights()[best], truth.weight, 0.01);
    EXPECT_LT((m.covariances()[static_cast<size_t>(best)] - truth.covariance).cwiseAbs().maxCoeff(),
              2e-4);
  }
  EXPECT_NEAR(fit.value().mean_log_likelihood, m.meanLogLikelihood(x), 1e-9);
}

TEST(EmFit, IsDeterministicForASeed) {
  const SampleMatrix x = floorSamples(4000, 3);
  EmOptions o;
  o.components = 4;
  o.seed = 42;
  auto a = fitGaussianMixture(x, o);
  auto b = fitGaussianMixture(x, o);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().mean_log_likelihood, b.value().mean_log_likelihood);
  EXPECT_EQ(a.value().mixture.means(), b.value().mixture.means());
}

TEST(EmFit, LikelihoodNeverFallsWithMoreIterations) {
  const SampleMatrix x = floorSamples(4000, 4);
  EmOptions o;
  o.components = 3;
  o.restarts = 1;
  o.tolerance = 0.0;
  double previous = -1e300;
  for (int iterations = 1; iterations <= 30; iterations += 3) {
    o.max_iterations = iterations;
    auto fit = fitGaussianMixture(x, o);
    ASSERT_TRUE(fit.ok());
    EXPECT_GE(fit.value().mean_log_likelihood, previous - 1e-12) << iterations;
    previous = fit.value().mean_log_likelihood;
  }
}

TEST(EmFit, MoreRestartsNeverDoWorse) {
  const SampleMatrix x = floorSamples(4000, 5);
  EmOptions o;
  o.components = 6;  // more than the truth: local optima abound
  o.restarts = 1;
  auto one = fitGaussianMixture(x, o);
  o.restarts = 5;
  auto five = fitGaussianMixture(x, o);
  ASSERT_TRUE(one.ok() && five.ok());
  // The first restart uses the same random draws, so the best of five includes it.
  EXPECT_GE(five.value().mean_log_likelihood, one.value().mean_log_likelihood);
}

TEST(EmFit, FixedIterationsRunEveryEStep) {
  const SampleMatrix x = floorSamples(3000, 10);
  EmOptions o;
  o.components = 3;
  o.restarts = 2;
  o.max_iterations = 40;
  o.stop_when_converged = false;
  auto fit = fitGaussianMixture(x, o);
  ASSERT_TRUE(fit.ok()) << fit.error();
  EXPECT_EQ(fit.value().iterations, 40);  // three separated colours converge long before
  EXPECT_EQ(fit.value().total_iterations, 80);
  EXPECT_TRUE(fit.value().converged);
  o.stop_when_converged = true;
  auto stopped = fitGaussianMixture(x, o);
  ASSERT_TRUE(stopped.ok());
  EXPECT_LT(stopped.value().iterations, 40);
}

TEST(EmFit, AccelerationReachesPlainEmsLikelihoodInFewerSteps) {
  // Six components for three colours: they overlap, and plain EM crawls.
  const SampleMatrix x = floorSamples(4000, 11);
  EmOptions o;
  o.components = 6;
  o.restarts = 1;
  o.max_iterations = 3000;
  o.accelerate = false;
  auto plain = fitGaussianMixture(x, o);
  o.accelerate = true;
  auto fast = fitGaussianMixture(x, o);
  ASSERT_TRUE(plain.ok() && fast.ok());
  EXPECT_TRUE(plain.value().converged);
  EXPECT_TRUE(fast.value().converged);
  EXPECT_GE(fast.value().mean_log_likelihood, plain.value().mean_log_likelihood - 1e-5);
  EXPECT_LT(2 * fast.value().iterations, plain.value().iterations)
      << "plain " << plain.value().iterations << ", accelerated " << fast.value().iterations;
  // What it returns is an M-step's output, and its likelihood is the mixture's.
  EXPECT_NEAR(fast.value().mean_log_likelihood, fast.value().mixture.meanLogLikelihood(x), 1e-12);
  for (const auto& c : fast.value().mixture.covariances())
    EXPECT_GE(c.diagonal().minCoeff(), o.covariance_floor);
}

TEST(EmFit, IdenticalPixelsStayFiniteThroughTheFloor) {
  SampleMatrix x(3, 500);
  x.row(0).setConstant(0.5);
  x.row(1).setConstant(0.25);
  x.row(2).setConstant(0.75);
  for (int k : {1, 3}) {
    EmOptions o;
    o.components = k;
    auto fit = fitGaussianMixture(x, o);
    ASSERT_TRUE(fit.ok()) << fit.error();
    EXPECT_TRUE(std::isfinite(fit.value().mean_log_likelihood));
    // Density (2π floor)^{-3/2} at the one point.
    EXPECT_NEAR(fit.value().mean_log_likelihood,
                -1.5 * std::log(2.0 * std::numbers::pi * o.covariance_floor), 1e-6);
    for (const auto& c : fit.value().mixture.covariances())
      EXPECT_TRUE(c.isApprox(o.covariance_floor * Eigen::MatrixXd::Identity(3, 3)));
  }
}

TEST(EmFit, RefusesBadInput) {
  const SampleMatrix x = floorSamples(10, 6);
  struct Case {
    const char* what;
    SampleMatrix samples;
    EmOptions options;
    const char* field;
  };
  EmOptions k0;
  k0.components = 0;
  EmOptions k11;
  k11.components = 11;
  EmOptions floor0;
  floor0.covariance_floor = 0.0;
  EmOptions restarts0;
  restarts0.restarts = 0;
  EmOptions iterations0;
  iterations0.max_iterations = 0;
  EmOptions tolerance;
  tolerance.tolerance = -1.0;
  SampleMatrix nan = x;
  nan(1, 3) = std::nan("");
  const Case cases[] = {
      {"empty", SampleMatrix(3, 0), EmOptions{}, "samples"},
      {"four dimensions", SampleMatrix::Zero(4, 10), EmOptions{}, "samples"},
      {"not finite", nan, EmOptions{}, "samples"},
      {"K = 0", x, k0, "components"},
      {"K > N", x, k11, "components"},
      {"floor 0", x, floor0, "covariance_floor"},
      {"restarts 0", x, restarts0, "restarts"},
      {"iterations 0", x, iterations0, "max_iterations"},
      {"tolerance < 0", x, tolerance, "tolerance"},
  };
  for (const Case& c : cases) {
    auto fit = fitGaussianMixture(c.samples, c.options);
    ASSERT_FALSE(fit.ok()) << c.what;
    EXPECT_NE(fit.error().find(c.field), std::string::npos) << c.what << ": " << fit.error();
  }
  EmOptions k10;
  k10.components = 10;  // one sample each: legal, the floor keeps it finite
  EXPECT_TRUE(fitGaussianMixture(x, k10).ok());
}

TEST(KMeansPlusPlus, SeparatesWellSeparatedClusters) {
  const SampleMatrix x = floorSamples(3000, 7);
  base::Random rng(1);
  const KMeansResult r = kmeansPlusPlus(x, 3, 20, rng);
  ASSERT_EQ(r.labels.size(), 3000U);
  for (const auto& truth : testing::threeFloorColours()) {
    double nearest = 1e9;
    for (int k = 0; k < 3; ++k)
      nearest = std::min(nearest, (r.centres.col(k) - truth.mean).norm());
    EXPECT_LT(nearest, 0.02);
  }
}

// Lloyd's iterations written plainly, one sample and one centre at a time:
// the assignment by squared distances summed over the dimensions in order,
// the first nearest centre on ties, and the centres as means in sample order.
KMeansResult referenceLloyd(const SampleMatrix& x, Eigen::MatrixXd centres, int iterations) {
  const Eigen::Index n = x.cols();
  const Eigen::Index k = centres.cols();
  KMeansResult r;
  r.labels.assign(static_cast<size_t>(n), -1);
  for (int it = 0; it < iterations; ++it) {
    std::vector<int> labels(static_cast<size_t>(n), 0);
    for (Eigen::Index i = 0; i < n; ++i) {
      double best = std::numeric_limits<double>::infinity();
      for (Eigen::Index c = 0; c < k; ++c) {
        double d2 = 0.0;  // + 0 is exact: the same sum as starting from the first square
        for (Eigen::Index j = 0; j < x.rows(); ++j) {
          const double diff = x(j, i) - centres(j, c);
          d2 += diff * diff;
        }
        if (d2 < best) {
          best = d2;
          labels[static_cast<size_t>(i)] = static_cast<int>(c);
        }
      }
    }
    const bool changed = labels != r.labels;
    r.labels = labels;
    ++r.iterations;
    if (!changed || it + 1 >= iterations) break;
    Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(x.rows(), k);
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < x.rows(); ++j)
        sums(j, r.labels[static_cast<size_t>(i)]) += x(j, i);
      counts[r.labels[static_cast<size_t>(i)]] += 1.0;
    }
    for (Eigen::Index c = 0; c < k; ++c) {
      if (counts[c] > 0.0) centres.col(c) = sums.col(c) / counts[c];
    }
  }
  r.centres = centres;
  return r;
}

TEST(KMeansPlusPlus, LloydAgreesWithAPlainReferenceBitForBit) {
  for (int d = 1; d <= 3; ++d) {
    // 2999: an odd count, so the last sample is assigned alone.
    const SampleMatrix x = floorSamples(2999, 8).topRows(d);
    for (int k : {1, 4, 7}) {
      base::Random seeding(9);
      const KMeansResult seeds = kmeansPlusPlus(x, k, 0, seeding);
      base::Random rng(9);
      const KMeansResult fast = kmeansPlusPlus(x, k, 6, rng);
      const KMeansResult plain = referenceLloyd(x, seeds.centres, 6);
      EXPECT_EQ(fast.labels, plain.labels) << "d=" << d << " k=" << k;
      EXPECT_EQ(fast.centres, plain.centres) << "d=" << d << " k=" << k;
      EXPECT_EQ(fast.iterations, plain.iterations) << "d=" << d << " k=" << k;
    }
  }
}

}  // namespace
}  // namespace autochroma::freespace
