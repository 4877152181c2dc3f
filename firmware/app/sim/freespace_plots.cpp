#include "app/sim/freespace_plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "app/sim/plot_canvas.hpp"

namespace autochroma::app {
namespace {

// Dark blue (F = 0) through green to yellow (F = 1): readable in print.
cv::Scalar colourOf(double f) {
  const double t = std::clamp(f, 0.0, 1.0);
  const double r = std::clamp(1.8 * t - 0.6, 0.0, 1.0);
  const double g = std::clamp(1.2 * t, 0.0, 1.0);
  const double b = std::clamp(0.6 - 0.8 * t, 0.0, 1.0);
  return {255 * r, 255 * g, 255 * b};  // RGB order: the image is RGB
}

void text(cv::Mat& img, const std::string& s, int x, int y, double scale = 0.4) {
  plotText(img, s, x, y, scale);
}

}  // namespace

vision::RgbImage drawHeatMap(const HeatMap& map) {
  constexpr int kCell = 9, kLeft = 60, kTop = 30, kBottom = 50, kRight = 70;
  const int cols = static_cast<int>(map.thetas.size());
  const int rows = static_cast<int>(map.ns.size());
  const int w = kLeft + cols * kCell + kRight;
  const int h = kTop + rows * kCell * 2 + kBottom;
  cv::Mat img(h, w, CV_8UC3, cv::Scalar(255, 255, 255));
  text(img, map.title, kLeft, 18, 0.45);
  double best = -1;
  int best_i = 0, best_j = 0;
  for (int i = 0; i < rows; ++i) {
    for (int j = 0; j < cols; ++j) {
      const double f = map.f[static_cast<size_t>(i)][static_cast<size_t>(j)];
      const int y0 = kTop + (rows - 1 - i) * kCell * 2;
      cv::rectangle(img, {kLeft + j * kCell, y0}, {kLeft + (j + 1) * kCell - 1, y0 + 2 * kCell - 1},
                    colourOf(f), cv::FILLED);
      if (f > best) best = f, best_i = i, best_j = j;
    }
  }
  // The best cell, outlined.
  const int by = kTop + (rows - 1 - best_i) * kCell * 2;
  cv::rectangle(img, {kLeft + best_j * kCell, by},
                {kLeft + (best_j + 1) * kCell - 1, by + 2 * kCell - 1}, {255, 255, 255}, 1);
  for (int i = 0; i < rows; ++i)
    text(img, std::to_string(map.ns[static_cast<size_t>(i)]), 30,
         kTop + (rows - 1 - i) * kCell * 2 + kCell + 4);
  for (int j = 0; j < cols; j += 5) {
    char label[16];
    std::snprintf(label, sizeof label, "%g", std::log10(map.thetas[static_cast<size_t>(j)]));
    text(img, label, kLeft + j * kCell - 4, kTop + rows * kCell * 2 + 14);
  }
  text(img, "log10(theta)", kLeft + cols * kCell / 2 - 40, kTop + rows * kCell * 2 + 32);
  text(img, map.n_label, 4, kTop - 4, 0.35);
  // The colour scale.
  for (int k = 0; k <= 100; ++k) {
    const int y = kTop + (100 - k) * rows * kCell * 2 / 100;
    cv::line(img, {w - kRight + 15, y}, {w - kRight + 30, y}, colourOf(k / 100.0), 2);
  }
  text(img, "F=1", w - kRight + 34, kTop + 6);
  text(img, "F=0", w - kRight + 34, kTop + rows * kCell * 2);
  char best_label[64];
  std::snprintf(best_label, sizeof best_label, "best %.3f at n=%d, theta=%.2g", best,
                map.ns[static_cast<size_t>(best_i)], map.thetas[static_cast<size_t>(best_j)]);
  text(img, best_label, kLeft, h - 6);
  return toRgbImage(img);
}

vision::RgbImage panelRow(const std::vector<vision::RgbImage>& panels) {
  std::vector<const vision::RgbImage*> p;
  for (const auto& x : panels)
    p.push_back(&x);
  return vision::sideBySide(p, 8);
}

}  // namespace autochroma::app
