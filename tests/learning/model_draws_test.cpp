// Draws from a learnt model, the map-health monitor's reference for a colour
// restored from a state directory: they must look like what it was learnt
// from, or a restored colour would be judged against the wrong pixels.
#include "learning/model_draws.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace autochroma::learning {
namespace {

TEST(ModelDraws, AGaussianGivesItsMeanAndSpread) {
  const auto g = vision::GaussianModel::fromParameters({120, 90, 160}, {25, 16, 9}, 1000);
  base::Random rng(3);
  const auto draws = drawFromModel(g, 20000, rng);
  ASSERT_EQ(draws.size(), 20000U);
  for (int k = 0; k < 3; ++k) {
    double sum = 0, sq = 0;
    for (const vision::Color3& c : draws) {
      sum += c[k];
      sq += static_cast<double>(c[k]) * c[k];
    }
    const double mean = sum / 20000.0;
    const double var = sq / 20000.0 - mean * mean;
    EXPECT_NEAR(mean, (std::array<double, 3>{120, 90, 160})[static_cast<size_t>(k)], 0.2);
    // Rounding to whole levels adds 1/12 to the variance.
    EXPECT_NEAR(var, (std::array<double, 3>{25, 16, 9})[static_cast<size_t>(k)] + 1.0 / 12, 0.6);
  }
}

TEST(ModelDraws, AHistogramGivesItsBinsInProportion) {
  vision::HistogramModel h({16, 16, 16});
  for (int i = 0; i < 300; ++i)
    h.add(vision::Color3{{40, 100, 200}});
  for (int i = 0; i < 100; ++i)
    h.add(vision::Color3{{200, 30, 60}});
  base::Random rng(5);
  const auto draws = drawFromModel(h, 8000, rng);
  ASSERT_EQ(draws.size(), 8000U);
  int first = 0;
  for (const vision::Color3& c : draws) {
    const uint32_t bin = h.binIndex(c);
    ASSERT_TRUE(bin == h.binIndex(vision::Color3{{40, 100, 200}}) ||
                bin == h.binIndex(vision::Color3{{200, 30, 60}}))
        << int{c[0]} << " " << int{c[1]} << " " << int{c[2]} << " is in no occupied bin";
    first += bin == h.binIndex(vision::Color3{{40, 100, 200}}) ? 1 : 0;
  }
  EXPECT_NEAR(first / 8000.0, 0.75, 0.02);
}

TEST(ModelDraws, NoModelGivesNothing) {
  base::Random rng(1);
  EXPECT_TRUE(drawFromModel(vision::ColorModel{}, 100, rng).empty());
  EXPECT_TRUE(drawFromModel(vision::HistogramModel{}, 100, rng).empty());
}

}  // namespace
}  // namespace autochroma::learning
