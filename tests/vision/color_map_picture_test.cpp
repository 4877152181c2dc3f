// The labelled colour map: every tile titled with the Y values it holds, Cb
// and Cr axes with ticks on every tile, a legend naming every colour, and
// the cells of colorMapSlices() unchanged.
#include "vision/color_map_picture.hpp"

#include <gtest/gtest.h>

#include "support/picture_search.hpp"

namespace autochroma::vision {
namespace {

using testing::countColor;
using testing::countText;

ColorMap smallMap() {
  ColorMap map(Quantizer{}, {"pink", "yellow", "mystery"});
  auto cells = map.mutableCells();
  std::fill(cells.begin(), cells.end(), kUnlabeled);
  const Quantizer& q = map.quantizer();
  // A pink block over every Y, at Cb 80-99, Cr 160-179; yellow only at bright Y.
  for (uint32_t y = 0; y < 128; ++y) {
    for (uint32_t b = 40; b < 50; ++b) {
      for (uint32_t r = 80; r < 90; ++r)
        cells[q.index(y, b, r)] = 0;
    }
  }
  for (uint32_t y = 100; y < 128; ++y)
    cells[q.index(y, 10, 70)] = 1;
  return map;
}

TEST(ColorMapPicture, SliceTitlesNameTheYValuesTheyShow) {
  const ColorMap map = smallMap();
  // 7 bits: two Y values a cell; slice s shows cell (2s + 1) * 128 / 22.
  EXPECT_EQ(sliceTitle(map, 0, 11), "Y 10-11");
  EXPECT_EQ(sliceTitle(map, 5, 11), "Y 128-129");
  EXPECT_EQ(sliceTitle(map, 10, 11), "Y 244-245");
  const ColorMap eight(Quantizer{{8, 6, 6}}, {});
  EXPECT_EQ(sliceTitle(eight, 0, 4), "Y 32");
  EXPECT_EQ(channelNames(ColorSpace::kRgb)[1], "G");
}

TEST(ColorMapPicture, EveryTileHasItsTitleAxesAndTicksAndTheLegendNamesEveryColour) {
  const ColorMap map = smallMap();
  const RgbImage page = colorMapPicture(map, {.notes = {"a note"}});
  const int s = 2;  // 256-px tiles
  for (int t = 0; t < 11; ++t)
    EXPECT_EQ(countText(page, sliceTitle(map, t, 11), s), 1) << t;
  EXPECT_EQ(countText(page, "all Y: most common", s), 1);
  EXPECT_EQ(countText(page, "Cb", s), 12);
  EXPECT_EQ(countText(page, "255", s), 24);  // both axes of every tile
  EXPECT_EQ(countText(page, "192", s), 24);
  EXPECT_EQ(countText(page, "64", s), 24);
  for (const char* name : {"pink", "yellow", "mystery (no cells)", "unlabelled", "a note"})
    EXPECT_EQ(countText(page, name, s + 1), 1) << name;
}

TEST(ColorMapPicture, TheCellsAreThoseOfTheSlicesPlusOneSwatchEach) {
  const ColorMap map = smallMap();
  const RgbImage slices = colorMapSlices(map, 11, 4, 2);
  const RgbImage page = colorMapPicture(map);
  const int swatch = kGlyphHeight * 3 - 2;  // the legend's text scale is 3
  for (Label l : {Label{0}, Label{1}}) {
    const Color3 c = displayColor(map.colorNames()[l], l);
    EXPECT_GT(countColor(slices, c), 0);
    EXPECT_EQ(countColor(page, c), countColor(slices, c) + swatch * swatch) << int{l};
  }
}

}  // namespace
}  // namespace autochroma::vision
