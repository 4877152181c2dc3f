// Finding text and colours in a labelled picture, for tests: where the
// font's rendering of a string appears exactly (its ink in kLabelInk, the
// rest of its box white), and how many pixels have a colour.
#pragma once

#include <string_view>

#include "vision/picture_labels.hpp"
#include "vision/picture_text.hpp"

namespace autochroma::testing {

// How many places in `page` hold `text` drawn by drawText at `scale` on white.
inline int countText(const vision::RgbImage& page, std::string_view text, int scale) {
  const int w = vision::textWidth(text, scale);
  const int h = vision::textHeight(scale);
  vision::RgbImage stamp(w, h);
  std::fill(stamp.rgb.begin(), stamp.rgb.end(), 255);
  vision::drawText(stamp, 0, 0, text, vision::kLabelInk, scale);
  int found = 0;
  for (int y = 0; y + h <= page.height; ++y) {
    for (int x = 0; x + w <= page.width; ++x) {
      bool same = true;
      for (int sy = 0; sy < h && same; ++sy) {
        same = std::equal(stamp.at(0, sy), stamp.at(0, sy) + static_cast<size_t>(w) * 3,
                          page.at(x, y + sy));
      }
      found += same ? 1 : 0;
    }
  }
  return found;
}

inline int countColor(const vision::RgbImage& image, vision::Color3 c) {
  int n = 0;
  for (size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    n += (image.rgb[i] == c[0] && image.rgb[i + 1] == c[1] && image.rgb[i + 2] == c[2]) ? 1 : 0;
  return n;
}

}  // namespace autochroma::testing
