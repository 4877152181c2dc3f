#include "vision/picture_labels.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "vision/picture_text.hpp"

namespace autochroma::vision {
namespace {

constexpr Color3 kFrame{{70, 70, 70}};

void fillRect(RgbImage& image, int x, int y, int w, int h, Color3 c) {
  for (int py = std::max(0, y); py < std::min(image.height, y + h); ++py) {
    for (int px = std::max(0, x); px < std::min(image.width, x + w); ++px) {
      uint8_t* p = image.at(px, py);
      p[0] = c[0];
      p[1] = c[1];
      p[2] = c[2];
    }
  }
}

std::string tickText(double value, int decimals) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.*f", std::max(0, decimals), value);
  std::string s = buf;
  if (s == "-0") s = "0";
  return s;
}

// Where a value falls along `length` pixels from an edge, clamped to the data.
int along(const PictureAxis& axis, double value, int length) {
  const double span = axis.max - axis.min;
  const double t = span != 0.0 ? (value - axis.min) / span : 0.0;
  return std::clamp(static_cast<int>(std::floor(t * length)), 0, std::max(0, length - 1));
}

// One legend entry's width: swatch, gap, name.
int entryWidth(const LegendEntry& e, int s) {
  return kGlyphHeight * s + 3 * s + textWidth(e.name, s);
}

// Legend entries laid out in rows no wider than `width`: the start of each row.
std::vector<size_t> legendRows(const std::vector<LegendEntry>& legend, int width, int s) {
  std::vector<size_t> starts;
  int x = 0;
  for (size_t i = 0; i < legend.size(); ++i) {
    const int w = entryWidth(legend[i], s);
    if (starts.empty() || (x > 0 && x + w > width)) {
      starts.push_back(i);
      x = 0;
    }
    x += w + 8 * s;
  }
  return starts;
}

}  // namespace

int textScaleForWidth(int width_px) {
  if (width_px < 300) return 1;
  if (width_px < 700) return 2;
  if (width_px < 1200) return 3;
  return 4;
}

std::vector<double> evenTicks(double min, double max, int count) {
  count = std::max(2, count);
  std::vector<double> ticks;
  for (int i = 0; i < count; ++i)
    ticks.push_back(min + (max - min) * i / (count - 1));
  return ticks;
}

