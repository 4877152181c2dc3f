// Pictures for people: label images and colour-map slices as RGB images, in
// the colours the labels name. Everything here is for looking at, not for the
// per-frame path.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "hal/frame.hpp"
#include "vision/color_map.hpp"
#include "vision/label_image.hpp"

namespace autochroma::vision {

struct RgbImage {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgb;  // packed R, G, B

  RgbImage() = default;
  RgbImage(int w, int h) : width(w), height(h), rgb(static_cast<size_t>(w) * h * 3, 0) {}
  uint8_t* at(int x, int y) { return rgb.data() + (static_cast<size_t>(y) * width + x) * 3; }
  const uint8_t* at(int x, int y) const {
    return rgb.data() + (static_cast<size_t>(y) * width + x) * 3;
  }
};

// Display colour of a colour name ("pink", "dark_blue", ...); names it does not
// know get a distinct colour from a fixed palette by label.
Color3 displayColor(std::string_view name, Label label);
// The grey that unlabelled pixels and cells are drawn in.
inline constexpr Color3 kUnlabeledDisplay{{96, 96, 96}};

RgbImage frameToRgb(const hal::FrameView& frame);
RgbImage labelsToRgb(const LabelImage& labels, const ColorMap& map);
// Images side by side, with a gap, top-aligned.
RgbImage sideBySide(const std::vector<const RgbImage*>& images, int gap_px = 4);

// The colour map as a grid of channel-1 x channel-2 tiles (Cb across, Cr up),
// `scale` pixels a cell. The first tile projects along channel 0 (Y): each
// cell shows the colour most of its Y column carries, so every learnt colour
// is visible at once. The others are slices at `slices` evenly spaced Y values,
// darkest first, left to right and top to bottom.
RgbImage colorMapSlices(const ColorMap& map, int slices = 11, int columns = 4, int scale = 2);

}  // namespace autochroma::vision
