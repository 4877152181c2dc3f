#include "freespace/classifier/bic.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

TEST(Bic, PicksTheTrueNumberOfComponents) {
  base::Random rng(21);
  const SampleMatrix x = testing::sampleMixture(testing::threeFloorColours(), 6000, rng);
  auto choice = chooseComponentsByBic(x, 6, EmOptions{});
  ASSERT_TRUE(choice.ok()) << choice.error();
  EXPECT_EQ(choice.value().components, 3);
  ASSERT_EQ(choice.value().bic.size(), 6U);
  EXPECT_EQ(choice.value().fit.mixture.components(), 3);
  // The criterion falls steeply to 3, then rises with the extra parameters.
  EXPECT_GT(choice.value().bic[1], choice.value().bic[2]);
  EXPECT_LT(choice.value().bic[2], choice.value().bic[5]);
}

TEST(Bic, IsMinusTwoLogLikelihoodPlusPenalty) {
  base::Random rng(22);
  const SampleMatrix x = testing::sampleMixture(testing::threeFloorColours(), 2000, rng);
  EmOptions o;
  o.components = 2;
  auto fit = fitGaussianMixture(x, o);
  ASSERT_TRUE(fit.ok());
  const GaussianMixture& m = fit.value().mixture;
  const double expected = -2.0 * m.logDensities(x).sum() + 19.0 * std::log(2000.0);
  EXPECT_EQ(m.freeParameterCount(), 19U);  // 2 + 6 + 12 stored, less one weight
  EXPECT_NEAR(bic(m, x), expected, 1e-6);
  EXPECT_NEAR(bic(fit.value(), x.cols()), expected, 1e-6);
}

TEST(Bic, RefusesBadKMax) {
  base::Random rng(23);
  const SampleMatrix x = testing::sampleMixture(testing::threeFloorColours(), 5, rng);
  auto zero = chooseComponentsByBic(x, 0, EmOptions{});
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().find("k_max"), std::string::npos);
  auto many = chooseComponentsByBic(x, 6, EmOptions{});
  ASSERT_FALSE(many.ok());
  EXPECT_NE(many.error().find("k_max"), std::string::npos);
}

}  // namespace
}  // namespace autochroma::freespace
