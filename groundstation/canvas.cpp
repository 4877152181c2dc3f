#define NCURSES_NOMACROS 1
#include "groundstation/canvas.hpp"

#include <curses.h>
#include <unistd.h>

#include <clocale>
#include <cstdio>

namespace autochroma::groundstation {

Canvas::Canvas() {
  std::setlocale(LC_ALL, "");
  initscr();
  cbreak();
  noecho();
  keypad(stdscr, TRUE);
  nodelay(stdscr, TRUE);
  curs_set(0);
  if (has_colors()) {
    start_color();
    use_default_colors();
    colors_ = COLORS;
  }
  truecolor_ = colors_ >= 8 && terminalHasTruecolor();
  // kNormal .. kSelected
  const short fg[] = {-1,           COLOR_BLUE, -1,          COLOR_BLACK, COLOR_GREEN,
                      COLOR_YELLOW, COLOR_RED,  COLOR_WHITE, COLOR_BLACK};
  const short bg[] = {-1, -1, -1, COLOR_CYAN, -1, -1, -1, COLOR_RED, COLOR_WHITE};
  for (size_t i = 0; i < sizeof fg / sizeof fg[0]; ++i)
    tone_pairs_.push_back(colors_ > 0 ? alloc_pair(fg[i], bg[i]) : 0);
}

Canvas::~Canvas() {
  endwin();
}

int Canvas::width() const {
  return getmaxx(stdscr);
}
int Canvas::height() const {
  return getmaxy(stdscr);
}

int Canvas::key() {
  const int k = wgetch(stdscr);
  if (k == KEY_RESIZE) invalidate();
  return k == ERR ? -1 : k;
}

void Canvas::beginFrame() {
  werase(stdscr);
  placed_.clear();
}

void Canvas::text(int y, int x, std::string_view s, int max_width, Tone tone) {
  if (y < 0 || y >= height() || x < 0 || x >= width() || max_width <= 0) return;
  const int room = std::min(max_width, width() - x);
  // Cut by code points so a multi-byte character is never split.
  std::string cut;
  int cols = 0;
  for (const char c : s) {
    if ((static_cast<unsigned char>(c) & 0xC0) != 0x80) {
      if (cols == room) break;
      ++cols;
    }
    cut += c;
  }
  const auto t = static_cast<size_t>(tone);
  attr_t attrs = A_NORMAL;
  if (tone == Tone::kBold || tone == Tone::kHeader || tone == Tone::kBanner) attrs |= A_BOLD;
  if (colors_ == 0 && (tone == Tone::kSelected || tone == Tone::kBanner)) attrs |= A_REVERSE;
  int pair = tone_pairs_[t];
  wattr_set(stdscr, attrs, static_cast<short>(pair), &pair);
  mvwaddstr(stdscr, y, x, cut.c_str());
  wattr_set(stdscr, A_NORMAL, 0, nullptr);
}

void Canvas::fill(int y, int x, int w, Tone tone) {
  text(y, x, std::string(static_cast<size_t>(std::max(0, w)), ' '), w, tone);
}

int Canvas::colorIndex(Rgb c) const {
  return colors_ >= 256 ? nearestXterm256(c) : nearestAnsi8(c);
}

int Canvas::pairFor(Rgb fg, Rgb bg) {
  if (colors_ == 0) return 0;
  const int pair = alloc_pair(colorIndex(fg), colorIndex(bg));
  return pair < 0 ? 0 : pair;
}

void Canvas::picture(const HalfBlockPicture& p, int y, int x) {
  for (int row = 0; row < p.rows && y + row < height(); ++row) {
    for (int col = 0; col < p.cols && x + col < width(); ++col) {
      const HalfBlockCell& c = p.at(col, row);
      int pair = pairFor(c.top, c.bottom);
      cchar_t cell;
      const wchar_t glyph[] = {colors_ > 0 ? L'\u2580' : L'#', L'\0'};
      setcchar(&cell, glyph, A_NORMAL, static_cast<short>(pair), &pair);
      mvwadd_wch(stdscr, y + row, x + col, &cell);
    }
  }
  placed_.push_back({p, y, x});
}

void Canvas::invalidate() {
  clearok(stdscr, TRUE);
  force_overlay_ = true;
}

void Canvas::present() {
  wnoutrefresh(stdscr);
  doupdate();
  if (!truecolor_) return;
  // Curses drew the 256-colour approximation; refine it where it changed.
  if (!force_overlay_ && placed_ == overlaid_) return;
  std::string escapes;
  for (const Placed& p : placed_)
    escapes += truecolorSequence(p.picture, p.x, p.y);
  size_t done = 0;
  while (done < escapes.size()) {
    const ssize_t n = ::write(STDOUT_FILENO, escapes.data() + done, escapes.size() - done);
    if (n <= 0) break;
    done += static_cast<size_t>(n);
  }
  overlaid_ = placed_;
  force_overlay_ = false;
}

}  // namespace autochroma::groundstation
