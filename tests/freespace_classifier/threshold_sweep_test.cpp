#include "freespace/classifier/threshold_sweep.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "base/random.hpp"

namespace autochroma::freespace {
namespace {

TEST(ThresholdSweep, KnownSweepByHand) {
  const std::vector<float> p{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  const std::vector<uint8_t> truth{0, 0, 1, 0, 1, 1};
  const std::vector<double> thetas{0.35, 0.0, 0.55, 1.0, 0.5};  // any order
  auto sweep = sweepThresholds(p, truth, {}, thetas);
  ASSERT_TRUE(sweep.ok()) << sweep.error();
  const auto& s = sweep.value();
  ASSERT_EQ(s.size(), thetas.size());
  EXPECT_EQ(s[0].theta, 0.35);
  EXPECT_EQ(s[0].counts, (Confusion{2, 1, 1, 2}));  // free: 0.4, 0.5, 0.6
  EXPECT_DOUBLE_EQ(s[0].f(), 2.0 / 3.0);
  EXPECT_EQ(s[1].counts, (Confusion{3, 3, 0, 0}));  // everything
  EXPECT_DOUBLE_EQ(s[1].f(), 2.0 / 3.0);
  EXPECT_EQ(s[2].counts, (Confusion{1, 0, 2, 3}));  // 0.6 only
  EXPECT_DOUBLE_EQ(s[2].f(), 0.5);
  EXPECT_EQ(s[3].counts, (Confusion{0, 0, 3, 3}));  // nothing
  EXPECT_DOUBLE_EQ(s[3].f(), 0.0);
  EXPECT_EQ(s[4].counts, (Confusion{2, 0, 1, 3}));  // 0.5 itself counts (>=)
  EXPECT_DOUBLE_EQ(s[4].f(), 0.8);
}

TEST(ThresholdSweep, EqualsRescanningPerTheta) {
  base::Random rng(51);
  const size_t n = 20000;
  std::vector<float> p(n);
  std::vector<uint8_t> truth(n);
  std::vector<uint8_t> dont_care(n);
  for (size_t i = 0; i < n; ++i) {
    truth[i] = rng.uniform() < 0.4;
    // Free pixels score higher, with overlap; some probabilities repeat exactly.
    const double x = truth[i] ? rng.uniform() : rng.uniform() * 0.6;
    p[i] = static_cast<float>(std::round(x * 1000.0) / 1000.0 * 0.1);
    dont_care[i] = rng.uniform() < 0.1;
  }
  auto thetas = logSpace(1e-4, 0.1, 41);
  ASSERT_TRUE(thetas.ok());
  thetas.value().push_back(0.05f);  // exactly a probability value
  auto sweep = sweepThresholds(p, truth, dont_care, thetas.value());
  ASSERT_TRUE(sweep.ok());
  for (size_t t = 0; t < thetas.value().size(); ++t) {
    Confusion c;
    for (size_t i = 0; i < n; ++i) {
      if (!dont_care[i]) c.add(p[i] >= thetas.value()[t], truth[i] != 0);
    }
    ASSERT_EQ(sweep.value()[t].counts, c) << thetas.value()[t];
  }
}

TEST(ThresholdSweep, RefusesBadInput) {
  const std::vector<float> p{0.5f, 0.5f};
  const std::vector<uint8_t> truth{1, 0};
  const std::vector<double> bad{0.1, 1.5};
  auto s = sweepThresholds(p, truth, {}, bad);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("thetas[1]"), std::string::npos) << s.error();
  const std::vector<double> ok{0.1};
  EXPECT_FALSE(sweepThresholds(p, std::vector<uint8_t>{1}, {}, ok).ok());
  EXPECT_FALSE(sweepThresholds(p, truth, std::vector<uint8_t>{0}, ok).ok());
  EXPECT_FALSE(sweepThresholds(p, truth, {}, {}).ok());
}

TEST(ThresholdSweep, NanProbabilityIsNeverFree) {
  const std::vector<float> p{std::nanf("")};
  const std::vector<uint8_t> truth{1};
  const std::vector<double> thetas{0.0};
  auto s = sweepThresholds(p, truth, {}, thetas);
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s.value()[0].counts, (Confusion{0, 0, 1, 0}));
}

TEST(CountedThresholdSweep, EqualsTheSweepOfThePixelsItCounts) {
  // 300 pixels of 20 distinct probabilities: grouping them by probability
  // with counts must give the same confusion at every Θ.
  base::Random random(7);
  std::vector<float> p, distinct;
  std::vector<uint8_t> truth;
  std::vector<uint32_t> free_count(20, 0), other_count(20, 0);
  for (int k = 0; k < 20; ++k)
    distinct.push_back(static_cast<float>(random.uniform()));
  distinct[3] = std::nanf("");
  for (int i = 0; i < 300; ++i) {
    const auto k = static_cast<size_t>(random.below(20));
    const bool free = random.uniform() < 0.6;
    p.push_back(distinct[k]);
    truth.push_back(free ? 1 : 0);
    ++(free ? free_count : other_count)[k];
  }
  const std::vector<double> thetas = {0.9, 0.01, 0.5, 0.2, 0.7};
  auto pixels = sweepThresholds(p, truth, {}, thetas);
  auto counted = sweepCountedThresholds(distinct, free_count, other_count, thetas);
  ASSERT_TRUE(pixels.ok()) << pixels.error();
  ASSERT_TRUE(counted.ok()) << counted.error();
  ASSERT_EQ(counted.value().size(), thetas.size());
  for (size_t j = 0; j < thetas.size(); ++j) {
    EXPECT_EQ(counted.value()[j].theta, thetas[j]);
    EXPECT_EQ(counted.value()[j].counts, pixels.value()[j].counts) << thetas[j];
  }
  EXPECT_EQ(counted.value()[0].counts.total(), 300U);
}

TEST(CountedThresholdSweep, RefusesCountsOfTheWrongSize) {
  const std::vector<float> p = {0.1F, 0.2F};
  const std::vector<uint32_t> two = {1, 2}, one = {1};
  auto a = sweepCountedThresholds(p, one, two, std::vector<double>{0.5});
  ASSERT_FALSE(a.ok());
  EXPECT_NE(a.error().find("free_count"), std::string::npos) << a.error();
  auto b = sweepCountedThresholds(p, two, one, std::vector<double>{0.5});
  ASSERT_FALSE(b.ok());
  EXPECT_NE(b.error().find("other_count"), std::string::npos) << b.error();
  auto c = sweepCountedThresholds(p, two, two, std::vector<double>{});
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.error().find("thetas"), std::string::npos) << c.error();
}

TEST(LogSpace, SpansDecades) {
  auto v = logSpace(1e-4, 1.0, 5);
  ASSERT_TRUE(v.ok());
  const double expected[] = {1e-4, 1e-3, 1e-2, 1e-1, 1.0};
  for (size_t i = 0; i < 5; ++i)
    EXPECT_NEAR(v.value()[i], expected[i], expected[i] * 1e-12);
  EXPECT_EQ(v.value().front(), 1e-4);
  EXPECT_EQ(v.value().back(), 1.0);
  EXPECT_EQ(logSpace(0.3, 0.9, 1).value(), std::vector<double>{0.3});
  EXPECT_NE(logSpace(0.0, 1.0, 3).error().find("lo"), std::string::npos);
  EXPECT_NE(logSpace(1e-3, -1.0, 3).error().find("hi"), std::string::npos);
  EXPECT_NE(logSpace(1e-3, 1.0, 0).error().find("count"), std::string::npos);
}

}  // namespace
}  // namespace autochroma::freespace
