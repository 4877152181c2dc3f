#include "freespace/classifier/obstacle_model.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hal/ycbcr.hpp"
#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

constexpr Rgb kFloor{80, 140, 70};
constexpr Rgb kWall{170, 80, 70};
constexpr Rgb kUnseen{40, 50, 220};

Threshold floorOf(double t) {
  return Threshold::make(t, "floor").value();
}

TEST(ObstacleModel, DecisionRuleByHand) {
  EXPECT_EQ(decideClass(0.5, 0.1, 0.01), PixelClass::kFree);
  EXPECT_EQ(decideClass(0.1, 0.1, 0.01), PixelClass::kObstacle);  // ties: the safe side
  EXPECT_EQ(decideClass(0.001, 0.002, 0.01), PixelClass::kUnknown);
  EXPECT_EQ(decideClass(0.005, 0.02, 0.01), PixelClass::kObstacle);
  EXPECT_EQ(decideClass(0.02, 0.005, 0.01), PixelClass::kFree);
  EXPECT_EQ(decideClass(0.0, 0.0, 0.0), PixelClass::kObstacle);  // a zero floor never says unknown
}

FreeObstacleClassifier gmmPair(base::Random& rng) {
  EmOptions o;
  o.components = 1;
  const PixelClassifier free_model =
      GmmClassifier::train(FeatureSpace::kRgb, testing::pixelCloud(kFloor, 12, 5000, rng), o)
          .value();
  const PixelClassifier obstacle_model =
      GmmClassifier::train(FeatureSpace::kRgb, testing::pixelCloud(kWall, 12, 5000, rng), o)
          .value();
  auto c = FreeObstacleClassifier::make(free_model, obstacle_model, floorOf(1e-6));
  EXPECT_TRUE(c.ok());
  return std::move(c).value();
}

TEST(ObstacleModel, LabelsFreeObstacleAndUnknownColours) {
  base::Random rng(71);
  const FreeObstacleClassifier c = gmmPair(rng);
  auto fraction = [&](Rgb mean, PixelClass want) {
    const auto pixels = testing::pixelCloud(mean, 12, 3000, rng);
    return static_cast<double>(std::count_if(pixels.begin(), pixels.end(),
                                             [&](Rgb p) { return c.classify(p) == want; })) /
           static_cast<double>(pixels.size());
  };
  EXPECT_GT(fraction(kFloor, PixelClass::kFree), 0.99);
  EXPECT_GT(fraction(kWall, PixelClass::kObstacle), 0.99);
  EXPECT_GT(fraction(kUnseen, PixelClass::kUnknown), 0.99);
}

TEST(ObstacleModel, HistogramPairAndItsTable) {
  base::Random rng(72);
  const PixelClassifier free_model =
      HistogramClassifier::train(FeatureSpace::kRgb, 16,
                                 testing::pixelCloud(kFloor, 12, 20000, rng))
          .value();
  const PixelClassifier obstacle_model =
      HistogramClassifier::train(FeatureSpace::kRgb, 16, testing::pixelCloud(kWall, 12, 20000, rng))
          .value();
  auto c = FreeObstacleClassifier::make(free_model, obstacle_model, floorOf(1e-4));
  ASSERT_TRUE(c.ok()) << c.error();
  const ClassTable table = compileClassTable(c.value());
  ASSERT_EQ(table.cells.size(), kLutCells);
  // An image of floor, wall and unseen pixels through the table.
  const int w = 300;
  std::vector<uint8_t> image;
  std::vector<PixelClass> direct;
  for (Rgb mean : {kFloor, kWall, kUnseen}) {
    for (const Rgb& p : testing::pixelCloud(mean, 12, static_cast<size_t>(w), rng)) {
      const auto v = hal::rgbToYcbcrExact(p.r, p.g, p.b);
      uint8_t ycc[3];
      for (size_t i = 0; i < 3; ++i)
        ycc[i] = static_cast<uint8_t>(std::clamp(std::lround(v[i]), 0L, 255L));
      image.insert(image.end(), ycc, ycc + 3);
      const auto back = hal::ycbcrToRgbExact(ycc[0], ycc[1], ycc[2]);
      auto round = [](double x) {
        return static_cast<uint8_t>(std::clamp(std::lround(x), 0L, 255L));
      };
      direct.push_back(c.value().classify({round(back[0]), round(back[1]), round(back[2])}));
    }
  }
  std::vector<uint8_t> classes(static_cast<size_t>(3 * w));
  ASSERT_TRUE(classifyImage(table, image.data(), w, 3, 3 * static_cast<size_t>(w), classes).ok());
  size_t agree = 0;
  size_t right = 0;
  const PixelClass want[] = {PixelClass::kFree, PixelClass::kObstacle, PixelClass::kUnknown};
  for (size_t i = 0; i < classes.size(); ++i) {
    agree += classes[i] == static_cast<uint8_t>(direct[i]);
    right += classes[i] == static_cast<uint8_t>(want[i / static_cast<size_t>(w)]);
  }
  EXPECT_GE(static_cast<double>(agree) / static_cast<double>(classes.size()), 0.97);
  EXPECT_GE(static_cast<double>(right) / static_cast<double>(classes.size()), 0.95);
}

TEST(ObstacleModel, RefusesModelsThatCannotBeCompared) {
  base::Random rng(73);
  const auto pixels = testing::pixelCloud(kFloor, 12, 500, rng);
  const PixelClassifier h8 = HistogramClassifier::train(FeatureSpace::kRgb, 8, pixels).value();
  const PixelClassifier h9 = HistogramClassifier::train(FeatureSpace::kRgb, 9, pixels).value();
  const PixelClassifier hs =
      HistogramClassifier::train(FeatureSpace::kHueSaturation, 8, pixels).value();
  const PixelClassifier g = GmmClassifier::train(FeatureSpace::kRgb, pixels, EmOptions{}).value();
  for (const auto& [a, b] : {std::pair{&h8, &g}, std::pair{&h8, &h9}, std::pair{&h8, &hs}}) {
    auto c = FreeObstacleClassifier::make(*a, *b, floorOf(0.001));
    ASSERT_FALSE(c.ok());
    EXPECT_NE(c.error().find("obstacle_model"), std::string::npos) << c.error();
  }
  EXPECT_TRUE(FreeObstacleClassifier::make(h8, h8, floorOf(0.001)).ok());
}

}  // namespace
}  // namespace autochroma::freespace
