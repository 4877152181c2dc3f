// Algorithm 2 (seed 000): calibration under the null, power against two modes,
// and the pieces (bins, quantiles, KL) against hand-computed values.
#include "learning/goodness_of_fit.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace autochroma::learning {
namespace {

using vision::Color3;

uint8_t pixel(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// N pixels of an independent-channel Gaussian, rounded as a camera rounds.
std::vector<Color3> gaussianPixels(base::Random& rng, size_t n, std::array<double, 3> mean,
                                   std::array<double, 3> sigma) {
  std::vector<Color3> out(n);
  for (Color3& s : out) {
    for (size_t i = 0; i < 3; ++i)
      s.c[i] = pixel(rng.normal(mean[i], sigma[i]));
  }
  return out;
}

// Two equal modes `separation` sigmas apart along `channel`.
std::vector<Color3> twoModePixels(base::Random& rng, size_t n, int channel, double separation,
                                  double sigma) {
  std::vector<Color3> out(n);
  for (Color3& s : out) {
    const double offset = (rng.uniform() < 0.5 ? -0.5 : 0.5) * separation * sigma;
    for (int i = 0; i < 3; ++i) {
      const double mean = 110.0 + 10.0 * i + (i == channel ? offset : 0.0);
      s[i] = pixel(rng.normal(mean, sigma));
    }
  }
  return out;
}

TEST(GoodnessOfFit, InverseNormalCdfMatchesTables) {
  EXPECT_NEAR(inverseNormalCdf(0.5), 0.0, 1e-9);
  EXPECT_NEAR(inverseNormalCdf(0.975), 1.959963985, 1e-8);
  EXPECT_NEAR(inverseNormalCdf(1.0 / 3.0), -0.430727299, 1e-8);
  EXPECT_NEAR(inverseNormalCdf(0.8), 0.841621234, 1e-8);
}

TEST(GoodnessOfFit, SmoothedKlHandComputed) {
  // a = {3, 1}, b = {1, 3}, alpha = 1: p = {4/6, 2/6}, q = {2/6, 4/6}.
  // KL = 2/3 ln 2 + 1/3 ln(1/2) = 1/3 ln 2 = 0.231049.
  const std::array<uint32_t, 2> a{3, 1};
  const std::array<uint32_t, 2> b{1, 3};
  EXPECT_NEAR(smoothedKlDivergence(a, b, 1.0), std::log(2.0) / 3.0, 1e-12);
  EXPECT_DOUBLE_EQ(smoothedKlDivergence(a, a, 0.5), 0.0);
  // Empty cells stay finite thanks to the pseudocount.
  const std::array<uint32_t, 2> c{4, 0};
  const std::array<uint32_t, 2> d{0, 4};
  EXPECT_TRUE(std::isfinite(smoothedKlDivergence(c, d, 0.5)));
}

TEST(GoodnessOfFit, BinsPerChannelFollowTheSampleCount) {
  const GoodnessOfFit gof;
  EXPECT_EQ(gof.binsPerChannel(500), 3);         // cbrt(500 / 18) = 3.03
  EXPECT_EQ(gof.binsPerChannel(2000), 5);        // cbrt(111) = 4.8
  EXPECT_EQ(gof.binsPerChannel(10), 2);          // clamped below
  EXPECT_EQ(gof.binsPerChannel(10'000'000), 8);  // clamped above
}

TEST(GoodnessOfFit, BadBinParametersStayInRange) {
  GoodnessOfFitParams p;
  p.min_bins_per_channel = 0;
  p.max_bins_per_channel = 100;
  p.target_samples_per_cell = 0.0;
  EXPECT_EQ(GoodnessOfFit(p).binsPerChannel(500), 8);
  p.min_bins_per_channel = 9;
  p.max_bins_per_channel = 3;
  p.target_samples_per_cell = 18.0;
  EXPECT_EQ(GoodnessOfFit(p).binsPerChannel(500), 8);
  p.min_bins_per_channel = -5;
  p.max_bins_per_channel = -5;
  EXPECT_EQ(GoodnessOfFit(p).binsPerChannel(500), 2);
}

TEST(GoodnessOfFit, ReportsTheMaximumLikelihoodGaussian) {
  // Samples {10, 20, 30} on channel 0: mean 20, ML variance 200/3.
  std::vector<Color3> s{Color3{{10, 5, 7}}, Color3{{20, 5, 7}}, Color3{{30, 5, 7}}};
  base::Random rng(1);
  GoodnessOfFit gof;
  const GoodnessOfFitResult r = gof.test(s, rng);
  EXPECT_DOUBLE_EQ(r.mean[0], 20.0);
  EXPECT_DOUBLE_EQ(r.variance[0], 200.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.variance[1], 0.0);
}

TEST(GoodnessOfFit, ConstantColourIsAPerfectFit) {
  const std::vector<Color3> flat(400, Color3{{90, 100, 110}});
  base::Random rng(3);
  GoodnessOfFit gof;
  const GoodnessOfFitResult r = gof.test(flat, rng);
  EXPECT_DOUBLE_EQ(r.distance, 0.0);
  EXPECT_DOUBLE_EQ(r.p_value, 1.0);
}

TEST(GoodnessOfFit, TooFewSamplesRejectNothing) {
  base::Random rng(3);
  GoodnessOfFit gof;
  EXPECT_DOUBLE_EQ(gof.test({}, rng).p_value, 1.0);
  const std::vector<Color3> one(1, Color3{{1, 2, 3}});
  EXPECT_DOUBLE_EQ(gof.test(one, rng).p_value, 1.0);
}

TEST(GoodnessOfFit, SameSeedSameResult) {
  base::Random data_rng(11);
  const auto samples = twoModePixels(data_rng, 300, 1, 2.0, 5.0);
  GoodnessOfFit gof;
  base::Random a(99);
  base::Random b(99);
  const auto ra = gof.test(samples, a);
  const auto rb = gof.test(samples, b);
  EXPECT_EQ(ra.p_value, rb.p_value);
  EXPECT_EQ(ra.distance, rb.distance);
}

TEST(GoodnessOfFit, PValueCountsBootstrapDistancesAtLeastDist) {
  // p = (1 + #{Dist_i >= Dist}) / (1 + NumTrials): with 19 trials every
  // p-value is a multiple of 1/20, and never zero.
  GoodnessOfFitParams params;
  params.num_trials = 19;
  GoodnessOfFit gof(params);
  base::Random rng(5);
  for (int draw = 0; draw < 20; ++draw) {
    const auto samples = gaussianPixels(rng, 200, {100, 120, 140}, {4, 5, 6});
    const double p = gof.test(samples, rng).p_value;
    EXPECT_GE(p, 1.0 / 20.0);
    EXPECT_LE(p, 1.0);
    EXPECT_NEAR(p * 20.0, std::round(p * 20.0), 1e-9);
  }
}

// Under the null the p-values are about uniform. Algorithm 2 as specified is a
// little conservative: Estimated is drawn from the Gaussian fitted to Observed,
// so the two are closer than two fresh samples would be, and about 2.5 % (not
// 5 %) of Gaussian samples fall below 0.05 at N = 500; the p-values lean
// toward 1 (top decile ~19 %). 2000 draws keep the binomial noise on the
// fraction (0.0035) small against the band [0.02, 0.10].
TEST(GoodnessOfFit, CalibratedOnGaussianSamples) {
  GoodnessOfFit gof;
  base::Random rng(20061);
  const std::array<double, 4> sigmas{2.5, 5.0, 9.0, 15.0};
  constexpr int kDraws = 2000;
  int below_005 = 0;
  std::array<int, 10> deciles{};
  for (int d = 0; d < kDraws; ++d) {
    const double s = sigmas[static_cast<size_t>(d) % sigmas.size()];
    const auto samples =
        gaussianPixels(rng, 500, {120.0, 90.0 + d % 7, 150.0}, {s, 0.7 * s, 1.2 * s});
    const double p = gof.test(samples, rng).p_value;
    if (p < 0.05) ++below_005;
    ++deciles[static_cast<size_t>(std::min(9, static_cast<int>(p * 10)))];
  }
  const double fraction = static_cast<double>(below_005) / kDraws;
  EXPECT_GE(fraction, 0.02);
  EXPECT_LE(fraction, 0.10);
  for (int count : deciles) {
    EXPECT_GE(count, kDraws * 4 / 100) << "p-values far from uniform";
    EXPECT_LE(count, kDraws * 22 / 100) << "p-values far from uniform";
  }
}

// N = 2000 (B = 5); 1000 draws for the same reason as above.
TEST(GoodnessOfFit, CalibratedAtLargeSampleCounts) {
  GoodnessOfFit gof;
  base::Random rng(77);
  constexpr int kDraws = 1000;
  int below_005 = 0;
  for (int d = 0; d < kDraws; ++d) {
    const auto samples = gaussianPixels(rng, 2000, {60.0, 128.0, 128.0}, {6.0, 3.0, 4.0});
    if (gof.test(samples, rng).p_value < 0.05) ++below_005;
  }
  const double fraction = static_cast<double>(below_005) / kDraws;
  EXPECT_GE(fraction, 0.02);
  EXPECT_LE(fraction, 0.10);
}

class TwoModes : public ::testing::TestWithParam<int> {};

// Modes 4 sigma apart, N = 500: rejected at p < 0.05 in at least 95 % of draws,
// whichever channel carries the second mode.
TEST_P(TwoModes, RejectedAtN500) {
  GoodnessOfFit gof;
  base::Random rng(4242 + static_cast<uint64_t>(GetParam()));
  constexpr int kDraws = 200;
  int rejected = 0;
  for (int d = 0; d < kDraws; ++d) {
    const double sigma = (d % 2 == 0) ? 3.0 : 7.0;
    const auto samples = twoModePixels(rng, 500, GetParam(), 4.0, sigma);
    if (gof.test(samples, rng).p_value < 0.05) ++rejected;
  }
  EXPECT_GE(rejected, kDraws * 95 / 100);
}

INSTANTIATE_TEST_SUITE_P(EachChannel, TwoModes, ::testing::Values(0, 1, 2));

// Noise born in the sensor's RGB correlates the YCbCr channels. That is still
// one Gaussian blob, and must not be rejected for it (see the header).
TEST(GoodnessOfFit, CalibratedOnCorrelatedGaussianSamples) {
  GoodnessOfFit gof;
  base::Random rng(8);
  constexpr int kDraws = 1000;
  int below_005 = 0;
  for (int d = 0; d < kDraws; ++d) {
    std::vector<Color3> samples(500);
    for (Color3& s : samples) {
      const double shared = rng.normal();
      const double own = rng.normal();
      s[0] = pixel(120 + 8.0 * shared);
      s[1] = pixel(100 + 8.0 * (0.95 * shared + 0.31 * own));
      s[2] = pixel(140 + 6.0 * rng.normal());
    }
    if (gof.test(samples, rng).p_value < 0.05) ++below_005;
  }
  const double fraction = static_cast<double>(below_005) / kDraws;
  EXPECT_GE(fraction, 0.02);
  EXPECT_LE(fraction, 0.10);
}

TEST(GoodnessOfFit, ReportsTheCovariance) {
  // Channel 1 = channel 0 + 10: covariance equals the variance (200/3).
  std::vector<Color3> s{Color3{{10, 20, 7}}, Color3{{20, 30, 7}}, Color3{{30, 40, 7}}};
  base::Random rng(1);
  GoodnessOfFit gof;
  const GoodnessOfFitResult r = gof.test(s, rng);
  EXPECT_DOUBLE_EQ(r.covariance[0][1], 200.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.covariance[1][0], 200.0 / 3.0);
  EXPECT_DOUBLE_EQ(r.covariance[2][2], 0.0);
}

}  // namespace
}  // namespace autochroma::learning
