#include "vision/color_map_picture.hpp"

#include <algorithm>

#include "vision/picture_labels.hpp"

namespace autochroma::vision {
namespace {

// Tile `tile` of colorMapSlices() laid out in one row (tile_w + 4 px apart).
RgbImage cropTile(const RgbImage& row, int tile, int tile_w, int tile_h) {
  RgbImage out(tile_w, tile_h);
  const int ox = tile * (tile_w + 4);
  for (int y = 0; y < tile_h; ++y)
    std::copy_n(row.at(ox, y), static_cast<size_t>(tile_w) * 3, out.at(0, y));
  return out;
}

}  // namespace

std::array<std::string, 3> channelNames(ColorSpace space) {
  switch (space) {
    case ColorSpace::kRgb:
      return {"R", "G", "B"};
    case ColorSpace::kNormalizedRgb:
      return {"r", "g", "b"};
    case ColorSpace::kYCbCr:
      break;
  }
  return {"Y", "Cb", "Cr"};
}

std::string sliceTitle(const ColorMap& map, int slice, int slices) {
  const Quantizer& q = map.quantizer();
  const int n0 = static_cast<int>(q.levels(0));
  // The cell colorMapSlices() shows for this slice, and the values it holds.
  const int c0 = (2 * slice + 1) * n0 / (2 * slices);
  const int w = static_cast<int>(q.cellWidth(0));
  const int lo = c0 * w;
  const int hi = lo + w - 1;
  const std::string name = channelNames(map.space())[0];
  if (lo == hi) return name + " " + std::to_string(lo);
  return name + " " + std::to_string(lo) + "-" + std::to_string(hi);
}

std::vector<LegendEntry> colorLegend(const std::vector<std::string>& names) {
  std::vector<LegendEntry> legend;
  for (size_t c = 0; c < names.size(); ++c) {
    const auto label = static_cast<Label>(c);
    legend.push_back({displayColor(names[c], label),
                      names[c].empty() ? "colour " + std::to_string(c) : names[c]});
  }
  legend.push_back({kUnlabeledDisplay, "unlabelled"});
  return legend;
}

RgbImage colorMapPicture(const ColorMap& map, const ColorMapPictureOptions& options) {
  const Quantizer& q = map.quantizer();
  const int slices = std::max(1, options.slices);
  const int cell = std::max(1, options.cell_px);
  const int tile_w = static_cast<int>(q.levels(1)) * cell;
  const int tile_h = static_cast<int>(q.levels(2)) * cell;
  const RgbImage row = colorMapSlices(map, slices, slices + 1, cell);
  const std::array<std::string, 3> ch = channelNames(map.space());
  const std::vector<double> ticks{0, 64, 128, 192, 255};
  // Tick labels 64 apart need room: scale 2 once a tile is 200 px wide.
  const int tile_scale = tile_w >= 200 ? 2 : 1;

  std::vector<RgbImage> tiles;
  for (int t = 0; t <= slices; ++t) {
    PictureLabels l;
    l.title = t == 0 ? "all " + ch[0] + ": most common" : sliceTitle(map, t - 1, slices);
    l.x_axis = PictureAxis{ch[1], 0.0, 256.0, ticks, 0};
    l.y_axis = PictureAxis{ch[2], 0.0, 256.0, ticks, 0};
    l.text_scale = tile_scale;
    tiles.push_back(labelPicture(cropTile(row, t, tile_w, tile_h), l).image);
  }
  const RgbImage grid = gridOf(tiles, options.columns, 8 * tile_scale);

  PictureLabels page;
  page.title =
      options.title + ": " + ch[1] + " across, " + ch[2] + " up, one tile per " + ch[0] + " slice";
  for (int c = 0; c < map.colorCount(); ++c) {
    const std::string& name = map.colorNames()[static_cast<size_t>(c)];
    std::string shown = name.empty() ? "colour " + std::to_string(c) : name;
    if (map.cellCount(static_cast<Label>(c)) == 0) shown += " (no cells)";
    page.legend.push_back({displayColor(name, static_cast<Label>(c)), shown});
  }
  page.legend.push_back({kUnlabeledDisplay, "unlabelled"});
  page.notes = options.notes;
  page.text_scale = tile_scale + 1;
  page.frame = false;
  return labelPicture(grid, page).image;
}

}  // namespace autochroma::vision
