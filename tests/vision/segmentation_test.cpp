// Segmentation by table lookup must equal eq. 3 evaluated at every pixel.
#include "vision/segmentation.hpp"

#include <gtest/gtest.h>

#include "support/random_models.hpp"

namespace autochroma::vision {
namespace {

std::vector<std::string> names(int n) {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i)
    out.push_back("c" + std::to_string(i));
  return out;
}

// Pixels drawn near the models' means, so that most of them are labelled.
hal::Frame framePlausibleFor(base::Random& rng, std::span<const ColorModel> models, int w, int h) {
  hal::Frame f(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* px = f.pixel(x, y);
      const auto& m = models[rng.below(static_cast<uint32_t>(models.size()))];
      if (const auto* g = std::get_if<GaussianModel>(&m)) {
        const Vec3 s = g->sigma();
        for (size_t i = 0; i < 3; ++i) {
          px[i] = autochroma::testing::randomPixel(rng, g->mean()[i], 1.5 * s[i]);
        }
      } else {
        for (size_t i = 0; i < 3; ++i)
          px[i] = static_cast<uint8_t>(rng.below(256));
      }
    }
  }
  return f;
}

class SegmentMatchesModels : public ::testing::TestWithParam<Quantizer> {};

TEST_P(SegmentMatchesModels, OnRandomFrames) {
  base::Random rng(31);
  for (int trial = 0; trial < 4; ++trial) {
    const auto models = autochroma::testing::randomModels(rng, 8);
    ColorMap map(GetParam(), names(8));
    map.update(models, ColorMapParams{});
    const hal::Frame frame = framePlausibleFor(rng, models, 37 + trial, 23 + 3 * trial);
    LabelImage fast;
    LabelImage direct;
    segment(frame.view(), map, fast);
    segmentByModels(frame.view(), models, map.quantizer(), ColorMapParams{}, direct);
    ASSERT_EQ(fast.width(), frame.width_px);
    ASSERT_EQ(fast.height(), frame.height_px);
    EXPECT_EQ(fast.data(), direct.data());
    const auto unlabelled = std::count(fast.data().begin(), fast.data().end(), kUnlabeled);
    EXPECT_LT(unlabelled, static_cast<long>(fast.data().size())) << "degenerate: nothing labelled";
  }
}

INSTANTIATE_TEST_SUITE_P(Quantizers, SegmentMatchesModels,
                         ::testing::Values(Quantizer{}, Quantizer{{6, 7, 5}},
                                           Quantizer{{8, 8, 8}}));

TEST(Segmentation, HonoursTheRowStride) {
  // A 3x2 frame inside rows of 5 pixels: the padding must not be read as pixels.
  ColorMap map(Quantizer{}, {"x"});
  auto cells = map.mutableCells();
  cells[map.quantizer().index(Color3{{10, 20, 30}})] = 0;
  std::vector<uint8_t> buffer(5 * 3 * 2, 0xEE);
  for (int y = 0; y < 2; ++y) {
    for (int x = 0; x < 3; ++x) {
      uint8_t* px = buffer.data() + y * 15 + x * 3;
      px[0] = 10;
      px[1] = 20;
      px[2] = static_cast<uint8_t>(x == 1 ? 200 : 30);
    }
  }
  const hal::FrameView view{buffer.data(), 3, 2, 15, 0, 0};
  LabelImage out;
  segment(view, map, out);
  EXPECT_EQ(out.at(0, 0), 0);
  EXPECT_EQ(out.at(1, 0), kUnlabeled);
  EXPECT_EQ(out.at(2, 1), 0);
}

TEST(Segmentation, EmptyAndSinglePixelFrames) {
  ColorMap map(Quantizer{}, {"x"});
  LabelImage out;
  segment(hal::Frame(0, 0).view(), map, out);
  EXPECT_EQ(out.data().size(), 0U);
  hal::Frame one(1, 1);
  segment(one.view(), map, out);
  EXPECT_EQ(out.at(0, 0), kUnlabeled);
}

TEST(Segmentation, ReusesTheLabelBuffer) {
  ColorMap map(Quantizer{}, {"x"});
  base::Random rng(2);
  LabelImage out;
  segment(autochroma::testing::randomFrame(rng, 208, 160).view(), map, out);
  const Label* buffer = out.data().data();
  segment(autochroma::testing::randomFrame(rng, 208, 160).view(), map, out);
  EXPECT_EQ(out.data().data(), buffer);
}

}  // namespace
}  // namespace autochroma::vision

namespace autochroma::vision {
namespace {

TEST(Segmentation, FusedSegmentAndExtractEqualsTheTwoSteps) {
  base::Random rng(77);
  for (const Quantizer q : {Quantizer{}, Quantizer{{6, 6, 6}}}) {
    const auto models = autochroma::testing::randomModels(rng, 6);
    ColorMap map(q, names(6));
    map.update(models, ColorMapParams{.sigma_gate = 4});
    const hal::Frame frame = framePlausibleFor(rng, models, 61, 47);
    LabelImage separate;
    RegionExtractor separate_regions;
    segment(frame.view(), map, separate);
    separate_regions.extract(separate, {.min_area_px = 2});
    LabelImage fused;
    RegionExtractor fused_regions;
    segmentAndExtract(frame.view(), map, fused, fused_regions, {.min_area_px = 2});
    EXPECT_EQ(fused.data(), separate.data());
    ASSERT_EQ(fused_regions.all().size(), separate_regions.all().size());
    ASSERT_GT(fused_regions.all().size(), 0U);
    for (size_t i = 0; i < fused_regions.all().size(); ++i) {
      const Region& a = fused_regions.all()[i];
      const Region& b = separate_regions.all()[i];
      EXPECT_EQ(a.color, b.color);
      EXPECT_EQ(a.area_px, b.area_px);
      EXPECT_EQ(a.x_min, b.x_min);
      EXPECT_EQ(a.y_max, b.y_max);
      EXPECT_EQ(a.centroid_x, b.centroid_x);
      EXPECT_EQ(a.run_count, b.run_count);
    }
  }
}

}  // namespace
}  // namespace autochroma::vision
