#include "vision/gaussian_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "base/random.hpp"

namespace autochroma::vision {
namespace {

Color3 rgb(int a, int b, int c) {
  return Color3{{static_cast<uint8_t>(a), static_cast<uint8_t>(b), static_cast<uint8_t>(c)}};
}

uint8_t clampToByte(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

std::vector<Color3> gaussianSamples(uint64_t seed, size_t n, const Vec3& mean, const Vec3& sigma) {
  base::Random random(seed);
  std::vector<Color3> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    out.push_back(Color3{{clampToByte(random.normal(mean[0], sigma[0])),
                          clampToByte(random.normal(mean[1], sigma[1])),
                          clampToByte(random.normal(mean[2], sigma[2]))}});
  }
  return out;
}

// The model of the hand-computed case: mean {100,120,140}, ML variance {4,9,16}.
// Two samples at mean -/+ sigma on every channel give exactly that:
// ch0 {98,102}, ch1 {117,123}, ch2 {136,144}.
GaussianModel handModel() {
  GaussianModel m;
  m.add(rgb(98, 117, 136));
  m.add(rgb(102, 123, 144));
  return m;
}

TEST(GaussianModel, EmptyModelHasZeroMeanAndFlooredVariance) {
  const GaussianModel m;
  EXPECT_EQ(m.count(), 0U);
  EXPECT_EQ(m.mean(), (Vec3{0.0, 0.0, 0.0}));
  EXPECT_EQ(m.variance(), (Vec3{1.0, 1.0, 1.0}));
  EXPECT_EQ(m.sigma(), (Vec3{1.0, 1.0, 1.0}));
}

TEST(GaussianModel, WelfordMatchesTwoPassOnManySamples) {
  const std::vector<Color3> samples =
      gaussianSamples(20240601, 20000, Vec3{60.0, 128.0, 200.0}, Vec3{4.0, 10.0, 25.0});
  GaussianModel m;
  for (const Color3& s : samples)
    m.add(s);
  ASSERT_EQ(m.count(), samples.size());

  // Two-pass reference in long double: mean, then mean squared deviation (divide by n).
  for (int ch = 0; ch < 3; ++ch) {
    long double sum = 0.0L;
    for (const Color3& s : samples)
      sum += s[ch];
    const long double mean = sum / static_cast<long double>(samples.size());
    long double ss = 0.0L;
    for (const Color3& s : samples)
      ss += (s[ch] - mean) * (s[ch] - mean);
    const long double var = ss / static_cast<long double>(samples.size());

    const size_t i = static_cast<size_t>(ch);
    EXPECT_NEAR(m.mean()[i], static_cast<double>(mean), 1e-9) << "channel " << ch;
    EXPECT_NEAR(m.variance()[i], static_cast<double>(var), 1e-9 * static_cast<double>(var))
        << "channel " << ch;
    EXPECT_NEAR(m.sigma()[i], std::sqrt(static_cast<double>(var)), 1e-9) << "channel " << ch;
  }
  // And the samples really are spread as asked (sanity of the generator, loose).
  EXPECT_NEAR(m.mean()[1], 128.0, 0.5);
  EXPECT_NEAR(m.sigma()[2], 25.0, 1.0);
}

TEST(GaussianModel, BatchAddEqualsOneByOne) {
  const std::vector<Color3> samples =
      gaussianSamples(7, 1000, Vec3{30.0, 90.0, 150.0}, Vec3{3.0, 6.0, 9.0});
  GaussianModel one;
  for (const Color3& s : samples)
    one.add(s);
  GaussianModel batch;
  batch.add(std::span<const Color3>(samples).first(400));
  batch.add(std::span<const Color3>(samples).subspan(400));
  EXPECT_EQ(batch.count(), one.count());
  EXPECT_EQ(batch.mean(), one.mean());
  EXPECT_EQ(batch.variance(), one.variance());
}

TEST(GaussianModel, VarianceIsMaximumLikelihoodDividingByN) {
  // ch0 {10,14}: mean 12, squared deviations 4 + 4 = 8, / n=2 -> 4 (the n-1 estimate is 8)
  // ch1 {100,106}: mean 103, 9 + 9 = 18, / 2 -> 9
  // ch2 {0,8}: mean 4, 16 + 16 = 32, / 2 -> 16
  GaussianModel m;
  m.add(rgb(10, 100, 0));
  m.add(rgb(14, 106, 8));
  EXPECT_EQ(m.count(), 2U);
  EXPECT_DOUBLE_EQ(m.mean()[0], 12.0);
  EXPECT_DOUBLE_EQ(m.mean()[1], 103.0);
  EXPECT_DOUBLE_EQ(m.mean()[2], 4.0);
  EXPECT_DOUBLE_EQ(m.variance()[0], 4.0);
  EXPECT_DOUBLE_EQ(m.variance()[1], 9.0);
  EXPECT_DOUBLE_EQ(m.variance()[2], 16.0);
  EXPECT_DOUBLE_EQ(m.sigma()[2], 4.0);
}

TEST(GaussianModel, VarianceFloorForConstantSamples) {
  GaussianModel m;
  for (int i = 0; i < 50; ++i)
    m.add(rgb(200, 10, 255));
  EXPECT_EQ(m.mean(), (Vec3{200.0, 10.0, 255.0}));
  // True variance is 0; floored to kMinVariance so the density stays finite.
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(m.variance()[i], GaussianModel::kMinVariance);
    EXPECT_EQ(m.sigma()[i], 1.0);
  }
  EXPECT_TRUE(std::isfinite(m.logDensity(m.mean())));
  // Spread below the floor is floored too: {100,101} has ML variance 0.25 -> 1.
  GaussianModel small;
  small.add(rgb(100, 100, 100));
  small.add(rgb(101, 101, 101));
  EXPECT_DOUBLE_EQ(small.variance()[0], GaussianModel::kMinVariance);
}

TEST(GaussianModel, LogDensityHandCase) {
  const GaussianModel m = handModel();
  ASSERT_EQ(m.mean(), (Vec3{100.0, 120.0, 140.0}));
  ASSERT_EQ(m.variance(), (Vec3{4.0, 9.0, 16.0}));
  // Normaliser: -1.5 ln(2 pi) - 0.5 ln(4 * 9 * 16)
  //   = -1.5 * 1.8378770664 - 0.5 * ln(576) = -2.7568155996 - 3.1780538303 = -5.9348694300
  // i.e. -ln((2 pi)^(3/2) * 2 * 3 * 4) = -ln(15.7496099457 * 24) = -ln(377.9906387)
  EXPECT_NEAR(m.logNormalizer(), -5.934869429961964, 1e-12);
  EXPECT_NEAR(m.logNormalizer(), -std::log(std::pow(2.0 * std::numbers::pi, 1.5) * 24.0), 1e-12);
  // Point {102,117,144}: (2/2)^2 + (-3/3)^2 + (4/4)^2 = 3; log density = -5.93487 - 3/2.
  const Vec3 p{102.0, 117.0, 144.0};
  EXPECT_NEAR(m.logDensity(p), -7.434869429961964, 1e-12);
  // exp(-1.5) / 377.9906387 = 0.2231301601 / 377.9906387 = 5.903060481e-4
  EXPECT_NEAR(m.density(p), 5.903060481005537e-4, 1e-15);
  // At the mean: exp(normaliser) = 1 / 377.9906387 = 2.6455681e-3
  EXPECT_NEAR(m.density(m.mean()), 1.0 / 377.99063869734, 1e-12);
}

TEST(GaussianModel, DensityIntegratesToOne) {
  // With unit spacing the sum over integer points of a Gaussian with sigma >= 3 equals
  // its integral to far better than 1e-9 (Poisson summation: error ~ exp(-2 pi^2 sigma^2)).
  // Sum mean +- 8 sigma per axis; the mass outside is ~1e-15.
  const GaussianModel m =
      GaussianModel::fromParameters(Vec3{128.0, 100.0, 150.0}, Vec3{9.0, 16.0, 25.0}, 100);
  double sum = 0.0;
  for (int a = 128 - 24; a <= 128 + 24; ++a) {
    for (int b = 100 - 32; b <= 100 + 32; ++b) {
      for (int c = 150 - 40; c <= 150 + 40; ++c) {
        sum +=
            m.density(Vec3{static_cast<double>(a), static_cast<double>(b), static_cast<double>(c)});
      }
    }
  }
  EXPECT_NEAR(sum, 1.0, 1e-6);
}

TEST(GaussianModel, SigmaAndMahalanobisDistance) {
  const GaussianModel m = handModel();  // mean {100,120,140}, sigma {2,3,4}
  // {102,117,144}: |2|/2, |-3|/3, |4|/4 = {1,1,1}; Mahalanobis sqrt(3).
  const Vec3 d = m.sigmaDistance(Vec3{102.0, 117.0, 144.0});
  EXPECT_DOUBLE_EQ(d[0], 1.0);
  EXPECT_DOUBLE_EQ(d[1], 1.0);
  EXPECT_DOUBLE_EQ(d[2], 1.0);
  EXPECT_DOUBLE_EQ(m.mahalanobisDistance(Vec3{102.0, 117.0, 144.0}), std::sqrt(3.0));
  // {94,120,140}: |-6|/2 = 3 on channel 0 only; Mahalanobis 3.
  const Vec3 e = m.sigmaDistance(Vec3{94.0, 120.0, 140.0});
  EXPECT_DOUBLE_EQ(e[0], 3.0);
  EXPECT_DOUBLE_EQ(e[1], 0.0);
  EXPECT_DOUBLE_EQ(e[2], 0.0);
  EXPECT_DOUBLE_EQ(m.mahalanobisDistance(Vec3{94.0, 120.0, 140.0}), 3.0);
  // {103,126,132}: 3/2, 6/3, 8/4 = {1.5,2,2}; sqrt(2.25 + 4 + 4) = sqrt(10.25) = 3.2016
  const Vec3 f = m.sigmaDistance(Vec3{103.0, 126.0, 132.0});
  EXPECT_DOUBLE_EQ(f[0], 1.5);
  EXPECT_DOUBLE_EQ(f[1], 2.0);
  EXPECT_DOUBLE_EQ(f[2], 2.0);
  EXPECT_DOUBLE_EQ(m.mahalanobisDistance(Vec3{103.0, 126.0, 132.0}), std::sqrt(10.25));
  EXPECT_DOUBLE_EQ(m.mahalanobisDistance(m.mean()), 0.0);
}

TEST(GaussianModel, FromParametersRoundTrip) {
  const GaussianModel p =
      GaussianModel::fromParameters(Vec3{12.5, 200.25, 3.0}, Vec3{2.5, 30.0, 100.0}, 7);
  EXPECT_EQ(p.count(), 7U);
  EXPECT_EQ(p.mean(), (Vec3{12.5, 200.25, 3.0}));
  // m2 = variance * count, and variance() divides it back: 2.5 * 7 / 7 = 2.5 etc.
  EXPECT_DOUBLE_EQ(p.variance()[0], 2.5);
  EXPECT_DOUBLE_EQ(p.variance()[1], 30.0);
  EXPECT_DOUBLE_EQ(p.variance()[2], 100.0);

  // A learnt model rebuilt from its parameters scores every point the same and keeps
  // accumulating exactly as the original does.
  const std::vector<Color3> samples =
      gaussianSamples(99, 600, Vec3{80.0, 140.0, 60.0}, Vec3{5.0, 7.0, 3.0});
  GaussianModel learnt;
  learnt.add(std::span<const Color3>(samples).first(400));
  GaussianModel rebuilt =
      GaussianModel::fromParameters(learnt.mean(), learnt.variance(), learnt.count());
  const Vec3 probe{83.0, 131.0, 61.0};
  EXPECT_NEAR(rebuilt.logDensity(probe), learnt.logDensity(probe), 1e-12);
  learnt.add(std::span<const Color3>(samples).subspan(400));
  rebuilt.add(std::span<const Color3>(samples).subspan(400));
  EXPECT_EQ(rebuilt.count(), 600U);
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(rebuilt.mean()[i], learnt.mean()[i], 1e-12);
    EXPECT_NEAR(rebuilt.variance()[i], learnt.variance()[i], 1e-9);
  }
}

TEST(GaussianModel, FromParametersFloorsVariance) {
  const GaussianModel p =
      GaussianModel::fromParameters(Vec3{1.0, 2.0, 3.0}, Vec3{0.0, 0.5, 2.0}, 10);
  EXPECT_DOUBLE_EQ(p.variance()[0], GaussianModel::kMinVariance);
  EXPECT_DOUBLE_EQ(p.variance()[1], GaussianModel::kMinVariance);
  EXPECT_DOUBLE_EQ(p.variance()[2], 2.0);
}

TEST(GaussianModel, StorageBytesFitsOnTheRobot) {
  // count (8) + mean (24) + m2 (24) = 56 bytes.
  static_assert(GaussianModel::storageBytes() <= 64);
  EXPECT_LE(GaussianModel::storageBytes(), 64U);
  EXPECT_EQ(GaussianModel::storageBytes(), sizeof(GaussianModel));
}

TEST(GaussianModel, ToVec3) {
  EXPECT_EQ(toVec3(rgb(1, 128, 255)), (Vec3{1.0, 128.0, 255.0}));
}

}  // namespace
}  // namespace autochroma::vision
