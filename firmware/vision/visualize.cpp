#include "vision/visualize.hpp"

#include <algorithm>
#include <utility>

namespace autochroma::vision {
namespace {

struct Named {
  std::string_view name;
  Color3 rgb;
};

// The paper's nine colours plus a few common extras, as people expect to see them.
constexpr std::array<Named, 14> kNamed{{{"pink", {{255, 105, 180}}},
                                        {"yellow", {{250, 220, 30}}},
                                        {"blue", {{40, 110, 235}}},
                                        {"orange", {{255, 130, 20}}},
                                        {"red", {{210, 20, 30}}},
                                        {"dark_blue", {{20, 30, 120}}},
                                        {"white", {{245, 245, 245}}},
                                        {"green", {{40, 150, 60}}},
                                        {"black", {{15, 15, 15}}},
                                        {"floor", {{150, 120, 90}}},
                                        {"wall", {{200, 190, 170}}},
                                        {"grey", {{150, 150, 150}}},
                                        {"brown", {{120, 70, 30}}},
                                        {"purple", {{130, 40, 160}}}}};

constexpr std::array<Color3, 8> kPalette{{{{230, 25, 75}},
                                          {{60, 180, 75}},
                                          {{255, 225, 25}},
                                          {{0, 130, 200}},
                                          {{245, 130, 48}},
                                          {{145, 30, 180}},
                                          {{70, 240, 240}},
                                          {{240, 50, 230}}}};

void put(uint8_t* px, Color3 c) {
  px[0] = c[0];
  px[1] = c[1];
  px[2] = c[2];
}

}  // namespace

Color3 displayColor(std::string_view name, Label label) {
  for (const Named& n : kNamed) {
    if (n.name == name) return n.rgb;
  }
  return kPalette[label % kPalette.size()];
}

RgbImage frameToRgb(const hal::FrameView& frame) {
  RgbImage out(frame.width_px, frame.height_px);
  for (int y = 0; y < frame.height_px; ++y) {
    const uint8_t* px = frame.row(y);
    for (int x = 0; x < frame.width_px; ++x, px += 3) {
      put(out.at(x, y), ycbcrToRgb(Color3{{px[0], px[1], px[2]}}));
    }
  }
  return out;
}

RgbImage labelsToRgb(const LabelImage& labels, const ColorMap& map) {
  std::array<Color3, 256> lut;
  lut.fill(kUnlabeledDisplay);
  for (int c = 0; c < map.colorCount(); ++c) {
    lut[static_cast<size_t>(c)] =
        displayColor(map.colorNames()[static_cast<size_t>(c)], static_cast<Label>(c));
  }
  RgbImage out(labels.width(), labels.height());
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x)
      put(out.at(x, y), lut[labels.at(x, y)]);
  }
  return out;
}

RgbImage sideBySide(const std::vector<const RgbImage*>& images, int gap_px) {
  int width = 0;
  int height = 0;
  for (const RgbImage* image : images) {
    width += image->width;
    height = std::max(height, image->height);
  }
  width += gap_px * std::max<int>(0, static_cast<int>(images.size()) - 1);
  RgbImage out(width, height);
  std::fill(out.rgb.begin(), out.rgb.end(), 255);
  int x0 = 0;
  for (const RgbImage* image : images) {
    for (int y = 0; y < image->height; ++y) {
      std::copy_n(image->at(0, y), static_cast<size_t>(image->width) * 3, out.at(x0, y));
    }
    x0 += image->width + gap_px;
  }
  return out;
}

RgbImage colorMapSlices(const ColorMap& map, int slices, int columns, int scale) {
  const Quantizer& q = map.quantizer();
  const int n0 = static_cast<int>(q.levels(0));
  const int n1 = static_cast<int>(q.levels(1));
  const int n2 = static_cast<int>(q.levels(2));
  const int tiles = slices + 1;
  const int rows = (tiles + columns - 1) / columns;
  const int gap = 4;
  const int tile_w = n1 * scale;
  const int tile_h = n2 * scale;
  RgbImage out(columns * tile_w + (columns - 1) * gap, rows * tile_h + (rows - 1) * gap);
  std::fill(out.rgb.begin(), out.rgb.end(), 255);
  std::array<Color3, 256> lut;
  lut.fill(kUnlabeledDisplay);
  for (int c = 0; c < map.colorCount(); ++c) {
    lut[static_cast<size_t>(c)] =
        displayColor(map.colorNames()[static_cast<size_t>(c)], static_cast<Label>(c));
  }
  auto cell = [&](int c0, int c1, int c2) {
    return map.cells()[q.index(static_cast<uint32_t>(c0), static_cast<uint32_t>(c1),
                               static_cast<uint32_t>(c2))];
  };
  auto paint = [&](int tile, int c1, int c2, Label label) {
    const int ox = (tile % columns) * (tile_w + gap);
    const int oy = (tile / columns) * (tile_h + gap);
    for (int dy = 0; dy < scale; ++dy) {
      for (int dx = 0; dx < scale; ++dx) {
        put(out.at(ox + c1 * scale + dx, oy + (n2 - 1 - c2) * scale + dy), lut[label]);
      }
    }
  };
  std::array<int, 256> votes{};
  for (int c2 = 0; c2 < n2; ++c2) {
    for (int c1 = 0; c1 < n1; ++c1) {
      votes.fill(0);
      for (int c0 = 0; c0 < n0; ++c0)
        ++votes[cell(c0, c1, c2)];
      votes[kUnlabeled] = 0;
      const auto best = std::max_element(votes.begin(), votes.end());
      paint(0, c1, c2, *best > 0 ? static_cast<Label>(best - votes.begin()) : kUnlabeled);
      for (int s = 0; s < slices; ++s) {
        const int c0 = (2 * s + 1) * n0 / (2 * slices);
        paint(s + 1, c1, c2, cell(c0, c1, c2));
      }
    }
  }
  return out;
}

}  // namespace autochroma::vision
