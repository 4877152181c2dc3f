// The colour map as a picture an operator can read: one tile per slice of
// channel 0 (Y for a camera's map), each titled with the channel-0 values it
// holds, channel 1 (Cb) across and channel 2 (Cr) up with ticks 0-255; the
// first tile projects along channel 0 (the colour most of each column
// carries). A legend names every colour of the map. The tiles' cells are
// those of colorMapSlices(), unchanged.
#pragma once

#include <string>
#include <vector>

#include "vision/color_map.hpp"
#include "vision/picture_labels.hpp"
#include "vision/visualize.hpp"

namespace autochroma::vision {

struct ColorMapPictureOptions {
  int slices = 11;
  int columns = 4;
  int cell_px = 2;  // pixels a map cell, each way
  std::string title = "Colour map";
  std::vector<std::string> notes;
};

// The names of the map's three channels: Y Cb Cr, R G B or r g b.
std::array<std::string, 3> channelNames(ColorSpace space);
// The channel-0 values slice `slice` of `slices` shows, as "Y 116-117".
std::string sliceTitle(const ColorMap& map, int slice, int slices);

// A swatch and name for each colour, in displayColor's colours, then
// "unlabelled" in kUnlabeledDisplay: the legend of every segmented picture.
std::vector<LegendEntry> colorLegend(const std::vector<std::string>& names);

RgbImage colorMapPicture(const ColorMap& map, const ColorMapPictureOptions& options = {});

}  // namespace autochroma::vision
