// Pictures for people: display colours, label images, side-by-side layout and
// the colour-map slice grid, checked pixel by pixel on small hand-built inputs.
#include "vision/visualize.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

#include "vision/color_space.hpp"

namespace autochroma::vision {
namespace {

Color3 pixelAt(const RgbImage& image, int x, int y) {
  const uint8_t* p = image.at(x, y);
  return Color3{{p[0], p[1], p[2]}};
}

RgbImage filled(int w, int h, Color3 c) {
  RgbImage image(w, h);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      uint8_t* p = image.at(x, y);
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
  }
  return image;
}

constexpr Color3 kWhite{{255, 255, 255}};

TEST(DisplayColor, KnownNamesHaveFixedColours) {
  EXPECT_EQ(displayColor("pink", 0), (Color3{{255, 105, 180}}));
  EXPECT_EQ(displayColor("green", 7), (Color3{{40, 150, 60}}));
  EXPECT_EQ(displayColor("black", 8), (Color3{{15, 15, 15}}));
  EXPECT_EQ(displayColor("dark_blue", 5), (Color3{{20, 30, 120}}));
  EXPECT_EQ(displayColor("white", 6), (Color3{{245, 245, 245}}));
  // The label does not matter for a known name.
  EXPECT_EQ(displayColor("green", 0), displayColor("green", 200));
}

TEST(DisplayColor, UnknownNamesFallBackToThePaletteByLabel) {
  EXPECT_EQ(displayColor("teal", 0), (Color3{{230, 25, 75}}));
  EXPECT_EQ(displayColor("teal", 1), (Color3{{60, 180, 75}}));
  // The palette repeats every 8 labels, whatever the name.
  EXPECT_EQ(displayColor("teal", 9), displayColor("mauve", 1));
  EXPECT_EQ(displayColor("", 3), displayColor("x", 11));
  // Names match exactly: no case folding, no prefixes.
  EXPECT_EQ(displayColor("Green", 0), displayColor("teal", 0));
  EXPECT_EQ(displayColor("greenish", 0), displayColor("teal", 0));
  std::set<std::array<uint8_t, 3>> distinct;
  for (Label l = 0; l < 8; ++l) {
    const Color3 c = displayColor("unknown", l);
    EXPECT_NE(c, kUnlabeledDisplay) << int{l};
    distinct.insert(c.c);
  }
  EXPECT_EQ(distinct.size(), 8U);
}

TEST(LabelsToRgb, DrawsEachLabelInItsColourAndUnlabelledInGrey) {
  const ColorMap map(Quantizer{}, {"pink", "mystery"});
  LabelImage labels(3, 2);
  labels.at(0, 0) = 0;
  labels.at(1, 0) = 1;
  labels.at(2, 0) = kUnlabeled;
  labels.at(0, 1) = 1;
  labels.at(1, 1) = 7;  // not one of the map's colours
  labels.at(2, 1) = 0;
  const RgbImage rgb = labelsToRgb(labels, map);
  ASSERT_EQ(rgb.width, 3);
  ASSERT_EQ(rgb.height, 2);
  ASSERT_EQ(rgb.rgb.size(), 3U * 2U * 3U);
  EXPECT_EQ(pixelAt(rgb, 0, 0), displayColor("pink", 0));
  EXPECT_EQ(pixelAt(rgb, 1, 0), displayColor("mystery", 1));
  EXPECT_EQ(pixelAt(rgb, 2, 0), kUnlabeledDisplay);
  EXPECT_EQ(pixelAt(rgb, 0, 1), displayColor("mystery", 1));
  EXPECT_EQ(pixelAt(rgb, 1, 1), kUnlabeledDisplay);
  EXPECT_EQ(pixelAt(rgb, 2, 1), displayColor("pink", 0));
}

TEST(FrameToRgb, ConvertsEachPixelAndHonoursTheStride) {
  // 2 x 2 pixels in rows of 9 bytes (one pixel of padding).
  const std::vector<Color3> rgb{{{200, 10, 10}}, {{0, 0, 0}}, {{255, 255, 255}}, {{30, 160, 70}}};
  std::vector<uint8_t> buffer(18, 0xAB);
  for (int i = 0; i < 4; ++i) {
    const Color3 ycc = rgbToYcbcr(rgb[static_cast<size_t>(i)]);
    uint8_t* p = buffer.data() + (i / 2) * 9 + (i % 2) * 3;
    p[0] = ycc[0];
    p[1] = ycc[1];
    p[2] = ycc[2];
  }
  const hal::FrameView view{buffer.data(), 2, 2, 9, 0, 0};
  const RgbImage out = frameToRgb(view);
  ASSERT_EQ(out.width, 2);
  ASSERT_EQ(out.height, 2);
  for (int i = 0; i < 4; ++i) {
    const Color3 got = pixelAt(out, i % 2, i / 2);
    const Color3 want = rgb[static_cast<size_t>(i)];
    for (int ch = 0; ch < 3; ++ch) {
      EXPECT_LE(std::abs(got[ch] - want[ch]), 2) << "pixel " << i << " channel " << ch;
    }
  }
}

TEST(SideBySide, SizesAndPlacesImagesTopAlignedWithAGap) {
  const Color3 red{{200, 0, 0}};
  const Color3 blue{{0, 0, 200}};
  const RgbImage a = filled(3, 2, red);
  const RgbImage b = filled(2, 4, blue);
  const RgbImage out = sideBySide({&a, &b}, 4);
  ASSERT_EQ(out.width, 3 + 4 + 2);
  ASSERT_EQ(out.height, 4);
  ASSERT_EQ(out.rgb.size(), 9U * 4U * 3U);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      Color3 want = kWhite;  // gap and the area below the shorter image
      if (x < 3 && y < 2) want = red;
      if (x >= 7) want = blue;
      EXPECT_EQ(pixelAt(out, x, y), want) << "x " << x << " y " << y;
    }
  }
}

