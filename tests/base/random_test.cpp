#include "base/random.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace autochroma::base {
namespace {

std::vector<uint64_t> firstWords(uint64_t seed, size_t n) {
  Random random(seed);
  std::vector<uint64_t> out(n);
  for (uint64_t& w : out)
    w = random.next();
  return out;
}

TEST(Random, SameSeedSameSequence) {
  EXPECT_EQ(firstWords(7, 1000), firstWords(7, 1000));
  // Every distribution is a function of the words alone.
  Random a(123);
  Random b(123);
  for (int i = 0; i < 1000; ++i) {
    ASSERT_EQ(a.below(1000), b.below(1000));
    ASSERT_EQ(a.uniform(), b.uniform());
    ASSERT_EQ(a.normal(), b.normal());
  }
}

TEST(Random, ReseedRestartsTheSequence) {
  Random random(99);
  const uint64_t first = random.next();
  random.normal();  // leaves a spare normal behind
  random.reseed(99);
  EXPECT_EQ(random.next(), first);
  // The spare is discarded too: after reseeding, normal() matches a fresh generator.
  Random fresh(5);
  random.reseed(5);
  EXPECT_EQ(random.normal(), fresh.normal());
}

TEST(Random, DifferentSeedsDiffer) {
  const std::vector<uint64_t> a = firstWords(1, 64);
  const std::vector<uint64_t> b = firstWords(2, 64);
  const std::vector<uint64_t> zero = firstWords(0, 64);
  int equal_ab = 0;
  int equal_a0 = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    equal_ab += a[i] == b[i];
    equal_a0 += a[i] == zero[i];
  }
  EXPECT_EQ(equal_ab, 0);
  EXPECT_EQ(equal_a0, 0);
  // Seed 0 is not degenerate (xoshiro's all-zero state would return 0 forever).
  int zero_words = 0;
  for (uint64_t w : zero)
    zero_words += w == 0;
  EXPECT_EQ(zero_words, 0);
}

TEST(Random, GoldenValuesForSeed42) {
  // Pinned from the implementation (and checked against a separate xoshiro256** with
  // SplitMix64 seeding); a change here changes every seeded test and experiment.
  Random random(42);
  EXPECT_EQ(random.next(), 0x15780b2e0c2ec716ULL);
  EXPECT_EQ(random.next(), 0x6104d9866d113a7eULL);
  EXPECT_EQ(random.next(), 0xae17533239e499a1ULL);
  EXPECT_EQ(random.next(), 0xecb8ad4703b360a1ULL);

  // below(1000) = ((word >> 32) * 1000) >> 32 of the same words: 83, 378, 680, 924.
  Random b(42);
  EXPECT_EQ(b.below(1000), 83U);
  EXPECT_EQ(b.below(1000), 378U);
  EXPECT_EQ(b.below(1000), 680U);
  EXPECT_EQ(b.below(1000), 924U);

  // uniform() = (word >> 11) * 2^-53.
  Random u(42);
  EXPECT_DOUBLE_EQ(u.uniform(), 0.083862971059882163);
  EXPECT_DOUBLE_EQ(u.uniform(), 0.37898025066266861);

  // Polar method on u = 2 * 0.08386 - 1, v = 2 * 0.37898 - 1: the pair is (u, v) * scale.
  Random n(42);
  EXPECT_NEAR(n.normal(), -0.72621913824478568, 1e-14);
  EXPECT_NEAR(n.normal(), -0.21119691823195985, 1e-14);
  EXPECT_NEAR(n.normal(), 0.22162270150359331, 1e-14);
}

TEST(Random, BelowStaysInRange) {
  Random random(2);
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(random.below(1), 0U);
  for (uint32_t bound : {2U, 7U, 10U, 1000U, 65537U}) {
    uint32_t max_seen = 0;
    for (int i = 0; i < 20000; ++i) {
      const uint32_t v = random.below(bound);
      ASSERT_LT(v, bound);
      max_seen = std::max(max_seen, v);
    }
    // The top of the range is reached, so it is [0, bound) and not [0, bound - 1).
    if (bound <= 1000) {
      EXPECT_EQ(max_seen, bound - 1) << bound;
    }
  }
  const uint32_t big = std::numeric_limits<uint32_t>::max();
  for (int i = 0; i < 1000; ++i)
    ASSERT_LT(random.below(big), big);
}

TEST(Random, BelowIsRoughlyUniform) {
  // Chi-square over 10 buckets, 100000 draws: 9 degrees of freedom, mean 9; the 99.99th
  // percentile is about 33. A generous bound of 40 with a fixed seed is deterministic.
  Random random(12345);
  std::array<int, 10> buckets{};
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i)
    ++buckets[random.below(10)];
  const double expected = kDraws / 10.0;
  double chi2 = 0.0;
  for (int count : buckets)
    chi2 += (count - expected) * (count - expected) / expected;
  EXPECT_LT(chi2, 40.0);
  // And not suspiciously perfect (a counter would give chi2 = 0).
  EXPECT_GT(chi2, 0.0);
}

TEST(Random, UniformInHalfOpenUnitInterval) {
  Random random(77);
  double sum = 0.0;
  double lo = 1.0;
  double hi = 0.0;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = random.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  // Mean 1/2 with standard error sqrt(1/12 / 1e5) = 0.0009.
  EXPECT_NEAR(sum / kDraws, 0.5, 0.005);
  EXPECT_LT(lo, 0.001);
  EXPECT_GT(hi, 0.999);
}

TEST(Random, NormalHasZeroMeanAndUnitVariance) {
  Random random(4242);
  constexpr int kDraws = 100000;
  double sum = 0.0;
  double sum_sq = 0.0;
  int beyond_two_sigma = 0;
  for (int i = 0; i < kDraws; ++i) {
    const double x = random.normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum_sq += x * x;
    beyond_two_sigma += std::abs(x) > 2.0;
  }
  const double mean = sum / kDraws;
  const double variance = sum_sq / kDraws - mean * mean;
  // Standard errors: mean 1/sqrt(1e5) = 0.0032, variance sqrt(2/1e5) = 0.0045.
  EXPECT_NEAR(mean, 0.0, 0.02);
  EXPECT_NEAR(variance, 1.0, 0.02);
  // P(|x| > 2) = 0.0455 for a normal: a uniform with the same variance would give 0.
  EXPECT_NEAR(static_cast<double>(beyond_two_sigma) / kDraws, 0.0455, 0.005);
}

TEST(Random, NormalWithMeanAndSigma) {
  Random a(8);
  Random b(8);
  // normal(m, s) = m + s * normal().
  for (int i = 0; i < 100; ++i)
    ASSERT_DOUBLE_EQ(a.normal(120.0, 6.0), 120.0 + 6.0 * b.normal());
  Random random(9);
  double sum = 0.0;
  double sum_sq = 0.0;
  constexpr int kDraws = 100000;
  for (int i = 0; i < kDraws; ++i) {
    const double x = random.normal(50.0, 3.0);
    sum += x;
    sum_sq += x * x;
  }
  const double mean = sum / kDraws;
  EXPECT_NEAR(mean, 50.0, 0.06);                              // 3 * 0.02
  EXPECT_NEAR(sum_sq / kDraws - mean * mean, 9.0, 9 * 0.02);  // 9 * 0.02
}

}  // namespace
}  // namespace autochroma::base
