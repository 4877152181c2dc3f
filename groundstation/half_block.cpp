#include "groundstation/half_block.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <string_view>

namespace autochroma::groundstation {
namespace {

constexpr std::array<int, 6> kCubeLevels{0, 95, 135, 175, 215, 255};

int distance2(Rgb a, int r, int g, int b) {
  const int dr = a.r - r, dg = a.g - g, db = a.b - b;
  return dr * dr + dg * dg + db * db;
}

int nearestLevel(uint8_t v) {
  int best = 0;
  for (int i = 1; i < 6; ++i) {
    if (std::abs(kCubeLevels[static_cast<size_t>(i)] - v) <
        std::abs(kCubeLevels[static_cast<size_t>(best)] - v))
      best = i;
  }
  return best;
}

Rgb pixel(const vision::RgbImage& image, int x, int y) {
  const uint8_t* p = image.at(x, y);
  return {p[0], p[1], p[2]};
}

}  // namespace

HalfBlockPicture toHalfBlocks(const vision::RgbImage& image, int cols, int rows) {
  HalfBlockPicture out;
  if (image.width <= 0 || image.height <= 0 || cols <= 0 || rows <= 0) return out;
  // One cell is one pixel wide and two high; a terminal cell is about twice
  // as high as wide, so the pixels come out square.
  const double scale = std::min(static_cast<double>(cols) / image.width,
                                static_cast<double>(2 * rows) / image.height);
  out.cols = std::max(1, static_cast<int>(image.width * scale));
  const int pixel_rows = std::max(2, static_cast<int>(image.height * scale));
  out.rows = (pixel_rows + 1) / 2;
  out.cells.resize(static_cast<size_t>(out.cols * out.rows));
  auto sample = [&](int cx, int py) {
    const int sx = std::min(image.width - 1, static_cast<int>((cx + 0.5) / scale));
    const int sy = std::min(image.height - 1, static_cast<int>((py + 0.5) / scale));
    return pixel(image, sx, sy);
  };
  for (int y = 0; y < out.rows; ++y) {
    for (int x = 0; x < out.cols; ++x) {
      HalfBlockCell& c = out.cells[static_cast<size_t>(y * out.cols + x)];
      c.top = sample(x, 2 * y);
      c.bottom = 2 * y + 1 < pixel_rows ? sample(x, 2 * y + 1) : Rgb{};
    }
  }
  return out;
}

int nearestXterm256(Rgb c) {
  const int ri = nearestLevel(c.r), gi = nearestLevel(c.g), bi = nearestLevel(c.b);
  const int cube = 16 + 36 * ri + 6 * gi + bi;
  const int cube_d =
      distance2(c, kCubeLevels[static_cast<size_t>(ri)], kCubeLevels[static_cast<size_t>(gi)],
                kCubeLevels[static_cast<size_t>(bi)]);
  // Greys 232..255 are 8, 18, .., 238.
  const int mean = (c.r + c.g + c.b) / 3;
  const int gi2 = std::clamp((mean - 8 + 5) / 10, 0, 23);
  const int grey = 8 + 10 * gi2;
  return distance2(c, grey, grey, grey) < cube_d ? 232 + gi2 : cube;
}

int nearestAnsi8(Rgb c) {
  int best = 0;
  int best_d = 1 << 30;
  for (int i = 0; i < 8; ++i) {
    // COLOR_RED = 1, COLOR_GREEN = 2, COLOR_BLUE = 4 (bits of the index).
    const int d = distance2(c, (i & 1) ? 205 : 0, (i & 2) ? 205 : 0, (i & 4) ? 205 : 0);
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

bool terminalHasTruecolor() {
  const char* v = std::getenv("COLORTERM");
  if (v == nullptr) return false;
  const std::string_view s(v);
  return s == "truecolor" || s == "24bit";
}

std::string truecolorSequence(const HalfBlockPicture& p, int x, int y) {
  std::string out = "\0337";  // DECSC
  char buf[64];
  for (int row = 0; row < p.rows; ++row) {
    std::snprintf(buf, sizeof buf, "\033[%d;%dH", y + row + 1, x + 1);
    out += buf;
    std::optional<HalfBlockCell> last;
    for (int col = 0; col < p.cols; ++col) {
      const HalfBlockCell& c = p.at(col, row);
      if (!last || !(*last == c)) {
        std::snprintf(buf, sizeof buf, "\033[38;2;%d;%d;%d;48;2;%d;%d;%dm", c.top.r, c.top.g,
                      c.top.b, c.bottom.r, c.bottom.g, c.bottom.b);
        out += buf;
        last = c;
      }
      out += "\u2580";
    }
  }
  out += "\033[0m\0338";  // reset, DECRC
  return out;
}

}  // namespace autochroma::groundstation