LabelledPicture labelPicture(const RgbImage& data, const PictureLabels& labels) {
  const int s = labels.text_scale > 0 ? labels.text_scale : textScaleForWidth(data.width);
  const int margin = 4 * s;
  const int line = kLineAdvance * s;
  const int tick = 3 * s;

  // Left: the y axis's rotated name, its tick labels and ticks.
  int left = margin;
  int y_label_w = 0;
  if (labels.y_axis) {
    for (double v : labels.y_axis->ticks)
      y_label_w = std::max(y_label_w, textWidth(tickText(v, labels.y_axis->decimals), s));
    if (!labels.y_axis->name.empty()) left += kGlyphHeight * s + 5 * s;
    left += y_label_w + 2 * s + tick;
  }
  // Right: room for the last x tick label's overhang.
  int right = margin;
  if (labels.x_axis) {
    int widest = 0;
    for (double v : labels.x_axis->ticks)
      widest = std::max(widest, textWidth(tickText(v, labels.x_axis->decimals), s));
    right += widest / 2;
  }
  const int min_width = textWidth(std::string(20, 'x'), s) + 2 * margin;
  const int width = std::max(left + data.width + right, min_width);
  const int text_w = width - 2 * margin;

  std::vector<std::string> title;
  if (!labels.title.empty()) title = wrapText(labels.title, text_w, s);
  std::vector<std::string> notes;
  for (const std::string& n : labels.notes) {
    for (std::string& l : wrapText(n, text_w, s))
      notes.push_back(std::move(l));
  }
  const std::vector<size_t> rows = legendRows(labels.legend, text_w, s);

  int y = margin;
  const int title_y = y;
  y += static_cast<int>(title.size()) * line;
  if (!title.empty()) y += 2 * s;
  // Half a line above the data for the y axis's top tick label.
  if (labels.y_axis) y += textHeight(s) / 2 + s;
  const int data_y = y;
  y += data.height;
  int x_axis_y = y;
  if (labels.x_axis) {
    y += tick + 2 * s + line;
    if (!labels.x_axis->name.empty()) y += line;
  }
  const int legend_y = y + (rows.empty() ? 0 : 2 * s);
  y = legend_y + static_cast<int>(rows.size()) * (line + 2 * s);
  const int notes_y = y;
  y += static_cast<int>(notes.size()) * line;
  const int height = y + margin;

  LabelledPicture out;
  out.text_scale = s;
  out.data_x = left;
  out.data_y = data_y;
  out.title_x = margin;
  out.title_y = title_y;
  RgbImage& page = out.image;
  page = RgbImage(width, height);
  std::fill(page.rgb.begin(), page.rgb.end(), 255);

  for (size_t i = 0; i < title.size(); ++i)
    drawText(page, margin, title_y + static_cast<int>(i) * line, title[i], kLabelInk, s);

  // The data, and a frame one pixel outside it.
  for (int r = 0; r < data.height; ++r)
    std::copy_n(data.at(0, r), static_cast<size_t>(data.width) * 3, page.at(left, data_y + r));
  if (labels.frame) {
    fillRect(page, left - 1, data_y - 1, data.width + 2, 1, kFrame);
    fillRect(page, left - 1, data_y + data.height, data.width + 2, 1, kFrame);
    fillRect(page, left - 1, data_y - 1, 1, data.height + 2, kFrame);
    fillRect(page, left + data.width, data_y - 1, 1, data.height + 2, kFrame);
  }

  if (const auto& ax = labels.x_axis) {
    const int top = x_axis_y + 1;
    for (double v : ax->ticks) {
      const int px = left + along(*ax, v, data.width);
      fillRect(page, px, top, std::max(1, s / 2), tick, kFrame);
      const std::string t = tickText(v, ax->decimals);
      const int tw = textWidth(t, s);
      const int tx = std::clamp(px - tw / 2, 0, width - tw);
      drawText(page, tx, top + tick + 2 * s, t, kLabelInk, s);
    }
    if (!ax->name.empty()) {
      const int nx = left + (data.width - textWidth(ax->name, s)) / 2;
      drawText(page, std::max(margin, nx), top + tick + 2 * s + line, ax->name, kLabelInk, s);
    }
  }
  if (const auto& ay = labels.y_axis) {
    const int tick_x = left - 1 - tick;
    for (double v : ay->ticks) {
      const int py = data_y + data.height - 1 - along(*ay, v, data.height);
      fillRect(page, tick_x, py, tick, std::max(1, s / 2), kFrame);
      const std::string t = tickText(v, ay->decimals);
      drawText(page, tick_x - 2 * s - textWidth(t, s), py - textHeight(s) / 2, t, kLabelInk, s);
    }
    if (!ay->name.empty()) {
      const int nw = textWidth(ay->name, s);
      const int ny = data_y + (data.height + nw) / 2;
      drawTextUp(page, margin, std::min(ny, height - margin), ay->name, kLabelInk, s);
    }
  }

  for (size_t r = 0; r < rows.size(); ++r) {
    const size_t end = r + 1 < rows.size() ? rows[r + 1] : labels.legend.size();
    int x = margin;
    const int ry = legend_y + static_cast<int>(r) * (line + 2 * s);
    for (size_t i = rows[r]; i < end; ++i) {
      const LegendEntry& e = labels.legend[i];
      const int sw = kGlyphHeight * s;
      fillRect(page, x, ry, sw, sw, kFrame);  // outlined, so white shows on white
      fillRect(page, x + 1, ry + 1, sw - 2, sw - 2, e.color);
      drawText(page, x + sw + 3 * s, ry, e.name, kLabelInk, s);
      x += entryWidth(e, s) + 8 * s;
    }
  }
  for (size_t i = 0; i < notes.size(); ++i)
    drawText(page, margin, notes_y + static_cast<int>(i) * line, notes[i], kLabelInk, s);
  return out;
}

RgbImage labelled(const RgbImage& data, const PictureLabels& labels) {
  return labelPicture(data, labels).image;
}

RgbImage captionedRow(const std::vector<CaptionedPanel>& panels, int gap_px) {
  std::vector<RgbImage> pages;
  for (const CaptionedPanel& p : panels) {
    PictureLabels l;
    l.title = p.caption;
    pages.push_back(labelPicture(*p.image, l).image);
  }
  return gridOf(pages, std::max<int>(1, static_cast<int>(pages.size())), gap_px);
}

RgbImage scaleUp(const RgbImage& image, int factor) {
  factor = std::max(1, factor);
  RgbImage out(image.width * factor, image.height * factor);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x)
      std::copy_n(image.at(x / factor, y / factor), 3, out.at(x, y));
  }
  return out;
}

RgbImage gridOf(const std::vector<RgbImage>& images, int columns, int gap_px) {
  if (images.empty()) return RgbImage();
  columns = std::max(1, std::min(columns, static_cast<int>(images.size())));
  int cell_w = 0;
  int cell_h = 0;
  for (const RgbImage& im : images) {
    cell_w = std::max(cell_w, im.width);
    cell_h = std::max(cell_h, im.height);
  }
  const int n = static_cast<int>(images.size());
  const int rows = (n + columns - 1) / columns;
  RgbImage out(columns * cell_w + (columns - 1) * gap_px, rows * cell_h + (rows - 1) * gap_px);
  std::fill(out.rgb.begin(), out.rgb.end(), 255);
  for (int i = 0; i < n; ++i) {
    const RgbImage& im = images[static_cast<size_t>(i)];
    const int ox = (i % columns) * (cell_w + gap_px);
    const int oy = (i / columns) * (cell_h + gap_px);
    for (int r = 0; r < im.height; ++r)
      std::copy_n(im.at(0, r), static_cast<size_t>(im.width) * 3, out.at(ox, oy + r));
  }
  return out;
}

}  // namespace autochroma::vision
