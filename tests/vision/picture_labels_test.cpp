// Labelled pictures: the font, and labelPicture's page around a picture's
// pixels (which it must leave as they were).
#include "vision/picture_labels.hpp"

#include <gtest/gtest.h>

#include <set>

#include "support/picture_search.hpp"
#include "vision/picture_text.hpp"

namespace autochroma::vision {
namespace {

using testing::countColor;
using testing::countText;

RgbImage noise(int w, int h, uint32_t seed) {
  RgbImage im(w, h);
  for (uint8_t& b : im.rgb) {
    seed = seed * 1664525U + 1013904223U;
    b = static_cast<uint8_t>(seed >> 24);
  }
  return im;
}

PictureLabels everything() {
  PictureLabels l;
  l.title = "vehicle 2: Learning > Moving, a title long enough to wrap";
  l.x_axis = PictureAxis{"Cb", 0.0, 256.0, {0, 64, 128, 192, 255}, 0};
  l.y_axis = PictureAxis{"Cr", 0.0, 256.0, {0, 128, 255}, 0};
  l.legend = {{{{1, 2, 3}}, "odd"}, {{{250, 220, 30}}, "yellow"}, {{{96, 96, 96}}, "unlabelled"}};
  l.notes = {"exported 2026-12-24 23:10:05 UTC"};
  return l;
}

TEST(PictureText, EveryPrintableGlyphHasInkAndNoTwoAreAlike) {
  std::set<std::array<uint8_t, kGlyphHeight>> seen;
  for (int c = 33; c <= 126; ++c) {
    const auto rows = glyphRows(static_cast<char>(c));
    int ink = 0;
    for (uint8_t r : rows) {
      EXPECT_EQ(r & ~0x1F, 0) << "glyph " << char(c) << " wider than 5";
      ink += __builtin_popcount(r);
    }
    EXPECT_GT(ink, 0) << char(c);
    EXPECT_TRUE(seen.insert(rows).second) << "glyph " << char(c) << " repeats another";
  }
  for (uint8_t r : glyphRows(' '))
    EXPECT_EQ(r, 0);
  EXPECT_EQ(glyphRows('\n'), glyphRows('?'));
  // Descenders only where letters have them.
  EXPECT_NE(glyphRows('g')[7], 0);
  EXPECT_EQ(glyphRows('a')[7], 0);
}

TEST(PictureText, DrawsScaledInkOnlyWhereTheGlyphHasIt) {
  RgbImage im(40, 30);
  std::fill(im.rgb.begin(), im.rgb.end(), 255);
  drawText(im, 3, 2, "T", Color3{{200, 0, 0}}, 3);
  // T's top bar spans the glyph's 5 columns: 15 px at scale 3, 3 rows.
  EXPECT_EQ(countColor(im, Color3{{200, 0, 0}}), (5 + 6) * 9);
  EXPECT_EQ(im.at(3, 2)[0], 200);
  EXPECT_EQ(im.at(3 + 14, 4)[0], 200);
  EXPECT_EQ(im.at(3, 5)[1], 255);  // under the bar, left of the stem
  EXPECT_EQ(textWidth("T", 3), 15);
  EXPECT_EQ(textWidth("ab", 1), 11);
  // Off the image: clipped, no crash.
  drawText(im, -100, -100, "off", Color3{{0, 0, 0}}, 2);
  drawText(im, 35, 25, "edge", Color3{{0, 0, 0}}, 2);
}

TEST(PictureText, WrapsAtSpacesWithinTheWidth) {
  const auto lines = wrapText("one two three four five", textWidth("one two", 2), 2);
  ASSERT_EQ(lines.size(), 4U);
  EXPECT_EQ(lines[0], "one two");
  EXPECT_EQ(lines[1], "three");
  EXPECT_EQ(lines[2], "four");
  EXPECT_EQ(lines[3], "five");
  for (const std::string& l : wrapText("averyveryverylongword x", textWidth("abcde", 1), 1))
    EXPECT_LE(textWidth(l, 1), textWidth("abcde", 1)) << l;
}

TEST(LabelPicture, KeepsEveryDataPixelUnchanged) {
  const RgbImage data = noise(123, 77, 7);
  const LabelledPicture out = labelPicture(data, everything());
  ASSERT_GE(out.image.width, data.width + out.data_x);
  ASSERT_GE(out.image.height, data.height + out.data_y);
  EXPECT_GT(out.data_x, 0);
  EXPECT_GT(out.data_y, 0);
  for (int y = 0; y < data.height; ++y) {
    for (int x = 0; x < data.width; ++x) {
      ASSERT_TRUE(std::equal(data.at(x, y), data.at(x, y) + 3,
                             out.image.at(out.data_x + x, out.data_y + y)))
          << x << "," << y;
    }
  }
}

TEST(LabelPicture, TitleIsTheFontsRenderingAndLegendAndTicksArePresent) {
  const RgbImage data = noise(400, 200, 3);
  const PictureLabels labels = everything();
  const LabelledPicture out = labelPicture(data, labels);
  const int s = out.text_scale;
  ASSERT_EQ(s, 2);
  const std::vector<std::string> title =
      wrapText(labels.title, out.image.width - 2 * out.title_x, s);
  ASSERT_GE(title.size(), 2U);
  RgbImage expect(textWidth(title[0], s), textHeight(s));
  std::fill(expect.rgb.begin(), expect.rgb.end(), 255);
  drawText(expect, 0, 0, title[0], kLabelInk, s);
  for (int y = 0; y < expect.height; ++y) {
    ASSERT_TRUE(std::equal(expect.at(0, y), expect.at(0, y) + expect.width * 3,
                           out.image.at(out.title_x, out.title_y + y)))
        << "title row " << y;
  }
  EXPECT_EQ(countText(out.image, title[1], s), 1);
  for (const char* tick : {"64", "192", "Cb"})
    EXPECT_EQ(countText(out.image, tick, s), 1) << tick;
  EXPECT_EQ(countText(out.image, "255", s), 2);  // one per axis
  for (const char* name : {"odd", "yellow", "unlabelled"})
    EXPECT_EQ(countText(out.image, name, s), 1) << name;
  // The odd colour appears only as its swatch, inside a one-pixel outline.
  const int inner = kGlyphHeight * s - 2;
  EXPECT_EQ(countColor(out.image, Color3{{1, 2, 3}}) - countColor(data, Color3{{1, 2, 3}}),
            inner * inner);
  EXPECT_EQ(countText(out.image, "exported 2026-12-24 23:10:05 UTC", s), 1);
}

TEST(LabelPicture, TextGrowsWithTheWidth) {
  EXPECT_EQ(textScaleForWidth(70), 1);
  EXPECT_EQ(textScaleForWidth(299), 1);
  EXPECT_EQ(textScaleForWidth(300), 2);
  EXPECT_EQ(textScaleForWidth(699), 2);
  EXPECT_EQ(textScaleForWidth(700), 3);
  EXPECT_EQ(textScaleForWidth(1199), 3);
  EXPECT_EQ(textScaleForWidth(2000), 4);
  PictureLabels l;
  l.title = "Title";
  const LabelledPicture small = labelPicture(noise(100, 50, 1), l);
  const LabelledPicture big = labelPicture(noise(1300, 50, 1), l);
  EXPECT_EQ(small.text_scale, 1);
  EXPECT_EQ(big.text_scale, 4);
  EXPECT_EQ(countText(small.image, "Title", 1), 1);
  EXPECT_EQ(countText(big.image, "Title", 4), 1);
  EXPECT_EQ(countText(big.image, "Title", 1), 0);
  l.text_scale = 3;  // asked for: kept
  EXPECT_EQ(labelPicture(noise(100, 50, 1), l).text_scale, 3);
}

TEST(LabelPicture, ScaleUpAndGrid) {
  const RgbImage a = noise(3, 2, 5);
  const RgbImage big = scaleUp(a, 4);
  ASSERT_EQ(big.width, 12);
  ASSERT_EQ(big.height, 8);
  EXPECT_TRUE(std::equal(a.at(2, 1), a.at(2, 1) + 3, big.at(11, 7)));
  EXPECT_TRUE(std::equal(a.at(1, 0), a.at(1, 0) + 3, big.at(4, 3)));
  const RgbImage g = gridOf({a, a, a}, 2, 1);
  EXPECT_EQ(g.width, 7);
  EXPECT_EQ(g.height, 5);
  EXPECT_TRUE(std::equal(a.at(0, 0), a.at(0, 0) + 3, g.at(0, 3)));
  EXPECT_EQ(g.at(6, 4)[0], 255);  // the empty fourth cell is white
}

}  // namespace
}  // namespace autochroma::vision
