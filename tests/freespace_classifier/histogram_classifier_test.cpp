#include "freespace/classifier/histogram_classifier.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "base/random.hpp"
#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

Threshold theta(double t) {
  return Threshold::make(t).value();
}

TEST(HistogramClassifier, ProbabilitiesByHandOnATinySet) {
  // Two bins a channel: a channel value v goes to bin floor(v / 255 * 2).
  const Rgb pixels[] = {{0, 0, 0}, {10, 10, 10}, {200, 200, 200}, {255, 0, 0}};
  auto h = HistogramClassifier::train(FeatureSpace::kRgb, 2, pixels);
  ASSERT_TRUE(h.ok()) << h.error();
  EXPECT_EQ(h.value().total(), 4U);
  EXPECT_EQ(h.value().parameterCount(), 8U);
  EXPECT_EQ(h.value().binIndex({0, 0, 0}), 0U);
  EXPECT_EQ(h.value().binIndex({255, 0, 0}), 4U);      // (1, 0, 0)
  EXPECT_EQ(h.value().binIndex({200, 200, 200}), 7U);  // (1, 1, 1)
  const std::vector<uint32_t> expected{2, 0, 0, 0, 1, 0, 0, 1};
  EXPECT_EQ(h.value().counts(), expected);
  // Eq. 4.
  EXPECT_DOUBLE_EQ(h.value().probability({5, 5, 5}), 0.5);
  EXPECT_DOUBLE_EQ(h.value().probability({250, 250, 250}), 0.25);
  EXPECT_DOUBLE_EQ(h.value().probability({0, 255, 0}), 0.0);
  // Eq. 5, with >= at the boundary.
  EXPECT_TRUE(h.value().isFree({5, 5, 5}, theta(0.3)));
  EXPECT_FALSE(h.value().isFree({250, 250, 250}, theta(0.3)));
  EXPECT_TRUE(h.value().isFree({250, 250, 250}, theta(0.25)));
  EXPECT_FALSE(h.value().isFree({0, 255, 0}, theta(0.0 + 1e-9)));
  EXPECT_TRUE(h.value().isFree({0, 255, 0}, theta(0.0)));
}

TEST(HistogramClassifier, BinsNeedNotBePowersOfTwo) {
  // n = 3: floor(v / 255 * 3); 84 -> 0.988, 86 -> 1.01, 171 -> 2.01, 255 -> 3 -> last bin.
  const Rgb pixels[] = {{84, 86, 171}, {255, 255, 255}, {84, 86, 171}};
  auto h = HistogramClassifier::train(FeatureSpace::kRgb, 3, pixels);
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h.value().counts().size(), 27U);
  EXPECT_EQ(h.value().binIndex({84, 86, 171}), (0U * 3 + 1) * 3 + 2);
  EXPECT_EQ(h.value().binIndex({255, 255, 255}), 26U);
  EXPECT_DOUBLE_EQ(h.value().probability({80, 100, 200}), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(h.value().probability({254, 254, 254}), 1.0 / 3.0);

  // n = 7 and n = 12, the paper's best nrgb and rgb settings: every bin reachable.
  for (int n : {7, 12, 255}) {
    std::vector<Rgb> ramp;
    for (int v = 0; v < 256; ++v)
      ramp.push_back(Rgb{static_cast<uint8_t>(v), 0, 0});
    auto r = HistogramClassifier::train(FeatureSpace::kRgb, n, ramp);
    ASSERT_TRUE(r.ok());
    const auto nn = static_cast<size_t>(n);
    EXPECT_EQ(r.value().counts().size(), nn * nn * nn);
    int occupied = 0;
    uint32_t smallest = std::numeric_limits<uint32_t>::max();
    uint32_t largest = 0;
    for (uint32_t c : r.value().counts()) {
      if (c == 0) continue;
      ++occupied;
      smallest = std::min(smallest, c);
      largest = std::max(largest, c);
    }
    EXPECT_EQ(occupied, n);
    // Equal widths in [0, 1]: bin sizes differ by at most one value plus the closed end.
    EXPECT_LE(largest - smallest, 2U) << n;
  }
  // n = 256: every byte value its own bin.
  auto fine = HistogramClassifier::train(FeatureSpace::kRgb, 256, std::vector<Rgb>{{1, 2, 3}});
  ASSERT_TRUE(fine.ok());
  EXPECT_EQ(fine.value().binIndex({1, 2, 3}), (1U * 256 + 2) * 256 + 3);
  EXPECT_DOUBLE_EQ(fine.value().probability({1, 2, 3}), 1.0);
  EXPECT_DOUBLE_EQ(fine.value().probability({1, 2, 4}), 0.0);
  // n = 1: a single bin holding everything.
  auto one = HistogramClassifier::train(FeatureSpace::kRgb, 1, std::vector<Rgb>{{9, 9, 9}});
  ASSERT_TRUE(one.ok());
  EXPECT_DOUBLE_EQ(one.value().probability({200, 0, 90}), 1.0);
}

