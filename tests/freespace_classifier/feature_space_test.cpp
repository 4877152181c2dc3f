#include "freespace/classifier/feature_space.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "base/random.hpp"

namespace autochroma::freespace {
namespace {

TEST(FeatureSpace, ParsesAndNamesEverySpace) {
  for (FeatureSpace s :
       {FeatureSpace::kRgb, FeatureSpace::kNormalizedRgb, FeatureSpace::kHueSaturation}) {
    auto parsed = parseFeatureSpace(name(s));
    ASSERT_TRUE(parsed.ok()) << name(s);
    EXPECT_EQ(parsed.value(), s);
  }
  EXPECT_EQ(name(FeatureSpace::kNormalizedRgb), "nrgb");
  EXPECT_EQ(name(FeatureSpace::kHueSaturation), "hs");
}

TEST(FeatureSpace, ParseErrorNamesTheBadValue) {
  auto parsed = parseFeatureSpace("hsv");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.error().find("'hsv'"), std::string::npos) << parsed.error();
  EXPECT_FALSE(parseFeatureSpace("").ok());
  EXPECT_FALSE(parseFeatureSpace("RGB").ok());
}

TEST(FeatureSpace, NormalizedRgbIsEquation8ByHand) {
  // {10, 20, 30} * 255 / 60.
  const auto n = normalizedRgb({10, 20, 30});
  EXPECT_DOUBLE_EQ(n[0], 42.5);
  EXPECT_DOUBLE_EQ(n[1], 85.0);
  EXPECT_DOUBLE_EQ(n[2], 127.5);
  // Greys of any intensity, and black by definition, go to the achromatic point.
  for (Rgb grey : {Rgb{0, 0, 0}, Rgb{1, 1, 1}, Rgb{128, 128, 128}, Rgb{255, 255, 255}}) {
    const auto g = normalizedRgb(grey);
    EXPECT_DOUBLE_EQ(g[0], 85.0);
    EXPECT_DOUBLE_EQ(g[1], 85.0);
    EXPECT_DOUBLE_EQ(g[2], 85.0);
  }
  // Intensity invariance: a colour and its half-bright version agree.
  const auto bright = normalizedRgb({200, 100, 50});
  const auto dim = normalizedRgb({100, 50, 25});
  for (size_t i = 0; i < 3; ++i)
    EXPECT_DOUBLE_EQ(bright[i], dim[i]);
  const auto pure = normalizedRgb({0, 0, 7});
  EXPECT_DOUBLE_EQ(pure[2], 255.0);
}

TEST(FeatureSpace, HueSaturationByHand) {
  struct Case {
    Rgb rgb;
    double hue;
    double saturation;
  };
  const Case cases[] = {
      {{255, 0, 0}, 0.0, 1.0},
      {{0, 255, 0}, 1.0 / 3.0, 1.0},
      {{0, 0, 255}, 2.0 / 3.0, 1.0},
      {{255, 255, 0}, 1.0 / 6.0, 1.0},
      {{255, 0, 255}, 5.0 / 6.0, 1.0},  // magenta, 300 degrees
      // max r = 200, min g = 100: sixths = (100 - 150) / 100 + 6 = 5.5.
      {{200, 100, 150}, 5.5 / 6.0, 0.5},
      // max r = 255, min b = 0: sixths = 128 / 255.
      {{255, 128, 0}, 128.0 / 255.0 / 6.0, 1.0},
      // max b = 200, min r = 50: sixths = 4 + (50 - 100) / 150.
      {{50, 100, 200}, (4.0 - 1.0 / 3.0) / 6.0, 0.75},
      {{77, 77, 77}, 0.0, 0.0},
      {{0, 0, 0}, 0.0, 0.0},
  };
  for (const Case& c : cases) {
    const HueSaturation hs = hueSaturation(c.rgb);
    EXPECT_NEAR(hs.hue, c.hue, 1e-12) << int(c.rgb.r) << "," << int(c.rgb.g) << "," << int(c.rgb.b);
    EXPECT_NEAR(hs.saturation, c.saturation, 1e-12);
  }
}

TEST(FeatureSpace, DimensionsFollowThePaper) {
  EXPECT_EQ(histogramDims(FeatureSpace::kRgb), 3);
  EXPECT_EQ(histogramDims(FeatureSpace::kNormalizedRgb), 3);  // keeps three, uses a plane
  EXPECT_EQ(histogramDims(FeatureSpace::kHueSaturation), 2);
  EXPECT_EQ(gmmDims(FeatureSpace::kRgb), 3);
  EXPECT_EQ(gmmDims(FeatureSpace::kNormalizedRgb), 2);  // r_norm, g_norm
  EXPECT_EQ(gmmDims(FeatureSpace::kHueSaturation), 2);
}

TEST(FeatureSpace, FeaturesByHand) {
  const Feature rgb = histogramFeature(FeatureSpace::kRgb, {51, 102, 255});
  EXPECT_DOUBLE_EQ(rgb[0], 0.2);
  EXPECT_DOUBLE_EQ(rgb[1], 0.4);
  EXPECT_DOUBLE_EQ(rgb[2], 1.0);
  const Feature nh = histogramFeature(FeatureSpace::kNormalizedRgb, {10, 20, 30});
  EXPECT_DOUBLE_EQ(nh[0], 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(nh[1], 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(nh[2], 0.5);
  const Feature ng = gmmFeature(FeatureSpace::kNormalizedRgb, {10, 20, 30});
  EXPECT_DOUBLE_EQ(ng[0], 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(ng[1], 1.0 / 3.0);
  const Feature hh = histogramFeature(FeatureSpace::kHueSaturation, {200, 100, 150});
  EXPECT_NEAR(hh[0], 5.5 / 6.0, 1e-12);
  EXPECT_NEAR(hh[1], 0.5, 1e-12);
  // The GMM's disc: red at angle 0, green at 120 degrees, greys at the centre.
  const Feature red = gmmFeature(FeatureSpace::kHueSaturation, {255, 0, 0});
  EXPECT_NEAR(red[0], 1.0, 1e-12);
  EXPECT_NEAR(red[1], 0.5, 1e-12);
  const Feature green = gmmFeature(FeatureSpace::kHueSaturation, {0, 255, 0});
  EXPECT_NEAR(green[0], 0.25, 1e-12);
  EXPECT_NEAR(green[1], 0.5 + 0.5 * std::sin(2.0 * std::numbers::pi / 3.0), 1e-12);
  const Feature grey = gmmFeature(FeatureSpace::kHueSaturation, {90, 90, 90});
  EXPECT_DOUBLE_EQ(grey[0], 0.5);
  EXPECT_DOUBLE_EQ(grey[1], 0.5);
}

TEST(FeatureSpace, HueSeamIsContinuousForTheGmmAndWrapsForTheHistogram) {
  // Just below and just above red's hue 0: far apart as hue, close on the disc.
  const Rgb below{255, 0, 3};
  const Rgb above{255, 3, 0};
  EXPECT_GT(hueSaturation(below).hue, 0.99);
  EXPECT_LT(hueSaturation(above).hue, 0.01);
  const Feature a = gmmFeature(FeatureSpace::kHueSaturation, below);
  const Feature b = gmmFeature(FeatureSpace::kHueSaturation, above);
  EXPECT_LT(std::hypot(a[0] - b[0], a[1] - b[1]), 0.02);
}

TEST(FeatureSpace, EveryFeatureIsInTheUnitInterval) {
  base::Random rng(3);
  for (int i = 0; i < 20000; ++i) {
    const Rgb p{static_cast<uint8_t>(rng.below(256)), static_cast<uint8_t>(rng.below(256)),
                static_cast<uint8_t>(rng.below(256))};
    for (FeatureSpace s :
         {FeatureSpace::kRgb, FeatureSpace::kNormalizedRgb, FeatureSpace::kHueSaturation}) {
      const Feature h = histogramFeature(s, p);
      const Feature g = gmmFeature(s, p);
      for (size_t d = 0; d < 3; ++d) {
        ASSERT_GE(h[d], 0.0);
        ASSERT_LE(h[d], 1.0);
        ASSERT_GE(g[d], 0.0);
        ASSERT_LE(g[d], 1.0);
      }
      ASSERT_LT(hueSaturation(p).hue, 1.0);
    }
  }
}

}  // namespace
}  // namespace autochroma::freespace
