#include "vision/picture_text.hpp"

#include <algorithm>

namespace autochroma::vision {
namespace {

// One glyph per printable ASCII character, 32 (space) to 126 (~): eight rows
// of five bits, row 0 in the highest five bits of the 40.
constexpr std::array<uint64_t, 95> kGlyphs{{
    0x0000000000ull,  // ' '
    0x2108420080ull,  // '!'
    0x5280000000ull,  // '"'
    0x52BEAFA940ull,  // '#'
    0x23E8E2F880ull,  // '$'
    0xC644444C60ull,  // '%'
    0x64A88AC9A0ull,  // '&'
    0x2100000000ull,  // '''
    0x1110841040ull,  // '('
    0x4104211100ull,  // ')'
    0x012AEA9000ull,  // '*'
    0x0109F21000ull,  // '+'
    0x0000001088ull,  // ','
    0x0001F00000ull,  // '-'
    0x0000000080ull,  // '.'
    0x0884442200ull,  // '/'
    0x74675CC5C0ull,  // '0'
    0x23084211C0ull,  // '1'
    0x74422223E0ull,  // '2'
    0xF88820C5C0ull,  // '3'
    0x11952F8840ull,  // '4'
    0xFC3C10C5C0ull,  // '5'
    0x3221E8C5C0ull,  // '6'
    0xF844442100ull,  // '7'
    0x7462E8C5C0ull,  // '8'
    0x7462F08980ull,  // '9'
    0x0008001000ull,  // ':'
    0x0008001088ull,  // ';'
    0x1111041040ull,  // '<'
    0x003E0F8000ull,  // '='
    0x4104111100ull,  // '>'
    0x7442220080ull,  // '?'
    0x746F5BC1C0ull,  // '@'
    0x7463F8C620ull,  // 'A'
    0xF463E8C7C0ull,  // 'B'
    0x74610845C0ull,  // 'C'
    0xE4A318CB80ull,  // 'D'
    0xFC21E843E0ull,  // 'E'
    0xFC21E84200ull,  // 'F'
    0x746178C5E0ull,  // 'G'
    0x8C63F8C620ull,  // 'H'
    0x71084211C0ull,  // 'I'
    0x3884214980ull,  // 'J'
    0x8CA98A4A20ull,  // 'K'
    0x84210843E0ull,  // 'L'
    0x8EEB58C620ull,  // 'M'
    0x8C7359C620ull,  // 'N'
    0x746318C5C0ull,  // 'O'
    0xF463E84200ull,  // 'P'
    0x74631AC9A0ull,  // 'Q'
    0xF463EA4A20ull,  // 'R'
    0x7C20E087C0ull,  // 'S'
    0xF908421080ull,  // 'T'
    0x8C6318C5C0ull,  // 'U'
    0x8C6318A880ull,  // 'V'
    0x8C635AD540ull,  // 'W'
    0x8C54454620ull,  // 'X'
    0x8C54421080ull,  // 'Y'
    0xF8444443E0ull,  // 'Z'
    0x72108421C0ull,  // '['
    0x8210410820ull,  // '\'
    0x70842109C0ull,  // ']'
    0x22A2000000ull,  // '^'
    0x000000001Full,  // '_'
    0x4100000000ull,  // '`'
    0x001C17C5E0ull,  // 'a'
    0x843D18C7C0ull,  // 'b'
    0x001D0845C0ull,  // 'c'
    0x085F18C5E0ull,  // 'd'
    0x001D1FC1C0ull,  // 'e'
    0x3251C42100ull,  // 'f'
    0x001F18BC2Eull,  // 'g'
    0x842D98C620ull,  // 'h'
    0x20184211C0ull,  // 'i'
    0x100C210A4Cull,  // 'j'
    0x84254C5240ull,  // 'k'
    0x61084211C0ull,  // 'l'
    0x00355AD6A0ull,  // 'm'
    0x002D98C620ull,  // 'n'
    0x001D18C5C0ull,  // 'o'
    0x003D18FA10ull,  // 'p'
    0x001F18BC21ull,  // 'q'
    0x002D984200ull,  // 'r'
    0x001F0707C0ull,  // 's'
    0x42388424C0ull,  // 't'
    0x002318CDA0ull,  // 'u'
    0x002318A880ull,  // 'v'
    0x00231AD540ull,  // 'w'
    0x0022A22A20ull,  // 'x'
    0x002318BC2Eull,  // 'y'
    0x003E2223E0ull,  // 'z'
    0x1108821040ull,  // '{'
    0x2108421080ull,  // '|'
    0x4108221100ull,  // '}'
    0x0011510000ull,  // '~'
}};

void plot(RgbImage& image, int x, int y, Color3 ink, int scale) {
  for (int dy = 0; dy < scale; ++dy) {
    const int py = y + dy;
    if (py < 0 || py >= image.height) continue;
    for (int dx = 0; dx < scale; ++dx) {
      const int px = x + dx;
      if (px < 0 || px >= image.width) continue;
      uint8_t* p = image.at(px, py);
      p[0] = ink[0];
      p[1] = ink[1];
      p[2] = ink[2];
    }
  }
}

// Calls ink(column, row) for every inked font pixel of `text`, in font pixels
// from the top-left of the first glyph.
template <typename Ink>
void forEachInk(std::string_view text, Ink ink) {
  int column = 0;
  for (const char c : text) {
    const std::array<uint8_t, kGlyphHeight> rows = glyphRows(c);
    for (int r = 0; r < kGlyphHeight; ++r) {
      for (int b = 0; b < kGlyphWidth; ++b) {
        if ((rows[static_cast<size_t>(r)] >> (kGlyphWidth - 1 - b)) & 1U) ink(column + b, r);
      }
    }
    column += kGlyphAdvance;
  }
}

}  // namespace

std::array<uint8_t, kGlyphHeight> glyphRows(char c) {
  const auto code = static_cast<unsigned char>(c);
  const uint64_t bits = (code >= 32 && code <= 126) ? kGlyphs[code - 32U] : kGlyphs['?' - 32];
  std::array<uint8_t, kGlyphHeight> rows{};
  for (int r = 0; r < kGlyphHeight; ++r)
    rows[static_cast<size_t>(r)] =
        static_cast<uint8_t>((bits >> (5 * (kGlyphHeight - 1 - r))) & 0x1FU);
  return rows;
}

int textWidth(std::string_view text, int scale) {
  if (text.empty()) return 0;
  return (static_cast<int>(text.size()) * kGlyphAdvance - 1) * scale;
}

void drawText(RgbImage& image, int x, int y, std::string_view text, Color3 ink, int scale) {
  forEachInk(text,
             [&](int col, int row) { plot(image, x + col * scale, y + row * scale, ink, scale); });
}

void drawTextUp(RgbImage& image, int x, int y, std::string_view text, Color3 ink, int scale) {
  // Font column c goes up from the bottom; font row r goes right from x.
  forEachInk(text, [&](int col, int row) {
    plot(image, x + row * scale, y - (col + 1) * scale, ink, scale);
  });
}

std::vector<std::string> wrapText(std::string_view text, int max_width_px, int scale) {
  const int max_chars = std::max(1, (max_width_px / std::max(1, scale) + 1) / kGlyphAdvance);
  std::vector<std::string> lines;
  std::string line;
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && text[i] == ' ')
      ++i;
    size_t end = text.find(' ', i);
    if (end == std::string_view::npos) end = text.size();
    std::string_view word = text.substr(i, end - i);
    i = end;
    if (word.empty()) break;
    while (!word.empty()) {
      const size_t room = line.empty()
                              ? static_cast<size_t>(max_chars)
                              : static_cast<size_t>(max_chars) -
                                    std::min(line.size() + 1, static_cast<size_t>(max_chars));
      if (word.size() <= room) {
        if (!line.empty()) line += ' ';
        line += word;
        word = {};
      } else if (line.empty()) {
        line = word.substr(0, room);  // a word longer than a line is cut
        word.remove_prefix(room);
        lines.push_back(std::move(line));
        line.clear();
      } else {
        lines.push_back(std::move(line));
        line.clear();
      }
    }
  }
  if (!line.empty() || lines.empty()) lines.push_back(std::move(line));
  return lines;
}

}  // namespace autochroma::vision
