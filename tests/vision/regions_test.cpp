#include "vision/regions.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace autochroma::vision {
namespace {

// Rows drawn as text: a digit is that colour label, '.' is unlabelled.
LabelImage imageFromRows(const std::vector<std::string>& rows) {
  const int height = static_cast<int>(rows.size());
  const int width = height == 0 ? 0 : static_cast<int>(rows[0].size());
  LabelImage image(width, height);
  for (int y = 0; y < height; ++y) {
    EXPECT_EQ(static_cast<int>(rows[static_cast<size_t>(y)].size()), width) << "ragged row " << y;
    for (int x = 0; x < width; ++x) {
      const char c = rows[static_cast<size_t>(y)][static_cast<size_t>(x)];
      image.at(x, y) = c == '.' ? kUnlabeled : static_cast<Label>(c - '0');
    }
  }
  return image;
}

LabelImage filledImage(int width, int height, Label label) {
  LabelImage image(width, height);
  std::fill(image.data().begin(), image.data().end(), label);
  return image;
}

// Region statistics compared exactly: the centroid becomes the coordinate sum
// it was divided from, which float precision recovers exactly at these sizes.
using RegionKey = std::tuple<int, int, int, int, int, int, int64_t, int64_t, int>;

RegionKey keyOf(const Region& r) {
  return {r.color,
          r.area_px,
          r.x_min,
          r.y_min,
          r.x_max,
          r.y_max,
          std::llround(static_cast<double>(r.centroid_x) * r.area_px),
          std::llround(static_cast<double>(r.centroid_y) * r.area_px),
          r.run_count};
}

// The oracle: textbook 4-connected flood fill, sharing no code with the extractor.
std::vector<RegionKey> floodFillRegions(const LabelImage& image, int min_area) {
  const int w = image.width();
  const int h = image.height();
  std::vector<bool> seen(static_cast<size_t>(w) * static_cast<size_t>(h), false);
  std::vector<RegionKey> out;
  std::vector<std::pair<int, int>> stack;
  for (int sy = 0; sy < h; ++sy) {
    for (int sx = 0; sx < w; ++sx) {
      const Label color = image.at(sx, sy);
      if (color == kUnlabeled || seen[static_cast<size_t>(sy * w + sx)]) continue;
      int area = 0;
      int runs = 0;
      int x_min = sx, x_max = sx, y_min = sy, y_max = sy;
      int64_t sum_x = 0, sum_y = 0;
      stack.assign(1, {sx, sy});
      seen[static_cast<size_t>(sy * w + sx)] = true;
      while (!stack.empty()) {
        const auto [x, y] = stack.back();
        stack.pop_back();
        ++area;
        sum_x += x;
        sum_y += y;
        x_min = std::min(x_min, x);
        x_max = std::max(x_max, x);
        y_min = std::min(y_min, y);
        y_max = std::max(y_max, y);
        if (x == 0 || image.at(x - 1, y) != color) ++runs;
        const int dx[] = {1, -1, 0, 0};
        const int dy[] = {0, 0, 1, -1};
        for (int k = 0; k < 4; ++k) {
          const int nx = x + dx[k];
          const int ny = y + dy[k];
          if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
          const auto i = static_cast<size_t>(ny * w + nx);
          if (seen[i] || image.at(nx, ny) != color) continue;
          seen[i] = true;
          stack.emplace_back(nx, ny);
        }
      }
      if (area >= min_area) {
        out.emplace_back(color, area, x_min, y_min, x_max, y_max, sum_x, sum_y, runs);
      }
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<RegionKey> sortedKeys(std::span<const Region> regions) {
  std::vector<RegionKey> keys;
  for (const Region& r : regions)
    keys.push_back(keyOf(r));
  std::sort(keys.begin(), keys.end());
  return keys;
}

// The documented order of all() and regions(color), checked on any output.
void expectOrdered(const RegionExtractor& extractor) {
  const std::span<const Region> all = extractor.all();
  size_t covered = 0;
  for (int c = 0; c < 256; ++c) {
    const std::span<const Region> mine = extractor.regions(static_cast<Label>(c));
    if (mine.empty()) continue;
    ASSERT_EQ(mine.data(), all.data() + covered) << "colour " << c << " not grouped in order";
    covered += mine.size();
    for (size_t i = 0; i < mine.size(); ++i) {
      EXPECT_EQ(mine[i].color, c);
      if (i == 0) continue;
      const Region& a = mine[i - 1];
      const Region& b = mine[i];
      EXPECT_TRUE(std::tie(b.area_px, a.y_min, a.x_min) <= std::tie(a.area_px, b.y_min, b.x_min))
          << "colour " << c << " regions " << i - 1 << " and " << i << " out of order";
    }
  }
  EXPECT_EQ(covered, all.size());
}

// Runs must be maximal, in raster order, cover exactly the labelled pixels,
// and after extraction point straight at their component's root.
void expectRunsConsistent(const RegionExtractor& extractor, const LabelImage& image) {
  const std::span<const Run> runs = extractor.runs();
  size_t i = 0;
  for (int y = 0; y < image.height(); ++y) {
    for (int x = 0; x < image.width();) {
      const Label color = image.at(x, y);
      int end = x + 1;
      while (end < image.width() && image.at(end, y) == color)
        ++end;
      if (color != kUnlabeled) {
        ASSERT_LT(i, runs.size());
        EXPECT_EQ(runs[i].y, y);
        EXPECT_EQ(runs[i].x_begin, x);
        EXPECT_EQ(runs[i].x_end, end);
        EXPECT_EQ(runs[i].color, color);
        const int32_t root = runs[i].parent;
        ASSERT_GE(root, 0);
        ASSERT_LE(static_cast<size_t>(root), i);
        EXPECT_EQ(runs[static_cast<size_t>(root)].parent, root);
        ++i;
      }
      x = end;
    }
  }
  EXPECT_EQ(i, runs.size());
}

TEST(RegionExtractor, TouchingDifferentColoursStaySeparate) {
  const LabelImage image = imageFromRows({
      "0011",
      "0011",
      "2233",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  ASSERT_EQ(extractor.all().size(), 4U);
  for (Label c = 0; c < 4; ++c) {
    ASSERT_EQ(extractor.regions(c).size(), 1U) << "colour " << int{c};
    const Region& r = extractor.regions(c)[0];
    EXPECT_EQ(r.color, c);
    EXPECT_EQ(r.area_px, c < 2 ? 4 : 2);
    EXPECT_EQ(r.width(), 2);
    EXPECT_EQ(r.height(), c < 2 ? 2 : 1);
  }
  EXPECT_EQ(extractor.regions(1)[0].x_min, 2);
  EXPECT_EQ(extractor.regions(3)[0].y_min, 2);
}

TEST(RegionExtractor, DiagonalNeighboursAreSeparateRegions) {
  const LabelImage image = imageFromRows({
      "0.",
      ".0",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  ASSERT_EQ(extractor.regions(0).size(), 2U);
  // Equal areas: the higher region comes first.
  EXPECT_EQ(extractor.regions(0)[0].x_min, 0);
  EXPECT_EQ(extractor.regions(0)[0].y_min, 0);
  EXPECT_EQ(extractor.regions(0)[1].x_min, 1);
  EXPECT_EQ(extractor.regions(0)[1].y_min, 1);

  // The anti-diagonal too, where the lower run starts before the upper one.
  extractor.extract(imageFromRows({".0", "0."}));
  ASSERT_EQ(extractor.regions(0).size(), 2U);
  EXPECT_EQ(extractor.regions(0)[0].x_min, 1);
  EXPECT_EQ(extractor.regions(0)[1].x_min, 0);
}

TEST(RegionExtractor, RunsTouchingOnlyAtACornerDoNotMerge) {
  const LabelImage image = imageFromRows({
      "000...",
      "...000",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  EXPECT_EQ(extractor.regions(0).size(), 2U);

  extractor.extract(imageFromRows({"0000..", "...000"}));
  ASSERT_EQ(extractor.regions(0).size(), 1U);
  EXPECT_EQ(extractor.regions(0)[0].area_px, 7);
  EXPECT_EQ(extractor.regions(0)[0].run_count, 2);
}

TEST(RegionExtractor, SinglePixels) {
  const LabelImage image = imageFromRows({
      "5.....",
      "...7..",
      ".....5",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  ASSERT_EQ(extractor.all().size(), 3U);
  ASSERT_EQ(extractor.regions(5).size(), 2U);
  ASSERT_EQ(extractor.regions(7).size(), 1U);
  const Region& r = extractor.regions(7)[0];
  EXPECT_EQ(r.area_px, 1);
  EXPECT_EQ(r.x_min, 3);
  EXPECT_EQ(r.x_max, 3);
  EXPECT_EQ(r.y_min, 1);
  EXPECT_EQ(r.y_max, 1);
  EXPECT_EQ(r.centroid_x, 3.0F);
  EXPECT_EQ(r.centroid_y, 1.0F);
  EXPECT_EQ(r.run_count, 1);
  EXPECT_EQ(extractor.regions(5)[1].x_min, 5);
  EXPECT_EQ(extractor.regions(5)[1].y_min, 2);
  EXPECT_TRUE(extractor.regions(0).empty());
}

TEST(RegionExtractor, FullFrameRegion) {
  constexpr int kW = 208;
  constexpr int kH = 160;
  const LabelImage image = filledImage(kW, kH, 3);
  RegionExtractor extractor;
  extractor.extract(image);
  ASSERT_EQ(extractor.all().size(), 1U);
  ASSERT_EQ(extractor.regions(3).size(), 1U);
  const Region& r = extractor.regions(3)[0];
  EXPECT_EQ(r.color, 3);
  EXPECT_EQ(r.area_px, kW * kH);
  EXPECT_EQ(r.x_min, 0);
  EXPECT_EQ(r.y_min, 0);
  EXPECT_EQ(r.x_max, kW - 1);
  EXPECT_EQ(r.y_max, kH - 1);
  EXPECT_EQ(r.centroid_x, (kW - 1) / 2.0F);
  EXPECT_EQ(r.centroid_y, (kH - 1) / 2.0F);
  EXPECT_EQ(r.run_count, kH);
  EXPECT_EQ(extractor.runs().size(), static_cast<size_t>(kH));
  expectRunsConsistent(extractor, image);
}

TEST(RegionExtractor, MaximumSizeFramesDoNotOverflow) {
  // At the int16 coordinate limit, five rows already sum x past int32.
  constexpr int kLong = 32767;
  constexpr int kShort = 5;
  RegionExtractor extractor;
  extractor.extract(filledImage(kLong, kShort, 0));
  ASSERT_EQ(extractor.all().size(), 1U);
  EXPECT_EQ(extractor.all()[0].area_px, kLong * kShort);
  EXPECT_EQ(extractor.all()[0].x_max, kLong - 1);
  EXPECT_FLOAT_EQ(extractor.all()[0].centroid_x, (kLong - 1) / 2.0F);
  EXPECT_FLOAT_EQ(extractor.all()[0].centroid_y, (kShort - 1) / 2.0F);

  extractor.extract(filledImage(kShort, kLong, 1));
  ASSERT_EQ(extractor.regions(1).size(), 1U);
  EXPECT_EQ(extractor.regions(1)[0].y_max, kLong - 1);
  EXPECT_EQ(extractor.regions(1)[0].run_count, kLong);
  EXPECT_FLOAT_EQ(extractor.regions(1)[0].centroid_x, (kShort - 1) / 2.0F);
  EXPECT_FLOAT_EQ(extractor.regions(1)[0].centroid_y, (kLong - 1) / 2.0F);
}

TEST(RegionExtractor, UShapeMergesAtTheBottom) {
  // The two arms are separate components until the last row joins them.
  const LabelImage image = imageFromRows({
      "0..0",
      "0..0",
      "0000",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  ASSERT_EQ(extractor.regions(0).size(), 1U);
  const Region& r = extractor.regions(0)[0];
  EXPECT_EQ(r.area_px, 8);
  EXPECT_EQ(r.run_count, 5);
  EXPECT_EQ(r.x_max, 3);
  EXPECT_EQ(r.y_max, 2);
  EXPECT_FLOAT_EQ(r.centroid_x, 1.5F);
  EXPECT_FLOAT_EQ(r.centroid_y, 10.0F / 8.0F);
  expectRunsConsistent(extractor, image);
}

TEST(RegionExtractor, CombArmsMergeInALaterRow) {
  // Five teeth, joined right to left through a staircase, so the union-find
  // has to re-root components it already linked.
  const LabelImage image = imageFromRows({
      "0.0.0.0.0",
      "0.0.0.0.0",
      "0.0.0.000",
      "0.0.00000",
      "0.0000000",
      "000000000",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  ASSERT_EQ(extractor.regions(0).size(), 1U);
  EXPECT_EQ(extractor.regions(0)[0].area_px, 40);
  EXPECT_EQ(extractor.regions(0)[0].run_count, 5 + 5 + 4 + 3 + 2 + 1);
  expectRunsConsistent(extractor, image);
  EXPECT_EQ(sortedKeys(extractor.all()), floodFillRegions(image, 1));
}

TEST(RegionExtractor, SpiralIsOneRegion) {
  // The inner coil starts as its own component on row 2 and reaches the outer
  // one only on the last row.
  const LabelImage spiral = imageFromRows({
      "0000000",
      "......0",
      ".0000.0",
      ".0..0.0",
      ".0.00.0",
      ".0....0",
      ".000000",
  });
  RegionExtractor extractor;
  extractor.extract(spiral);
  ASSERT_EQ(extractor.regions(0).size(), 1U);
  EXPECT_EQ(extractor.regions(0)[0].area_px, 28);
  EXPECT_EQ(sortedKeys(extractor.all()), floodFillRegions(spiral, 1));
  expectRunsConsistent(extractor, spiral);

  // Cut the bottom-left corner and the coils stay apart.
  const LabelImage cut = imageFromRows({
      "0000000",
      "......0",
      ".0000.0",
      ".0..0.0",
      ".0.00.0",
      ".0....0",
      "..00000",
  });
  extractor.extract(cut);
  ASSERT_EQ(extractor.regions(0).size(), 2U);
  EXPECT_EQ(extractor.regions(0)[0].area_px, 17);
  EXPECT_EQ(extractor.regions(0)[1].area_px, 10);
  EXPECT_EQ(sortedKeys(extractor.all()), floodFillRegions(cut, 1));
}

TEST(RegionExtractor, DifferentColoursInterleavedDoNotMerge) {
  // Colour 1 sits between the two arms of colour 0 on the joining row.
  const LabelImage image = imageFromRows({
      "0.0",
      "010",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  EXPECT_EQ(extractor.regions(0).size(), 2U);
  EXPECT_EQ(extractor.regions(1).size(), 1U);
}

TEST(RegionExtractor, MinAreaFilters) {
  const LabelImage image = imageFromRows({
      "000.1",
      "000.1",
      "....1",
      "2.0..",
  });
  RegionExtractor extractor;
  extractor.extract(image, {.min_area_px = 3});
  ASSERT_EQ(extractor.regions(0).size(), 1U);
  EXPECT_EQ(extractor.regions(0)[0].area_px, 6);
  ASSERT_EQ(extractor.regions(1).size(), 1U);
  EXPECT_EQ(extractor.regions(1)[0].area_px, 3);
  EXPECT_TRUE(extractor.regions(2).empty());
  EXPECT_EQ(extractor.all().size(), 2U);

  extractor.extract(image, {.min_area_px = 4});
  EXPECT_EQ(extractor.all().size(), 1U);
  EXPECT_TRUE(extractor.regions(1).empty());

  extractor.extract(image, {.min_area_px = 0});
  EXPECT_EQ(extractor.all().size(), 4U);
}

TEST(RegionExtractor, SortsEachColourByAreaThenPosition) {
  const LabelImage image = imageFromRows({
      "1.00.1.0",
      "1....1.0",
      "..0.....",
      "0.0.0000",
      "1.......",
      "1.00.11.",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  const std::span<const Region> zeros = extractor.regions(0);
  ASSERT_EQ(zeros.size(), 6U);
  const std::vector<std::tuple<int, int, int>> expected_zeros = {{4, 4, 3}, {2, 2, 0}, {2, 7, 0},
                                                                 {2, 2, 2}, {2, 2, 5}, {1, 0, 3}};
  for (size_t i = 0; i < zeros.size(); ++i) {
    EXPECT_EQ(std::make_tuple(zeros[i].area_px, zeros[i].x_min, zeros[i].y_min), expected_zeros[i])
        << "zero region " << i;
  }
  const std::span<const Region> ones = extractor.regions(1);
  ASSERT_EQ(ones.size(), 4U);
  const std::vector<std::tuple<int, int, int>> expected_ones = {
      {2, 0, 0}, {2, 5, 0}, {2, 0, 4}, {2, 5, 5}};
  for (size_t i = 0; i < ones.size(); ++i) {
    EXPECT_EQ(std::make_tuple(ones[i].area_px, ones[i].x_min, ones[i].y_min), expected_ones[i])
        << "one region " << i;
  }
  expectOrdered(extractor);
  // Grouped by colour: all the zeros, then all the ones.
  EXPECT_EQ(extractor.all().data(), zeros.data());
  EXPECT_EQ(extractor.all().data() + zeros.size(), ones.data());
}

TEST(RegionExtractor, TieOnAreaAndCornerGoesToTheFirstInRasterOrder) {
  // Both regions have area 9 and bounding-box corner (0, 0); the square's first
  // pixel comes first in raster order.
  const LabelImage image = imageFromRows({
      "000.0",
      "000.0",
      "000.0",
      "....0",
      "00000",
  });
  RegionExtractor extractor;
  extractor.extract(image);
  const std::span<const Region> zeros = extractor.regions(0);
  ASSERT_EQ(zeros.size(), 2U);
  for (const Region& r : zeros) {
    EXPECT_EQ(r.area_px, 9);
    EXPECT_EQ(r.x_min, 0);
    EXPECT_EQ(r.y_min, 0);
  }
  EXPECT_EQ(zeros[0].x_max, 2);
  EXPECT_EQ(zeros[1].x_max, 4);
  EXPECT_EQ(sortedKeys(extractor.all()), floodFillRegions(image, 1));
}

TEST(RegionExtractor, EmptyAndUnlabelledImages) {
  RegionExtractor extractor;
  EXPECT_TRUE(extractor.all().empty());
  EXPECT_TRUE(extractor.regions(0).empty());

  extractor.extract(LabelImage{});
  EXPECT_TRUE(extractor.all().empty());
  EXPECT_TRUE(extractor.runs().empty());
  EXPECT_TRUE(extractor.regions(0).empty());

  extractor.extract(LabelImage(0, 5));
  EXPECT_TRUE(extractor.all().empty());

  extractor.extract(filledImage(37, 11, kUnlabeled));
  EXPECT_TRUE(extractor.all().empty());
  EXPECT_TRUE(extractor.runs().empty());
  EXPECT_TRUE(extractor.regions(kUnlabeled).empty());

  // Results of an earlier frame must not leak into an empty one.
  extractor.extract(filledImage(4, 4, 2));
  EXPECT_EQ(extractor.regions(2).size(), 1U);
  extractor.extract(filledImage(4, 4, kUnlabeled));
  EXPECT_TRUE(extractor.regions(2).empty());
  EXPECT_TRUE(extractor.all().empty());
}

TEST(RegionExtractor, SingleRowAndSingleColumn) {
  RegionExtractor extractor;
  const LabelImage row = imageFromRows({"0011.0000000000.2"});
  extractor.extract(row);
  ASSERT_EQ(extractor.regions(0).size(), 2U);
  EXPECT_EQ(extractor.regions(0)[0].area_px, 10);
  EXPECT_EQ(extractor.regions(0)[0].x_min, 5);
  EXPECT_EQ(extractor.regions(0)[0].x_max, 14);
  EXPECT_FLOAT_EQ(extractor.regions(0)[0].centroid_x, 9.5F);
  EXPECT_EQ(extractor.regions(0)[1].area_px, 2);
  EXPECT_EQ(extractor.regions(1).size(), 1U);
  EXPECT_EQ(extractor.regions(2).size(), 1U);
  EXPECT_EQ(extractor.regions(2)[0].x_min, 16);
  expectRunsConsistent(extractor, row);

  const LabelImage column = imageFromRows({"0", "0", "0", ".", "1", "0", "0"});
  extractor.extract(column);
  ASSERT_EQ(extractor.regions(0).size(), 2U);
  const Region& top = extractor.regions(0)[0];
  EXPECT_EQ(top.area_px, 3);
  EXPECT_EQ(top.y_min, 0);
  EXPECT_EQ(top.y_max, 2);
  EXPECT_EQ(top.run_count, 3);
  EXPECT_FLOAT_EQ(top.centroid_y, 1.0F);
  EXPECT_EQ(extractor.regions(0)[1].y_min, 5);
  EXPECT_EQ(extractor.regions(1).size(), 1U);

  const LabelImage pixel = imageFromRows({"4"});
  extractor.extract(pixel);
  ASSERT_EQ(extractor.all().size(), 1U);
  EXPECT_EQ(extractor.all()[0].area_px, 1);
}

TEST(RegionExtractor, RunsLongerThanAWordAndRowTails) {
  // Run boundaries at every offset within and across 8-byte words.
  RegionExtractor extractor;
  for (int width = 1; width <= 40; ++width) {
    for (int split = 0; split <= width; ++split) {
      LabelImage image(width, 2);
      for (int x = 0; x < width; ++x) {
        image.at(x, 0) = x < split ? 0 : 1;
        image.at(x, 1) = x < split ? kUnlabeled : 1;
      }
      extractor.extract(image);
      ASSERT_EQ(sortedKeys(extractor.all()), floodFillRegions(image, 1))
          << "width " << width << " split " << split;
      expectRunsConsistent(extractor, image);
    }
  }
}

TEST(RegionExtractor, CheckerboardIsAllSinglePixels) {
  constexpr int kW = 13;
  constexpr int kH = 9;
  LabelImage image(kW, kH);
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x)
      image.at(x, y) = static_cast<Label>((x + y) % 2);
  }
  RegionExtractor extractor;
  extractor.extract(image);
  EXPECT_EQ(extractor.all().size(), static_cast<size_t>(kW * kH));
  EXPECT_EQ(extractor.runs().size(), static_cast<size_t>(kW * kH));
  for (const Region& r : extractor.all())
    EXPECT_EQ(r.area_px, 1);
  expectOrdered(extractor);
}

// Blobs of random rectangles over noise, so that both large merged regions and
// many small ones appear.
LabelImage randomImage(std::mt19937& rng, int width, int height, int colors, double unlabelled) {
  LabelImage image(width, height);
  std::uniform_int_distribution<int> color_of(0, colors - 1);
  std::bernoulli_distribution blank(unlabelled);
  for (Label& l : image.data())
    l = blank(rng) ? kUnlabeled : static_cast<Label>(color_of(rng));
  std::uniform_int_distribution<int> rects(0, 6);
  const int count = rects(rng);
  for (int i = 0; i < count; ++i) {
    std::uniform_int_distribution<int> xs(0, width - 1);
    std::uniform_int_distribution<int> ys(0, height - 1);
    const int x0 = xs(rng), x1 = xs(rng), y0 = ys(rng), y1 = ys(rng);
    const Label color = blank(rng) ? kUnlabeled : static_cast<Label>(color_of(rng));
    for (int y = std::min(y0, y1); y <= std::max(y0, y1); ++y) {
      for (int x = std::min(x0, x1); x <= std::max(x0, x1); ++x)
        image.at(x, y) = color;
    }
  }
  return image;
}

TEST(RegionExtractorRandom, MatchesFloodFill) {
  std::mt19937 rng(20240611);
  RegionExtractor extractor;  // reused across sizes, as on the robot
  const std::vector<std::pair<int, int>> sizes = {{1, 1},   {1, 17}, {17, 1},    {3, 3},
                                                  {8, 8},   {9, 7},  {16, 16},   {31, 5},
                                                  {64, 48}, {5, 70}, {208, 160}, {33, 65}};
  const std::vector<int> color_counts = {1, 2, 3, 5, 254};
  const std::vector<double> blank_rates = {0.0, 0.2, 0.6};
  int trials = 0;
  for (const auto& [w, h] : sizes) {
    for (const int colors : color_counts) {
      for (const double blank : blank_rates) {
        for (int rep = 0; rep < 3; ++rep, ++trials) {
          const LabelImage image = randomImage(rng, w, h, colors, blank);
          const int min_area = rep == 2 ? 3 : 1;
          extractor.extract(image, {.min_area_px = min_area});
          ASSERT_EQ(sortedKeys(extractor.all()), floodFillRegions(image, min_area))
              << w << "x" << h << " colours " << colors << " blank " << blank << " rep " << rep;
          expectOrdered(extractor);
          expectRunsConsistent(extractor, image);
          if (HasFatalFailure()) return;
        }
      }
    }
  }
  EXPECT_EQ(trials, 12 * 5 * 3 * 3);
}

TEST(RegionExtractorRandom, OracleSeesWhatItShould) {
  // Guards the oracle itself, so a shared mistake cannot hide.
  const LabelImage image = imageFromRows({
      "00.1",
      "0..1",
      "1.11",
  });
  const std::vector<RegionKey> expected = {
      {0, 3, 0, 0, 1, 1, 1, 1, 2},
      {1, 1, 0, 2, 0, 2, 0, 2, 1},
      {1, 4, 2, 0, 3, 2, 3 + 3 + 2 + 3, 0 + 1 + 2 + 2, 3},
  };
  EXPECT_EQ(floodFillRegions(image, 1), expected);
}

}  // namespace
}  // namespace autochroma::vision

namespace autochroma::vision {
namespace {

TEST(RegionExtractor, UnlabelledRegionsOnRequest) {
  // An unlabelled 3x2 block inside colour 0: invisible by default, a region of
  // its own (colour kUnlabeled) when asked, and colour 0 is unaffected.
  LabelImage img(6, 4);
  std::fill(img.data().begin(), img.data().end(), Label{0});
  for (int y = 1; y < 3; ++y) {
    for (int x = 2; x < 5; ++x)
      img.at(x, y) = kUnlabeled;
  }
  RegionExtractor ex;
  ex.extract(img);
  EXPECT_TRUE(ex.regions(kUnlabeled).empty());
  ASSERT_EQ(ex.regions(0).size(), 1U);
  EXPECT_EQ(ex.regions(0)[0].area_px, 24 - 6);
  ex.extract(img, {.min_area_px = 1, .include_unlabeled = true});
  ASSERT_EQ(ex.regions(kUnlabeled).size(), 1U);
  const Region& hole = ex.regions(kUnlabeled)[0];
  EXPECT_EQ(hole.area_px, 6);
  EXPECT_EQ(hole.x_min, 2);
  EXPECT_EQ(hole.y_max, 2);
  EXPECT_EQ(ex.regions(0)[0].area_px, 18);
}

}  // namespace
}  // namespace autochroma::vision
