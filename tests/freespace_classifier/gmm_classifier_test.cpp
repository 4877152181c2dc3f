#include "freespace/classifier/gmm_classifier.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "freespace/classifier/histogram_classifier.hpp"
#include "freespace/classifier/metrics.hpp"
#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

constexpr Rgb kFloor{70, 140, 60};
constexpr Rgb kWall{170, 70, 90};

Threshold theta(double t) {
  return Threshold::make(t).value();
}

template <typename Classifier>
double fMeasure(const Classifier& c, double t, uint64_t seed) {
  base::Random rng(seed);
  Confusion counts;
  for (const Rgb& p : testing::pixelCloud(kFloor, 10.0, 5000, rng))
    counts.add(c.isFree(p, theta(t)), true);
  for (const Rgb& p : testing::pixelCloud(kWall, 10.0, 5000, rng))
    counts.add(c.isFree(p, theta(t)), false);
  return counts.f();
}

TEST(GmmClassifier, SeparatesTwoWellSeparatedClouds) {
  base::Random rng(31);
  const auto train = testing::pixelCloud(kFloor, 10.0, 5000, rng);
  for (FeatureSpace s :
       {FeatureSpace::kRgb, FeatureSpace::kNormalizedRgb, FeatureSpace::kHueSaturation}) {
    EmOptions o;
    o.components = 1;
    auto gmm = GmmClassifier::train(s, train, o);
    ASSERT_TRUE(gmm.ok()) << gmm.error();
    EXPECT_EQ(gmm.value().dims(), gmmDims(s));
    // A cell of the 3-D grid is 64 times smaller than one of the 2-D grid,
    // and so is its mass.
    const double t = gmmDims(s) == 3 ? 1e-5 : 1e-4;
    EXPECT_GT(fMeasure(gmm.value(), t, 32), 0.99) << name(s);
    auto hist = HistogramClassifier::train(s, 16, train);
    ASSERT_TRUE(hist.ok());
    EXPECT_GT(fMeasure(hist.value(), 1e-4, 32), 0.99) << name(s);
  }
}

TEST(GmmClassifier, ProbabilityIsTheMassOfA64CellGrid) {
  base::Random rng(33);
  auto gmm = GmmClassifier::train(FeatureSpace::kRgb, testing::pixelCloud(kFloor, 20.0, 4000, rng),
                                  EmOptions{});
  ASSERT_TRUE(gmm.ok());
  EXPECT_DOUBLE_EQ(gmm.value().cellVolume(), 1.0 / (64.0 * 64.0 * 64.0));
  // Density at every cell centre times the cell volume sums to the mixture's
  // whole mass, 1, for a Gaussian well inside the unit cube.
  double mass = 0.0;
  for (int i = 0; i < 64; ++i) {
    for (int j = 0; j < 64; ++j) {
      for (int k = 0; k < 64; ++k) {
        const double f[3] = {(i + 0.5) / 64, (j + 0.5) / 64, (k + 0.5) / 64};
        mass += gmm.value().mixture().density(f) * gmm.value().cellVolume();
      }
    }
  }
  EXPECT_NEAR(mass, 1.0, 3e-3);  // less the little outside the cube
  // So its Θ means what the histogram's does: at 64 bins a channel the two
  // give the same order of probability at the floor colour.
  auto hist = HistogramClassifier::train(FeatureSpace::kRgb, 64,
                                         testing::pixelCloud(kFloor, 20.0, 200000, rng));
  const double ratio = gmm.value().probability(kFloor) / hist.value().probability(kFloor);
  EXPECT_GT(ratio, 0.7);
  EXPECT_LT(ratio, 1.4);
  // Two-dimensional spaces have 64^2 cells.
  auto nrgb = GmmClassifier::train(FeatureSpace::kNormalizedRgb,
                                   testing::pixelCloud(kFloor, 20.0, 1000, rng), EmOptions{});
  EXPECT_DOUBLE_EQ(nrgb.value().cellVolume(), 1.0 / (64.0 * 64.0));
}

TEST(GmmClassifier, ProbabilityStaysAtMostOneForANarrowComponent) {
  const std::vector<Rgb> flat(1000, kFloor);
  auto gmm = GmmClassifier::train(FeatureSpace::kRgb, flat, EmOptions{});
  ASSERT_TRUE(gmm.ok()) << gmm.error();
  EXPECT_EQ(gmm.value().probability(kFloor), 1.0);
  EXPECT_TRUE(gmm.value().isFree(kFloor, theta(1.0)));
  EXPECT_LT(gmm.value().probability(kWall), 1e-12);
}

TEST(GmmClassifier, RoundTripsThroughItsParameters) {
  base::Random rng(34);
  EmOptions o;
  o.components = 2;
  auto trained = GmmClassifier::train(FeatureSpace::kHueSaturation,
                                      testing::pixelCloud(kFloor, 15, 3000, rng), o);
  ASSERT_TRUE(trained.ok());
  const GaussianMixture& m = trained.value().mixture();
  auto mixture = GaussianMixture::fromParameters(m.weights(), m.means(), m.covariances());
  ASSERT_TRUE(mixture.ok()) << mixture.error();
  auto reloaded = GmmClassifier::fromMixture(trained.value().space(), std::move(mixture).value());
  ASSERT_TRUE(reloaded.ok());
  EXPECT_EQ(reloaded.value().parameterCount(), 2U + 4U + 6U);
  for (const Rgb& p : testing::pixelCloud(kFloor, 30, 500, rng))
    EXPECT_DOUBLE_EQ(reloaded.value().probability(p), trained.value().probability(p));
}

TEST(GmmClassifier, RefusesBadInput) {
  auto empty = GmmClassifier::train(FeatureSpace::kRgb, std::vector<Rgb>{}, EmOptions{});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().find("free_pixels"), std::string::npos);
  EmOptions o;
  o.components = 4;
  auto few = GmmClassifier::train(FeatureSpace::kRgb, std::vector<Rgb>(3, kFloor), o);
  ASSERT_FALSE(few.ok());
  EXPECT_NE(few.error().find("components"), std::string::npos) << few.error();
  // A 3-D mixture cannot serve the 2-D nrgb space.
  Eigen::VectorXd w(1);
  w << 1.0;
  auto m3 = GaussianMixture::fromParameters(w, Eigen::MatrixXd::Zero(3, 1),
                                            {Eigen::MatrixXd::Identity(3, 3)});
  auto wrong = GmmClassifier::fromMixture(FeatureSpace::kNormalizedRgb, std::move(m3).value());
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().find("mixture"), std::string::npos);
}

TEST(GmmClassifier, TrainsByBic) {
  base::Random rng(35);
  auto pixels = testing::pixelCloud(kFloor, 6.0, 3000, rng);
  const auto second = testing::pixelCloud(Rgb{200, 190, 60}, 6.0, 3000, rng);
  pixels.insert(pixels.end(), second.begin(), second.end());
  auto gmm = GmmClassifier::trainByBic(FeatureSpace::kRgb, pixels, 4, EmOptions{});
  ASSERT_TRUE(gmm.ok()) << gmm.error();
  EXPECT_EQ(gmm.value().mixture().components(), 2);
}

}  // namespace
}  // namespace autochroma::freespace
