// The terminal as the console draws on it: ncurses set up once (UTF-8, keys,
// colours), text and pictures put into curses' virtual screen, and present()
// sending only what changed. Pictures in 24-bit colour are written after
// curses' update as direct escape sequences, and only when they changed or
// curses may have drawn over them.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "groundstation/half_block.hpp"

namespace autochroma::groundstation {

enum class Tone { kNormal, kDim, kBold, kHeader, kGood, kWarn, kBad, kBanner, kSelected };

class Canvas {
 public:
  Canvas();   // initscr and friends
  ~Canvas();  // endwin
  Canvas(const Canvas&) = delete;
  Canvas& operator=(const Canvas&) = delete;

  int width() const;
  int height() const;
  // The next key, or -1 when none is waiting (never blocks).
  int key();

  void beginFrame();  // blank virtual screen
  void text(int y, int x, std::string_view s, int max_width, Tone tone = Tone::kNormal);
  void fill(int y, int x, int width, Tone tone);
  void picture(const HalfBlockPicture& p, int y, int x);
  void present();
  // After a resize or a full-screen overlay: repaint everything next time.
  void invalidate();
  bool truecolor() const { return truecolor_; }
  int colors() const { return colors_; }

 private:
  int pairFor(Rgb fg, Rgb bg);
  int colorIndex(Rgb c) const;

  bool truecolor_ = false;
  int colors_ = 0;
  std::vector<int> tone_pairs_;
  struct Placed {
    HalfBlockPicture picture;
    int y, x;
    bool operator==(const Placed&) const = default;
  };
  std::vector<Placed> placed_;    // this frame
  std::vector<Placed> overlaid_;  // last written as escapes
  bool force_overlay_ = true;
};

}  // namespace autochroma::groundstation