TEST(SideBySide, KeepsContentAndHandlesDegenerateCases) {
  RgbImage a(2, 1);
  a.at(0, 0)[0] = 1;
  a.at(1, 0)[2] = 2;
  const RgbImage one = sideBySide({&a});
  EXPECT_EQ(one.width, 2);
  EXPECT_EQ(one.height, 1);
  EXPECT_EQ(one.rgb, a.rgb);
  const RgbImage no_gap = sideBySide({&a, &a, &a}, 0);
  EXPECT_EQ(no_gap.width, 6);
  EXPECT_EQ(pixelAt(no_gap, 4, 0), pixelAt(a, 0, 0));
  EXPECT_EQ(pixelAt(no_gap, 5, 0), pixelAt(a, 1, 0));
  const RgbImage none = sideBySide({});
  EXPECT_EQ(none.width, 0);
  EXPECT_EQ(none.height, 0);
  EXPECT_TRUE(none.rgb.empty());
}

TEST(ColorMapSlices, DefaultLayoutSize) {
  // 11 slices + the projection = 12 tiles of 128 x 128 cells at 2 px a cell,
  // 4 columns and 3 rows with 4 px gaps.
  const ColorMap map(Quantizer{}, {"pink"});
  const RgbImage out = colorMapSlices(map);
  EXPECT_EQ(out.width, 4 * 256 + 3 * 4);
  EXPECT_EQ(out.height, 3 * 256 + 2 * 4);
  ASSERT_EQ(out.rgb.size(), static_cast<size_t>(out.width) * out.height * 3);
  // An empty map: every tile grey, every gap white.
  EXPECT_EQ(pixelAt(out, 0, 0), kUnlabeledDisplay);
  EXPECT_EQ(pixelAt(out, 255, 255), kUnlabeledDisplay);
  EXPECT_EQ(pixelAt(out, 257, 10), kWhite);
  EXPECT_EQ(pixelAt(out, 10, 258), kWhite);
  EXPECT_EQ(pixelAt(out, out.width - 1, out.height - 1), kUnlabeledDisplay);
}

