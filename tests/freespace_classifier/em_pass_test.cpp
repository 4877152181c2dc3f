// The fused E-step and M-step sums (em_pass.hpp) against a straightforward
// reference: per sample, every component's density from Σ⁻¹ and log |Σ|,
// std::exp, and the weighted sums accumulated one sample at a time.
#include "freespace/classifier/em_pass.hpp"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <limits>
#include <numbers>

#include "base/random.hpp"
#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

struct Reference {
  double log_likelihood = 0.0;
  Eigen::MatrixXd sums;
};

Reference referenceEStep(const GaussianMixture& m, const SampleMatrix& x,
                         const Eigen::VectorXd& centre) {
  const Eigen::Index d = x.rows();
  const int k = m.components();
  Reference ref;
  ref.sums = Eigen::MatrixXd::Zero(momentRows(d), k);
  std::vector<Eigen::MatrixXd> precision;
  std::vector<double> log_norm;
  for (int c = 0; c < k; ++c) {
    const Eigen::MatrixXd& cov = m.covariances()[static_cast<size_t>(c)];
    const Eigen::LLT<Eigen::MatrixXd> llt(cov);
    precision.push_back(llt.solve(Eigen::MatrixXd::Identity(d, d)));
    const double log_det = 2.0 * Eigen::MatrixXd(llt.matrixL()).diagonal().array().log().sum();
    log_norm.push_back(std::log(m.weights()[c]) - 0.5 * log_det -
                       0.5 * static_cast<double>(d) * std::log(2.0 * std::numbers::pi));
  }
  for (Eigen::Index n = 0; n < x.cols(); ++n) {
    const Eigen::VectorXd xn = x.col(n);
    std::vector<double> l(static_cast<size_t>(k));
    double max = -std::numeric_limits<double>::infinity();
    for (int c = 0; c < k; ++c) {
      const Eigen::VectorXd diff = xn - m.means().col(c);
      l[static_cast<size_t>(c)] = log_norm[static_cast<size_t>(c)] -
                                  0.5 * diff.dot(precision[static_cast<size_t>(c)] * diff);
      max = std::max(max, l[static_cast<size_t>(c)]);
    }
    double s = 0.0;
    for (double v : l)
      s += std::exp(v - max);
    ref.log_likelihood += max + std::log(s);
    const Eigen::VectorXd y = xn - centre;
    for (int c = 0; c < k; ++c) {
      const double r = std::exp(l[static_cast<size_t>(c)] - max) / s;
      ref.sums(0, c) += r;
      Eigen::Index row = 1 + d;
      for (Eigen::Index a = 0; a < d; ++a) {
        ref.sums(1 + a, c) += r * y[a];
        for (Eigen::Index b = a; b < d; ++b)
          ref.sums(row++, c) += r * y[a] * y[b];
      }
    }
  }
  return ref;
}

// K components spread over the samples, with correlated covariances; the
// last has weight 0 when `dead` (a component that lost all its samples).
GaussianMixture mixture(int d, int k, bool dead, base::Random& rng) {
  Eigen::VectorXd w(k);
  Eigen::MatrixXd mu(d, k);
  std::vector<Eigen::MatrixXd> covs;
  for (int c = 0; c < k; ++c) {
    w[c] = 0.5 + rng.uniform();
    for (int i = 0; i < d; ++i)
      mu(i, c) = 0.2 + 0.6 * rng.uniform();
    Eigen::MatrixXd a(d, d);
    for (Eigen::Index i = 0; i < a.size(); ++i)
      a.data()[i] = 0.05 * rng.normal();
    covs.push_back(a * a.transpose() + 1e-4 * Eigen::MatrixXd::Identity(d, d));
  }
  if (dead) w[k - 1] = 0.0;
  w /= w.sum();
  return GaussianMixture::fromParameters(w, mu, covs).value();
}

