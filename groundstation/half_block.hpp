// Pictures in a terminal: each character cell shows two pixels stacked, the
// upper half block "▀" in the top pixel's colour over a background of the
// bottom pixel's. With COLORTERM=truecolor (or 24bit) the cells get their
// exact 24-bit colours; otherwise the nearest of the xterm 256-colour palette
// (or of the 8 basic colours on a poorer terminal).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vision/visualize.hpp"

namespace autochroma::groundstation {

struct Rgb {
  uint8_t r = 0, g = 0, b = 0;
  bool operator==(const Rgb&) const = default;
};

struct HalfBlockCell {
  Rgb top;
  Rgb bottom;
  bool operator==(const HalfBlockCell&) const = default;
};

// `image` scaled by nearest neighbour, aspect kept, to fit within `cols` x
// `rows` cells (2 * rows pixels high). Row-major; width() cells a row.
struct HalfBlockPicture {
  int cols = 0;
  int rows = 0;
  std::vector<HalfBlockCell> cells;
  const HalfBlockCell& at(int x, int y) const { return cells[static_cast<size_t>(y * cols + x)]; }
  bool operator==(const HalfBlockPicture&) const = default;
};
HalfBlockPicture toHalfBlocks(const vision::RgbImage& image, int cols, int rows);

// The xterm 256-colour index nearest to `c` (6x6x6 cube or the grey ramp).
int nearestXterm256(Rgb c);
// The nearest of the 8 ANSI colours (COLOR_BLACK .. COLOR_WHITE order).
int nearestAnsi8(Rgb c);

// Whether the terminal says it shows 24-bit colour (COLORTERM).
bool terminalHasTruecolor();

// Escape sequences that draw `picture` at 0-based (x, y) in 24-bit colour,
// saving and restoring the cursor and attributes around it (DECSC/DECRC), so
// ncurses' idea of the cursor stays right.
std::string truecolorSequence(const HalfBlockPicture& picture, int x, int y);

}  // namespace autochroma::groundstation
