// UpdateColorMap (eq. 3 with the k-sigma gate and eq. 4 normalisation) and
// RemoveFromMap.
#include "vision/color_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "support/random_models.hpp"

namespace autochroma::vision {
namespace {

// 8 bits a channel: cell q is exactly value q, so hand computations are direct.
constexpr Quantizer kFull{{8, 8, 8}};

GaussianModel gaussian(Vec3 mean, Vec3 var) {
  return GaussianModel::fromParameters(mean, var, 100);
}

Label at(const ColorMap& map, uint8_t c0, uint8_t c1, uint8_t c2) {
  return map.lookup(Color3{{c0, c1, c2}});
}

TEST(ColorMap, StartsUnlabelledWithOneByteACell) {
  const ColorMap map(Quantizer{}, {"pink", "yellow"});
  EXPECT_EQ(map.cells().size(), 128U * 128U * 128U);
  EXPECT_EQ(map.cellCount(kUnlabeled), map.cells().size());
  EXPECT_EQ(map.colorCount(), 2);
}

TEST(ColorMap, LargestPosteriorWinsHandComputed) {
  // G0: mean 100, var 4; G1: mean 110, var 16 (all channels); along channel 0
  // with the others at the mean, log p = -1.5 ln(2 pi) - 1.5 ln(var) - d2 / 2:
  //   at 104: G0 d2 = 16/4 = 4 -> -6.836; G1 d2 = 36/16 = 2.25 -> -8.041: G0.
  //   at 105: G0 d2 = 6.25 -> -7.961; G1 d2 = 1.5625 -> -7.697: G1.
  ColorMap map(kFull, {"a", "b"});
  std::vector<ColorModel> models{gaussian({100, 100, 100}, {4, 4, 4}),
                                 gaussian({110, 100, 100}, {16, 16, 16})};
  map.update(models, ColorMapParams{.sigma_gate = 3});
  EXPECT_EQ(at(map, 104, 100, 100), 0);
  EXPECT_EQ(at(map, 105, 100, 100), 1);
  EXPECT_EQ(at(map, 100, 100, 100), 0);
  EXPECT_EQ(at(map, 110, 100, 100), 1);
  // The hand values themselves.
  const double c = -1.5 * std::log(2.0 * std::numbers::pi);
  const auto& g0 = std::get<GaussianModel>(models[0]);
  const auto& g1 = std::get<GaussianModel>(models[1]);
  EXPECT_NEAR(g0.logDensity({104, 100, 100}), c - 1.5 * std::log(4.0) - 2.0, 1e-12);
  EXPECT_NEAR(g1.logDensity({105, 100, 100}), c - 1.5 * std::log(16.0) - 25.0 / 32.0, 1e-12);
}

TEST(ColorMap, GaussianClaimsOnlyWithinKSigmas) {
  ColorMap map(kFull, {"only"});
  std::vector<ColorModel> models{gaussian({128, 128, 128}, {4, 4, 4})};  // sigma 2
  map.update(models, ColorMapParams{.sigma_gate = 3});                   // 6 values
  EXPECT_EQ(at(map, 134, 128, 128), 0);
  EXPECT_EQ(at(map, 122, 128, 128), 0);
  EXPECT_EQ(at(map, 135, 128, 128), kUnlabeled);
  EXPECT_EQ(at(map, 121, 128, 128), kUnlabeled);
  // The gate is the Mahalanobis ellipsoid, not a box: (2,2,2) sigmas out is
  // sqrt(12) > 3 away even though each channel is within 3 sigma.
  EXPECT_EQ(at(map, 130, 130, 130), 0);  // sqrt(3) sigma
  EXPECT_EQ(at(map, 132, 132, 132), kUnlabeled);
  map.update(models, ColorMapParams{.sigma_gate = 4});
  EXPECT_EQ(at(map, 136, 128, 128), 0);
  EXPECT_EQ(at(map, 132, 132, 132), 0);  // sqrt(12) = 3.46 <= 4
  EXPECT_EQ(at(map, 137, 128, 128), kUnlabeled);
}

TEST(ColorMap, GaussianBeyondGateLeavesRoomForLaterColours) {
  // Without the gate one Gaussian would own all 2^21 cells.
  ColorMap map(Quantizer{}, {"green"});
  std::vector<ColorModel> models{gaussian({90, 110, 100}, {25, 9, 9})};
  map.update(models, ColorMapParams{.sigma_gate = 3});
  const size_t claimed = map.cellCount(0);
  // Ellipsoid volume 4/3 pi (3*5)(3*3)(3*3) = 5089 values^3 = 636 cells of 8.
  EXPECT_GT(claimed, 500U);
  EXPECT_LT(claimed, 800U);
}

TEST(ColorMap, HistogramIsNormalisedToADensity) {
  // All 1000 samples in one 64-bin histogram bin (4x4x4 values): density
  // 1 / 64 per value^3, log -4.159. A Gaussian with var 4 at its own mean has
  // log density -1.5 ln(2 pi) - 1.5 ln 4 = -4.836, so the histogram wins its
  // bin even at the Gaussian's mean, and the Gaussian keeps the rest.
  HistogramModel h(HistogramModel::kDefaultBins, HistogramSmoothing::kNone);
  for (int i = 0; i < 1000; ++i)
    h.add(Color3{{101, 101, 101}});  // bin 25: values 100..103
  ColorMap map(kFull, {"hist", "gauss"});
  std::vector<ColorModel> models{h, gaussian({101, 101, 101}, {4, 4, 4})};
  map.update(models, ColorMapParams{});
  EXPECT_EQ(at(map, 101, 101, 101), 0);
  EXPECT_EQ(at(map, 100, 103, 102), 0);
  EXPECT_EQ(at(map, 104, 101, 101), 1);
  EXPECT_EQ(at(map, 99, 101, 101), 1);
  EXPECT_EQ(map.cellCount(0), 64U);  // exactly its bin: no smoothing
  // A broader histogram (mass over 8 bins) has 1/8 the density: the Gaussian wins.
  HistogramModel wide(HistogramModel::kDefaultBins, HistogramSmoothing::kNone);
  for (uint8_t a : {100, 104}) {
    for (uint8_t b : {100, 104}) {
      for (uint8_t c : {100, 104}) {
        for (int i = 0; i < 10; ++i)
          wide.add(Color3{{a, b, c}});
      }
    }
  }
  models[0] = wide;
  map.update(models, ColorMapParams{});
  EXPECT_EQ(at(map, 101, 101, 101), 1);
  EXPECT_EQ(at(map, 106, 106, 106), 0);  // beyond the Gaussian's 3 sigma
}

TEST(ColorMap, SmoothedHistogramClaimsNeighbouringBins) {
  HistogramModel h;  // smoothed by default
  for (int i = 0; i < 50; ++i)
    h.add(Color3{{101, 101, 101}});
  ColorMap map(kFull, {"floor"});
  std::vector<ColorModel> models{h};
  map.update(models, ColorMapParams{});
  EXPECT_EQ(map.cellCount(0), 12U * 12U * 12U);  // 3x3x3 bins of 4 values
  EXPECT_EQ(at(map, 96, 96, 96), 0);
  EXPECT_EQ(at(map, 95, 101, 101), kUnlabeled);
}

TEST(ColorMap, TiesGoToTheLowerColourIndex) {
  ColorMap map(Quantizer{}, {"first", "second"});
  const GaussianModel g = gaussian({80, 90, 100}, {9, 9, 9});
  std::vector<ColorModel> models{g, g};
  map.update(models, ColorMapParams{});
  EXPECT_GT(map.cellCount(0), 0U);
  EXPECT_EQ(map.cellCount(1), 0U);
}

TEST(ColorMap, UnlearntColoursTakeNoCells) {
  ColorMap map(Quantizer{}, {"a", "b", "c"});
  std::vector<ColorModel> models{std::monostate{}, gaussian({50, 60, 70}, {4, 4, 4}),
                                 std::monostate{}};
  map.update(models, ColorMapParams{});
  EXPECT_EQ(map.cellCount(0), 0U);
  EXPECT_EQ(map.cellCount(2), 0U);
  EXPECT_GT(map.cellCount(1), 0U);
}

TEST(ColorMap, RejectsMismatchedModelCountAndBadGate) {
  ColorMap map(Quantizer{}, {"a", "b"});
  std::vector<ColorModel> one{gaussian({1, 2, 3}, {1, 1, 1})};
  const base::Status too_few = map.checkUpdate(one, ColorMapParams{});
  ASSERT_FALSE(too_few.ok());
  EXPECT_NE(too_few.error().find("one model per colour"), std::string::npos) << too_few.error();
  std::vector<ColorModel> three(3);
  EXPECT_FALSE(map.checkUpdate(three, ColorMapParams{}).ok());
  std::vector<ColorModel> two(2);
  const base::Status no_gate = map.checkUpdate(two, ColorMapParams{.sigma_gate = 0});
  ASSERT_FALSE(no_gate.ok());
  EXPECT_NE(no_gate.error().find("sigma_gate"), std::string::npos) << no_gate.error();
  EXPECT_TRUE(map.checkUpdate(two, ColorMapParams{.sigma_gate = 1}).ok());
  EXPECT_THROW(ColorMap(Quantizer{{9, 7, 7}}, {}), std::invalid_argument);
}

struct ReferenceCase {
  Quantizer quantizer;
  int sigma_gate;
  uint64_t seed;
};

class MatchesReference : public ::testing::TestWithParam<ReferenceCase> {};

// The row-wise update must give exactly the labels of the textbook per-cell
// evaluation, for random mixtures of Gaussians and histograms.
TEST_P(MatchesReference, CellForCell) {
  const ReferenceCase& rc = GetParam();
  base::Random rng(rc.seed);
  const auto models = autochroma::testing::randomModels(rng, 9);
  std::vector<std::string> names;
  for (int i = 0; i < 9; ++i)
    names.push_back("c" + std::to_string(i));
  ColorMap fast(rc.quantizer, names);
  ColorMap reference(rc.quantizer, names);
  const ColorMapParams params{.sigma_gate = rc.sigma_gate};
  fast.update(models, params);
  updateColorMapReference(reference, models, params);
  size_t mismatches = 0;
  for (size_t i = 0; i < fast.cells().size(); ++i)
    mismatches += fast.cells()[i] != reference.cells()[i];
  EXPECT_EQ(mismatches, 0U);
  EXPECT_LT(fast.cellCount(kUnlabeled), fast.cells().size()) << "degenerate case: nothing claimed";
}

INSTANTIATE_TEST_SUITE_P(
    RandomModels, MatchesReference,
    ::testing::Values(ReferenceCase{Quantizer{}, 3, 1}, ReferenceCase{Quantizer{}, 2, 2},
                      ReferenceCase{Quantizer{}, 5, 3}, ReferenceCase{Quantizer{{5, 6, 7}}, 3, 4},
                      ReferenceCase{Quantizer{{6, 6, 6}}, 4, 5}, ReferenceCase{Quantizer{}, 3, 6}));

TEST(ColorMap, RemoveRebuildsWithoutTheColour) {
  base::Random rng(17);
  std::vector<ColorModel> models{
      gaussian({100, 100, 100}, {16, 16, 16}), gaussian({106, 100, 100}, {25, 25, 25}),
      autochroma::testing::randomHistogram(rng, HistogramModel::kDefaultBins,
                                           HistogramSmoothing::kBinomial)};
  ColorMap map(Quantizer{}, {"a", "b", "c"});
  map.update(models, ColorMapParams{});
  const size_t b_before = map.cellCount(1);
  map.remove(0);

  std::vector<ColorModel> without = models;
  without[0] = std::monostate{};
  ColorMap expected(Quantizer{}, {"a", "b", "c"});
  expected.update(without, ColorMapParams{});
  EXPECT_EQ(map.cellCount(0), 0U);
  EXPECT_TRUE(std::equal(map.cells().begin(), map.cells().end(), expected.cells().begin()));
  // Cells colour 0 held near colour 1's mean go to colour 1, not to unlabelled.
  EXPECT_GT(map.cellCount(1), b_before);
  EXPECT_FALSE(isLearnt(map.models()[0]));
}

TEST(ColorMap, RemoveOnAMapWithoutModelsClearsTheCells) {
  ColorMap map(Quantizer{{2, 2, 2}}, {"a", "b"});
  auto cells = map.mutableCells();
  for (size_t i = 0; i < cells.size(); ++i)
    cells[i] = static_cast<Label>(i % 2);
  map.remove(1);
  EXPECT_EQ(map.cellCount(1), 0U);
  EXPECT_EQ(map.cellCount(0), 32U);
  EXPECT_EQ(map.cellCount(kUnlabeled), 32U);
}

}  // namespace
}  // namespace autochroma::vision