TEST(ColorMapSlices, LayoutSizeFollowsArguments) {
  const ColorMap map(Quantizer{{4, 5, 3}}, {});
  // 3 slices + projection = 4 tiles in 3 columns: 2 rows of 32 x 8 cells, 1 px a cell.
  const RgbImage out = colorMapSlices(map, 3, 3, 1);
  EXPECT_EQ(out.width, 3 * 32 + 2 * 4);
  EXPECT_EQ(out.height, 2 * 8 + 4);
  // The unused places of the last row stay white.
  EXPECT_EQ(pixelAt(out, 36 + 5, 12 + 3), kWhite);
}

TEST(ColorMapSlices, OneGaussianShowsInTheProjectionAtItsChroma) {
  ColorMap map(Quantizer{}, {"green"});
  const std::vector<ColorModel> models{
      GaussianModel::fromParameters({120, 100, 90}, {16, 16, 16}, 1000)};
  // A 3-sigma gate: the swapped chroma below lies 3.5 sigma from the mean.
  map.update(models, ColorMapParams{.sigma_gate = 3});
  ASSERT_GT(map.cellCount(0), 0U);
  const RgbImage out = colorMapSlices(map);
  const Color3 green = displayColor("green", 0);
  // Cb 100 -> cell 50 across, Cr 90 -> cell 45 up from the bottom, 2 px a cell.
  const int x = 50 * 2;
  const int y = (127 - 45) * 2;
  for (int dy = 0; dy < 2; ++dy) {
    for (int dx = 0; dx < 2; ++dx)
      EXPECT_EQ(pixelAt(out, x + dx, y + dy), green);
  }
  // Far from the mean in chroma, and mirrored (Cr up, not down): grey.
  EXPECT_EQ(pixelAt(out, 10 * 2, (127 - 10) * 2), kUnlabeledDisplay);
  EXPECT_EQ(pixelAt(out, x, 45 * 2), kUnlabeledDisplay);               // Cr 164
  EXPECT_EQ(pixelAt(out, 45 * 2, (127 - 50) * 2), kUnlabeledDisplay);  // Cb and Cr swapped
  // The darkest slice (Y about 5) is far below the mean's Y of 120: grey there.
  const int tile1_x = 256 + 4;
  EXPECT_EQ(pixelAt(out, tile1_x + x, y), kUnlabeledDisplay);
}

TEST(ColorMapSlices, ProjectionVotesAndSlicesSampleY) {
  // 4 bits a channel, 1 px a cell, 3 slices at Y cells 2, 8 and 13.
  ColorMap map(Quantizer{{4, 4, 4}}, {"pink", "yellow"});
  const Quantizer& q = map.quantizer();
  auto cells = map.mutableCells();
  // Column (Cb 3, Cr 12): 10 pink cells beat 6 yellow ones.
  for (uint32_t c0 = 0; c0 < 16; ++c0)
    cells[q.index(c0, 3, 12)] = c0 < 10 ? 0 : 1;
  // Column (Cb 7, Cr 1): one yellow cell beats 15 unlabelled ones.
  cells[q.index(8, 7, 1)] = 1;
  const RgbImage out = colorMapSlices(map, 3, 4, 1);
  ASSERT_EQ(out.width, 4 * 16 + 3 * 4);
  ASSERT_EQ(out.height, 16);
  const Color3 pink = displayColor("pink", 0);
  const Color3 yellow = displayColor("yellow", 1);
  auto tile = [&](int t, int c1, int c2) { return pixelAt(out, t * 20 + c1, 15 - c2); };
  EXPECT_EQ(tile(0, 3, 12), pink);
  EXPECT_EQ(tile(0, 7, 1), yellow);
  EXPECT_EQ(tile(0, 3, 11), kUnlabeledDisplay);
  // Slices at Y cells (2s + 1) * 16 / 6: 2, 8, 13.
  EXPECT_EQ(tile(1, 3, 12), pink);
  EXPECT_EQ(tile(2, 3, 12), pink);
  EXPECT_EQ(tile(3, 3, 12), yellow);
  EXPECT_EQ(tile(1, 7, 1), kUnlabeledDisplay);
  EXPECT_EQ(tile(2, 7, 1), yellow);
  EXPECT_EQ(tile(3, 7, 1), kUnlabeledDisplay);
}

}  // namespace
}  // namespace autochroma::vision