TEST(EmPass, AgreesWithAStraightforwardReference) {
  base::Random rng(21);
  for (int d = 1; d <= 3; ++d) {
    // 1 and 3: less than one set of lanes; 257: one sample past a block.
    for (Eigen::Index n : {1, 3, 257, 1000}) {
      for (int k : {1, 3, 8}) {
        const SampleMatrix x3 =
            testing::sampleMixture(testing::threeFloorColours(), static_cast<size_t>(n), rng);
        const SampleMatrix x = x3.topRows(d);
        const Eigen::VectorXd centre = x.rowwise().mean();
        const GaussianMixture m = mixture(d, k, k > 1, rng);
        EmPass pass(x, centre);
        Eigen::MatrixXd sums;
        const double ll = pass.eStep(m, sums);
        const Reference ref = referenceEStep(m, x, centre);
        const std::string what =
            "d=" + std::to_string(d) + " n=" + std::to_string(n) + " k=" + std::to_string(k);
        EXPECT_NEAR(ll, ref.log_likelihood, 1e-9 * std::abs(ref.log_likelihood) + 1e-9) << what;
        ASSERT_EQ(sums.rows(), ref.sums.rows()) << what;
        ASSERT_EQ(sums.cols(), ref.sums.cols()) << what;
        for (Eigen::Index c = 0; c < sums.cols(); ++c) {
          for (Eigen::Index r = 0; r < sums.rows(); ++r) {
            // Relative to the component's mass, which bounds every moment here.
            const double scale = std::max(1.0, std::abs(ref.sums(0, c)));
            EXPECT_NEAR(sums(r, c), ref.sums(r, c), 1e-9 * scale) << what << " row " << r;
          }
        }
        // The responsibilities of each sample sum to one.
        EXPECT_NEAR(sums.row(0).sum(), static_cast<double>(n), 1e-9 * static_cast<double>(n));
      }
    }
  }
}

TEST(EmPass, HardSumsAreEachClustersMoments) {
  base::Random rng(22);
  const SampleMatrix x = testing::sampleMixture(testing::threeFloorColours(), 500, rng);
  const Eigen::VectorXd centre = x.rowwise().mean();
  std::vector<int> labels;
  for (Eigen::Index n = 0; n < x.cols(); ++n)
    labels.push_back(static_cast<int>(rng.below(4)));
  const EmPass pass(x, centre);
  const Eigen::MatrixXd sums = pass.hardSums(labels, 4);
  ASSERT_EQ(sums.rows(), momentRows(3));
  for (int c = 0; c < 4; ++c) {
    Eigen::VectorXd want = Eigen::VectorXd::Zero(momentRows(3));
    for (Eigen::Index n = 0; n < x.cols(); ++n) {
      if (labels[static_cast<size_t>(n)] != c) continue;
      const Eigen::Vector3d y = x.col(n) - centre;
      want[0] += 1.0;
      want.segment(1, 3) += y;
      Eigen::Index row = 4;
      for (int a = 0; a < 3; ++a) {
        for (int b = a; b < 3; ++b)
          want[row++] += y[a] * y[b];
      }
    }
    EXPECT_LT((sums.col(c) - want).cwiseAbs().maxCoeff(), 1e-12) << c;
  }
}

TEST(EmPass, FarSamplesGiveFiniteResponsibilities) {
  // Thousands of nats from every component: the column maximum keeps the
  // exponentials from underflowing to 0/0.
  SampleMatrix x(1, 2);
  x << 40.0, -35.0;
  Eigen::VectorXd w(2);
  w << 0.5, 0.5;
  Eigen::MatrixXd mu(1, 2);
  mu << 0.0, 1.0;
  const Eigen::MatrixXd var = 1e-3 * Eigen::MatrixXd::Identity(1, 1);
  const GaussianMixture m = GaussianMixture::fromParameters(w, mu, {var, var}).value();
  EmPass pass(x, Eigen::VectorXd::Zero(1));
  Eigen::MatrixXd sums;
  const double ll = pass.eStep(m, sums);
  const Reference ref = referenceEStep(m, x, Eigen::VectorXd::Zero(1));
  EXPECT_TRUE(std::isfinite(ll));
  EXPECT_NEAR(ll, ref.log_likelihood, 1e-9 * std::abs(ref.log_likelihood));
  EXPECT_NEAR(sums(0, 0) + sums(0, 1), 2.0, 1e-12);
  EXPECT_NEAR(sums(0, 1), 1.0, 1e-12);  // x = 40 belongs to the mean at 1
}

}  // namespace
}  // namespace autochroma::freespace
