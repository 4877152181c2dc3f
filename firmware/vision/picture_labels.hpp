// Labels around a picture, so that an operator can read it without the code:
// a title, axes with their names and ticks, a legend (a colour swatch and what
// the colour means) and notes. The picture's own pixels are copied unchanged
// into a white page with margins; nothing is drawn over them.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vision/color_space.hpp"
#include "vision/visualize.hpp"

namespace autochroma::vision {

struct PictureAxis {
  std::string name;  // "Cb", "x (m)"
  // The values at the data's two edges: left and right for the x axis,
  // bottom and top for the y axis.
  double min = 0.0;
  double max = 1.0;
  std::vector<double> ticks;  // values marked and printed; outside [min, max] clamp to the edge
  int decimals = 0;           // digits after the point in tick labels
};

struct LegendEntry {
  Color3 color;
  std::string name;
};

struct PictureLabels {
  std::string title;  // wrapped to the page's width
  std::optional<PictureAxis> x_axis;
  std::optional<PictureAxis> y_axis;
  std::vector<LegendEntry> legend;
  std::vector<std::string> notes;  // lines under the legend, each wrapped
  int text_scale = 0;              // 0: textScaleForWidth(the data's width)
  bool frame = true;               // a line one pixel outside the data
};

struct LabelledPicture {
  RgbImage image;
  int data_x = 0;  // where the data's top-left pixel went
  int data_y = 0;
  int title_x = 0;  // the first title line's top-left corner
  int title_y = 0;
  int text_scale = 1;
};

// The text scale for a picture `width_px` wide: 1 below 300 px, 2 below 700,
// 3 below 1200, else 4, so that text stays readable as pictures grow.
int textScaleForWidth(int width_px);

// Evenly spaced tick values from min to max inclusive, `count` >= 2 of them.
std::vector<double> evenTicks(double min, double max, int count);

LabelledPicture labelPicture(const RgbImage& data, const PictureLabels& labels);

// Nearest-neighbour enlargement, `factor` >= 1 pixels a pixel each way.
RgbImage scaleUp(const RgbImage& image, int factor);
// Images in a grid, `columns` a row, each cell as big as the largest image,
// with `gap_px` of white between; images sit top-left in their cells.
RgbImage gridOf(const std::vector<RgbImage>& images, int columns, int gap_px);

// labelPicture's page alone.
RgbImage labelled(const RgbImage& data, const PictureLabels& labels);

// Panels side by side, `gap_px` apart, each under its caption (at the text
// scale of its own width) and framed: "camera view" | "segmented".
struct CaptionedPanel {
  const RgbImage* image = nullptr;
  std::string caption;
};
RgbImage captionedRow(const std::vector<CaptionedPanel>& panels, int gap_px = 6);

// The ink labels are drawn in.
inline constexpr Color3 kLabelInk{{20, 20, 20}};

}  // namespace autochroma::vision
