// PNG plots for the free-space study: a heat map of F over (log Θ, log n), the
// paper's figures 5-6 seen from above, with its axes and colour scale.
#pragma once

#include <string>
#include <vector>

#include "vision/visualize.hpp"

namespace autochroma::app {

struct HeatMap {
  std::string title;
  std::vector<int> ns;                 // rows, bottom to top
  std::vector<double> thetas;          // columns, left to right (log scale)
  std::vector<std::vector<double>> f;  // f[n][theta], 0..1
  std::string n_label;                 // "components" or "bins per channel"
};

vision::RgbImage drawHeatMap(const HeatMap& map);
// A row of panels.
vision::RgbImage panelRow(const std::vector<vision::RgbImage>& panels);

}  // namespace autochroma::app
