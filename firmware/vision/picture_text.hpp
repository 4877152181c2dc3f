// Text in the pictures the tools write: a 5 x 8 bitmap font of our own for
// printable ASCII, drawn into RgbImage. The vision core and the ground station
// write PNGs without OpenCV (png_encoder.hpp says why), so cv::putText is not
// there to use; and one font everywhere makes every picture read alike.
//
// A glyph is 5 columns by 8 rows: rows 0-6 hold capitals and digits (row 6
// the baseline), row 7 the descenders of g, j, p, q, y. Text advances 6
// columns a character and 10 rows a line, times `scale` (each font pixel
// becomes scale x scale image pixels). Characters outside 32..126 draw as '?'.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "vision/color_space.hpp"
#include "vision/visualize.hpp"

namespace autochroma::vision {

inline constexpr int kGlyphWidth = 5;
inline constexpr int kGlyphHeight = 8;
inline constexpr int kGlyphAdvance = 6;  // glyph plus one column of space
inline constexpr int kLineAdvance = 10;  // glyph plus two rows of space

// The glyph's rows, top first; bit 4 is the leftmost column.
std::array<uint8_t, kGlyphHeight> glyphRows(char c);

// Size of one line of text in image pixels (no trailing space column).
int textWidth(std::string_view text, int scale = 1);
inline int textHeight(int scale = 1) {
  return kGlyphHeight * scale;
}

// Draws one line with its top-left corner at (x, y); pixels outside the image
// are skipped. Only ink is drawn: the background stays as it was.
void drawText(RgbImage& image, int x, int y, std::string_view text, Color3 ink, int scale = 1);
// The same turned a quarter counter-clockwise, reading bottom to top, with the
// bottom-left of the text's box at (x, y): for a vertical axis's name.
void drawTextUp(RgbImage& image, int x, int y, std::string_view text, Color3 ink, int scale = 1);

// Splits `text` into lines at most `max_width_px` wide at `scale`, breaking at
// spaces; a word wider than the limit is cut. Never returns an empty list for
// non-empty text.
std::vector<std::string> wrapText(std::string_view text, int max_width_px, int scale = 1);

}  // namespace autochroma::vision
