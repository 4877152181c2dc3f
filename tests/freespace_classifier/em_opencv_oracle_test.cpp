// Our EM against OpenCV's cv::ml::EM (full covariances, its default k-means
// start) on the same samples: we must reach the same or a better
// log-likelihood per sample.
#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

#include "freespace/classifier/em_fit.hpp"
#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

cv::Mat toCv(const SampleMatrix& x) {
  cv::Mat m(static_cast<int>(x.cols()), static_cast<int>(x.rows()), CV_64F);
  for (int i = 0; i < m.rows; ++i) {
    for (int j = 0; j < m.cols; ++j)
      m.at<double>(i, j) = x(j, i);
  }
  return m;
}

struct OpenCvFit {
  double mean_log_likelihood;
  cv::Mat means;  // K x d
};

OpenCvFit openCvEm(const SampleMatrix& x, int k) {
  cv::theRNG().state = 0x12345678;  // OpenCV's k-means draws from the global RNG
  auto em = cv::ml::EM::create();
  em->setClustersNumber(k);
  em->setCovarianceMatrixType(cv::ml::EM::COV_MAT_GENERIC);
  cv::Mat log_likelihoods;
  EXPECT_TRUE(em->trainEM(toCv(x), log_likelihoods, cv::noArray(), cv::noArray()));
  return {cv::mean(log_likelihoods)[0], em->getMeans()};
}

TEST(EmVersusOpenCv, SameOrBetterLikelihoodOnAKnownMixture) {
  base::Random rng(11);
  const SampleMatrix x = testing::sampleMixture(testing::threeFloorColours(), 20000, rng);
  const OpenCvFit theirs = openCvEm(x, 3);
  EmOptions o;
  o.components = 3;
  auto ours = fitGaussianMixture(x, o);
  ASSERT_TRUE(ours.ok()) << ours.error();
  EXPECT_GE(ours.value().mean_log_likelihood, theirs.mean_log_likelihood - 1e-3)
      << "ours " << ours.value().mean_log_likelihood << " opencv " << theirs.mean_log_likelihood;
  // Both find the true means.
  const auto truth = testing::threeFloorColours();
  for (const auto& t : truth) {
    double ours_best = 1e9;
    double theirs_best = 1e9;
    for (int k = 0; k < 3; ++k) {
      ours_best = std::min(ours_best, (ours.value().mixture.means().col(k) - t.mean).norm());
      const Eigen::Vector3d m(theirs.means.at<double>(k, 0), theirs.means.at<double>(k, 1),
                              theirs.means.at<double>(k, 2));
      theirs_best = std::min(theirs_best, (m - t.mean).norm());
    }
    EXPECT_LT(ours_best, 0.005);
    EXPECT_LT(theirs_best, 0.005);
  }
}

TEST(EmVersusOpenCv, SameOrBetterWithMoreComponentsThanTheTruth) {
  base::Random rng(12);
  // OpenCV needs about 2 s per 10^4 samples at K = 5: keep the set small.
  const SampleMatrix x = testing::sampleMixture(testing::threeFloorColours(), 4000, rng);
  for (int k : {1, 5}) {
    const OpenCvFit theirs = openCvEm(x, k);
    EmOptions o;
    o.components = k;
    auto ours = fitGaussianMixture(x, o);
    ASSERT_TRUE(ours.ok());
    EXPECT_GE(ours.value().mean_log_likelihood, theirs.mean_log_likelihood - 1e-3)
        << "K=" << k << " ours " << ours.value().mean_log_likelihood << " opencv "
        << theirs.mean_log_likelihood;
    if (k == 1) {
      // A single Gaussian has one optimum: both must land on it.
      EXPECT_NEAR(ours.value().mean_log_likelihood, theirs.mean_log_likelihood, 1e-4);
    }
  }
}

TEST(EmVersusOpenCv, SameOrBetterInTwoDimensions) {
  base::Random rng(13);
  const SampleMatrix x3 = testing::sampleMixture(testing::threeFloorColours(), 10000, rng);
  const SampleMatrix x = x3.topRows(2);
  const OpenCvFit theirs = openCvEm(x, 3);
  EmOptions o;
  o.components = 3;
  auto ours = fitGaussianMixture(x, o);
  ASSERT_TRUE(ours.ok());
  EXPECT_GE(ours.value().mean_log_likelihood, theirs.mean_log_likelihood - 1e-3);
}

}  // namespace
}  // namespace autochroma::freespace
