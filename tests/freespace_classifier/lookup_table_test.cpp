#include "freespace/classifier/lookup_table.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hal/ycbcr.hpp"
#include "synthetic_pixels.hpp"

namespace autochroma::freespace {
namespace {

constexpr Rgb kFloor{120, 100, 70};

Threshold theta(double t) {
  return Threshold::make(t).value();
}

uint8_t clampRound(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

Rgb toRgb(uint8_t y, uint8_t cb, uint8_t cr) {
  const auto v = hal::ycbcrToRgbExact(y, cb, cr);
  return {clampRound(v[0]), clampRound(v[1]), clampRound(v[2])};
}

std::array<uint8_t, 3> toYcbcr(Rgb p) {
  const auto v = hal::rgbToYcbcrExact(p.r, p.g, p.b);
  return {clampRound(v[0]), clampRound(v[1]), clampRound(v[2])};
}

// Half the pixels from the floor's colours (so the Θ contour is exercised),
// half uniform over all YCbCr bytes.
std::vector<std::array<uint8_t, 3>> testPixels(size_t n, uint64_t seed) {
  base::Random rng(seed);
  std::vector<std::array<uint8_t, 3>> out;
  for (const Rgb& p : testing::pixelCloud(kFloor, 25.0, n / 2, rng))
    out.push_back(toYcbcr(p));
  while (out.size() < n) {
    out.push_back({static_cast<uint8_t>(rng.below(256)), static_cast<uint8_t>(rng.below(256)),
                   static_cast<uint8_t>(rng.below(256))});
  }
  return out;
}

struct Agreement {
  double all;
  double free_direct;  // of pixels the direct classifier calls free
};

Agreement agreement(const PixelClassifier& c, const FreeSpaceTable& table, Threshold t) {
  size_t same = 0;
  size_t free_direct = 0;
  size_t free_same = 0;
  const auto pixels = testPixels(100000, 41);
  for (const auto& p : pixels) {
    const bool direct = probability(c, toRgb(p[0], p[1], p[2])) >= t.value();
    const bool tabled = table.isFree(p[0], p[1], p[2]);
    same += direct == tabled;
    free_direct += direct;
    free_same += direct && tabled;
  }
  return {static_cast<double>(same) / static_cast<double>(pixels.size()),
          static_cast<double>(free_same) / static_cast<double>(std::max<size_t>(1, free_direct))};
}

TEST(LookupTable, IndexesBySevenBitsOfYCbCr) {
  EXPECT_EQ(lutIndex(0, 0, 0), 0U);
  EXPECT_EQ(lutIndex(255, 255, 255), kLutCells - 1);
  EXPECT_EQ(lutIndex(2, 4, 6), (1U << 14) | (2U << 7) | 3U);
  EXPECT_EQ(lutIndex(3, 5, 7), lutIndex(2, 4, 6));  // the dropped bit
  // A cell's RGB is its centre, 2q + 0.5, through BT.601.
  const uint32_t i = lutIndex(100, 120, 140);
  const auto v = hal::ycbcrToRgbExact(100.5, 120.5, 140.5);
  EXPECT_EQ(lutCellRgb(i), (Rgb{clampRound(v[0]), clampRound(v[1]), clampRound(v[2])}));
}

TEST(LookupTable, AgreesWithTheDirectClassifiers) {
  base::Random rng(42);
  const auto train = testing::pixelCloud(kFloor, 25.0, 20000, rng);
  EmOptions o;
  o.components = 2;
  const PixelClassifier gmm = GmmClassifier::train(FeatureSpace::kRgb, train, o).value();
  const PixelClassifier hist = HistogramClassifier::train(FeatureSpace::kRgb, 12, train).value();
  const PixelClassifier nhist =
      HistogramClassifier::train(FeatureSpace::kNormalizedRgb, 7, train).value();
  struct Case {
    const char* what;
    const PixelClassifier* c;
    double theta;
  };
  const Case cases[] = {
      {"gmm rgb", &gmm, 1e-4}, {"hist rgb 12", &hist, 3e-3}, {"hist nrgb 7", &nhist, 7e-3}};
  for (const Case& c : cases) {
    const FreeSpaceTable table = compileFreeSpaceTable(*c.c, theta(c.theta));
    ASSERT_EQ(table.cells.size(), kLutCells);
    const Agreement a = agreement(*c.c, table, theta(c.theta));
    EXPECT_GE(a.all, 0.99) << c.what;
    EXPECT_GE(a.free_direct, 0.95) << c.what;
  }
}

TEST(LookupTable, ProbabilityTableHoldsTheClassifierAtCellCentres) {
  base::Random rng(43);
  const PixelClassifier hist =
      HistogramClassifier::train(FeatureSpace::kHueSaturation, 20,
                                 testing::pixelCloud(kFloor, 25.0, 5000, rng))
          .value();
  const ProbabilityTable p = compileProbabilityTable(hist);
  ASSERT_EQ(p.cells.size(), kLutCells);
  for (uint32_t i = 0; i < kLutCells; i += 997)
    ASSERT_EQ(p.cells[i], static_cast<float>(probability(hist, lutCellRgb(i)))) << i;
  // Thresholding the stored floats decides like the double path almost everywhere.
  const FreeSpaceTable a = thresholdTable(p, theta(0.002));
  const FreeSpaceTable b = compileFreeSpaceTable(hist, theta(0.002));
  size_t differ = 0;
  for (uint32_t i = 0; i < kLutCells; ++i)
    differ += a.cells[i] != b.cells[i];
  EXPECT_LE(differ, 10U);
  EXPECT_GT(std::count(b.cells.begin(), b.cells.end(), kTableFree), 1000);
}

TEST(LookupTable, ClassifiesAStridedImage) {
  FreeSpaceTable table;
  table.cells.resize(kLutCells);
  for (uint32_t i = 0; i < kLutCells; ++i)
    table.cells[i] = (i * 2654435761U) >> 31;  // any pattern
  const int w = 13;
  const int h = 7;
  const size_t stride = 3 * w + 5;  // padded rows
  std::vector<uint8_t> image(stride * h, 0xEE);
  base::Random rng(44);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < 3 * w; ++x)
      image[static_cast<size_t>(y) * stride + static_cast<size_t>(x)] =
          static_cast<uint8_t>(rng.below(256));
  }
  std::vector<uint8_t> mask(static_cast<size_t>(w * h), 9);
  ASSERT_TRUE(classifyImage(table, image.data(), w, h, stride, mask).ok());
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      const uint8_t* p =
          image.data() + static_cast<size_t>(y) * stride + 3 * static_cast<size_t>(x);
      ASSERT_EQ(mask[static_cast<size_t>(y * w + x)], table.cells[lutIndex(p[0], p[1], p[2])]);
    }
  }
  hal::Frame frame(w, h);
  std::copy(image.begin(), image.begin() + 3 * w, frame.pixels.begin());
  std::vector<uint8_t> frame_mask(static_cast<size_t>(w * h));
  ASSERT_TRUE(classifyImage(table, frame.view(), frame_mask).ok());
  EXPECT_TRUE(std::equal(frame_mask.begin(), frame_mask.begin() + w, mask.begin()));
}

TEST(LookupTable, ClassifyImageRefusesBadArguments) {
  FreeSpaceTable table;
  table.cells.resize(kLutCells);
  std::vector<uint8_t> image(30 * 10);
  std::vector<uint8_t> mask(100);
  auto expectError = [](const base::Status& s, const char* field) {
    ASSERT_FALSE(s.ok()) << field;
    EXPECT_NE(s.error().find(field), std::string::npos) << s.error();
  };
  expectError(classifyImage(table, image.data(), 10, 10, 29, mask), "stride_bytes");
  expectError(classifyImage(table, image.data(), 10, 10, 30, std::span(mask).first(99)), "mask");
  expectError(classifyImage(table, nullptr, 10, 10, 30, mask), "ycbcr");
  expectError(classifyImage(table, image.data(), -1, 10, 30, mask), "width");
  FreeSpaceTable small;
  small.cells.resize(10);
  expectError(classifyImage(small, image.data(), 10, 10, 30, mask), "table");
  EXPECT_TRUE(classifyImage(table, nullptr, 0, 0, 0, {}).ok());  // nothing to do
}

}  // namespace
}  // namespace autochroma::freespace
