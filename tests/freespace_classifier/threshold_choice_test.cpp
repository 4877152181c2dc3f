#include "freespace/classifier/threshold_choice.hpp"

#include <gtest/gtest.h>

#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

TEST(ThresholdChoice, TakesTheBestFAndTheSmallestThetaOnTies) {
  const std::vector<float> p{0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  const std::vector<uint8_t> truth{0, 0, 1, 0, 1, 1};
  // F: 0.35 -> 2/3, 0.0 -> 2/3, 0.55 -> 0.5, 0.5 -> 0.8.
  const std::vector<double> thetas{0.35, 0.0, 0.55, 0.5};
  auto c = chooseThreshold(p, truth, thetas);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c.value().theta, 0.5);
  EXPECT_DOUBLE_EQ(c.value().f(), 0.8);
  EXPECT_EQ(c.value().sweep.size(), 4U);
  const std::vector<double> tied{0.35, 0.0};
  EXPECT_EQ(chooseThreshold(p, truth, tied).value().theta, 0.0);
}

LabelledPixels scene(size_t n, uint64_t seed) {
  base::Random rng(seed);
  LabelledPixels s;
  // Free floor and walls of nearby colours, overlapping a little (the
  // means are 3.75 sigma apart).
  for (const Rgb& p : testing::pixelCloud({110, 120, 90}, 12.0, n, rng)) {
    s.pixels.push_back(p);
    s.free.push_back(1);
  }
  for (const Rgb& p : testing::pixelCloud({150, 105, 75}, 12.0, n, rng)) {
    s.pixels.push_back(p);
    s.free.push_back(0);
  }
  return s;
}

TEST(ThresholdChoice, HeldOutThetaWorksOnUnseenPixels) {
  auto split = splitHeldOut(scene(20000, 61), 0.3, 1);
  ASSERT_TRUE(split.ok()) << split.error();
  const auto free_train = split.value().train.freePixels();
  const PixelClassifier hist =
      HistogramClassifier::train(FeatureSpace::kRgb, 16, free_train).value();
  const auto thetas = logSpace(1e-5, 0.1, 41).value();
  auto choice = chooseThreshold(hist, split.value().held_out, thetas);
  ASSERT_TRUE(choice.ok()) << choice.error();
  for (const SweepPoint& s : choice.value().sweep)
    EXPECT_LE(s.f(), choice.value().f());
  EXPECT_GT(choice.value().f(), 0.85);
  // On a fresh test scene, the chosen Θ is within a little of the test set's best.
  const LabelledPixels test = scene(20000, 62);
  auto on_test = chooseThreshold(hist, test, thetas);
  ASSERT_TRUE(on_test.ok());
  double f_at_choice = 0.0;
  for (const SweepPoint& s : on_test.value().sweep) {
    if (s.theta == choice.value().theta) f_at_choice = s.f();
  }
  EXPECT_GT(f_at_choice, on_test.value().f() - 0.02);
}

TEST(ThresholdChoice, SplitIsSeededAndRefusesBadInput) {
  const LabelledPixels all = scene(1000, 63);
  auto a = splitHeldOut(all, 0.25, 9);
  auto b = splitHeldOut(all, 0.25, 9);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_EQ(a.value().held_out.pixels, b.value().held_out.pixels);
  EXPECT_EQ(a.value().held_out.pixels.size() + a.value().train.pixels.size(), 2000U);
  EXPECT_NEAR(static_cast<double>(a.value().held_out.pixels.size()), 500.0, 80.0);
  for (double bad : {0.0, 1.0, -0.5}) {
    auto s = splitHeldOut(all, bad, 1);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.error().find("held_out_fraction"), std::string::npos);
  }
  LabelledPixels mismatched = all;
  mismatched.free.pop_back();
  EXPECT_FALSE(splitHeldOut(mismatched, 0.5, 1).ok());
  LabelledPixels one;
  one.pixels = {{1, 2, 3}};
  one.free = {1};
  EXPECT_FALSE(splitHeldOut(one, 0.5, 1).ok());
}

}  // namespace
}  // namespace autochroma::freespace