TEST(HistogramClassifier, HueSaturationHasTwoDimensions) {
  // (200, 100, 150): hue 5.5 / 6 -> bin 4 of 5, saturation 0.5 -> bin 2.
  auto h = HistogramClassifier::train(FeatureSpace::kHueSaturation, 5,
                                      std::vector<Rgb>{{200, 100, 150}, {100, 50, 75}});
  ASSERT_TRUE(h.ok());
  EXPECT_EQ(h.value().dims(), 2);
  EXPECT_EQ(h.value().counts().size(), 25U);
  EXPECT_EQ(h.value().binIndex({200, 100, 150}), 4U * 5 + 2);
  // Same hue and saturation at half the brightness: the same bin.
  EXPECT_DOUBLE_EQ(h.value().probability({200, 100, 150}), 1.0);
}

TEST(HistogramClassifier, NormalizedRgbUsesOnlyPartOfItsBins) {
  base::Random rng(5);
  std::vector<Rgb> pixels(20000);
  for (Rgb& p : pixels) {
    p = Rgb{static_cast<uint8_t>(rng.below(256)), static_cast<uint8_t>(rng.below(256)),
            static_cast<uint8_t>(rng.below(256))};
  }
  auto occupied = [&](FeatureSpace s) {
    auto h = HistogramClassifier::train(s, 12, pixels);
    return std::count_if(h.value().counts().begin(), h.value().counts().end(),
                         [](uint32_t c) { return c > 0; });
  };
  // Uniform pixels fill the RGB cube but only the r + g + b = 1 plane of nrgb.
  EXPECT_EQ(occupied(FeatureSpace::kRgb), 12 * 12 * 12);
  EXPECT_LT(occupied(FeatureSpace::kNormalizedRgb), 12 * 12 * 12 / 4);
}

TEST(HistogramClassifier, RefusesBadInput) {
  const std::vector<Rgb> one{{1, 2, 3}};
  for (int bins : {0, -1, 257}) {
    auto h = HistogramClassifier::train(FeatureSpace::kRgb, bins, one);
    ASSERT_FALSE(h.ok());
    EXPECT_NE(h.error().find("bins_per_channel"), std::string::npos) << h.error();
  }
  auto empty = HistogramClassifier::train(FeatureSpace::kRgb, 8, std::vector<Rgb>{});
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().find("free_pixels"), std::string::npos);
}

TEST(HistogramClassifier, RoundTripsThroughItsCounts) {
  base::Random rng(7);
  const auto pixels = testing::pixelCloud({90, 120, 60}, 12.0, 3000, rng);
  auto trained = HistogramClassifier::train(FeatureSpace::kNormalizedRgb, 7, pixels);
  ASSERT_TRUE(trained.ok());
  const HistogramClassifier& h = trained.value();
  auto reloaded = HistogramClassifier::fromCounts(h.space(), h.binsPerChannel(), h.counts());
  ASSERT_TRUE(reloaded.ok()) << reloaded.error();
  EXPECT_EQ(reloaded.value().total(), h.total());
  for (const Rgb& p : pixels)
    EXPECT_EQ(reloaded.value().probability(p), h.probability(p));
}

TEST(HistogramClassifier, FromCountsRefusesMalformedParameters) {
  auto size = HistogramClassifier::fromCounts(FeatureSpace::kRgb, 4, std::vector<uint32_t>(63, 1));
  ASSERT_FALSE(size.ok());
  EXPECT_NE(size.error().find("counts"), std::string::npos) << size.error();
  // hs is two-dimensional: 4^2 counts, not 4^3.
  EXPECT_TRUE(
      HistogramClassifier::fromCounts(FeatureSpace::kHueSaturation, 4, std::vector<uint32_t>(16, 1))
          .ok());
  auto zero = HistogramClassifier::fromCounts(FeatureSpace::kRgb, 2, std::vector<uint32_t>(8, 0));
  ASSERT_FALSE(zero.ok());
  EXPECT_NE(zero.error().find("counts"), std::string::npos);
  auto bins = HistogramClassifier::fromCounts(FeatureSpace::kRgb, 0, {});
  ASSERT_FALSE(bins.ok());
  EXPECT_NE(bins.error().find("bins_per_channel"), std::string::npos);
}

TEST(Threshold, RefusesValuesOutsideTheUnitInterval) {
  for (double bad : {-0.01, 1.01, std::nan(""), std::numeric_limits<double>::infinity()}) {
    auto t = Threshold::make(bad);
    ASSERT_FALSE(t.ok()) << bad;
    EXPECT_NE(t.error().find("theta"), std::string::npos);
  }
  EXPECT_NE(Threshold::make(2.0, "floor").error().find("floor"), std::string::npos);
  EXPECT_DOUBLE_EQ(Threshold::make(0.0).value().value(), 0.0);
  EXPECT_DOUBLE_EQ(Threshold::make(1.0).value().value(), 1.0);
}

}  // namespace
}  // namespace autochroma::freespace
