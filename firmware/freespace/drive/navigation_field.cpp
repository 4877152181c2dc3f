#include "freespace/drive/navigation_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <queue>
#include <utility>
#include <vector>

namespace autochroma::freespace::drive {

void NavigationField::compute(const ObstacleRaster& raster, double goal_x_m, double goal_y_m,
                              const NavigationParams& params) {
  x_min_m_ = raster.x_min_m;
  y_min_m_ = raster.y_min_m;
  cell_m_ = raster.cell_m;
  size_ = raster.size;
  const int n = size_;
  const double span = n * cell_m_;
  // Into the window, half a cell in from its edge.
  goal_x_m_ = std::clamp(goal_x_m, x_min_m_ + 0.5 * cell_m_, x_min_m_ + span - 0.5 * cell_m_);
  goal_y_m_ = std::clamp(goal_y_m, y_min_m_ + 0.5 * cell_m_, y_min_m_ + span - 0.5 * cell_m_);

  // Per-cell cost of a metre through it.
  const double blocked = params.body_radius_m + params.blocked_margin_m;
  cv::Mat weight(n, n, CV_32FC1);
  for (int row = 0; row < n; ++row) {
    const float* c = raster.clearance_m.ptr<float>(row);
    float* w = weight.ptr<float>(row);
    for (int col = 0; col < n; ++col) {
      const double d = c[col];
      double k = 1.0;
      if (d < blocked)
        k = params.blocked_cost;
      else if (d < params.comfort_m)
        k = 1.0 + params.near_cost * (params.comfort_m - d) / (params.comfort_m - blocked);
      w[col] = static_cast<float>(k);
    }
  }

  cost_ = cv::Mat(n, n, CV_32FC1, cv::Scalar(std::numeric_limits<float>::infinity()));
  using Item = std::pair<float, int>;  // cost, row * n + col
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const int gc = std::clamp(static_cast<int>((goal_x_m_ - x_min_m_) / cell_m_), 0, n - 1);
  const int gr = std::clamp(static_cast<int>((goal_y_m_ - y_min_m_) / cell_m_), 0, n - 1);
  cost_.at<float>(gr, gc) = 0.0F;
  open.emplace(0.0F, gr * n + gc);
  constexpr int kDc[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  constexpr int kDr[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  const auto step = static_cast<float>(cell_m_);
  const auto diagonal = static_cast<float>(cell_m_ * std::numbers::sqrt2);
  while (!open.empty()) {
    const auto [c0, at] = open.top();
    open.pop();
    const int row = at / n;
    const int col = at % n;
    if (c0 > cost_.at<float>(row, col)) continue;
    const float w0 = weight.at<float>(row, col);
    for (int k = 0; k < 8; ++k) {
      const int r = row + kDr[k];
      const int c = col + kDc[k];
      if (r < 0 || c < 0 || r >= n || c >= n) continue;
      const float length = k < 4 ? step : diagonal;
      const float next = c0 + 0.5F * (w0 + weight.at<float>(r, c)) * length;
      float& best = cost_.at<float>(r, c);
      if (next < best) {
        best = next;
        open.emplace(next, r * n + c);
      }
    }
  }
}

double NavigationField::costAt(double x_m, double y_m) const {
  if (cost_.empty()) return std::hypot(x_m - goal_x_m_, y_m - goal_y_m_);
  const double span = size_ * cell_m_;
  const double cx = std::clamp(x_m, x_min_m_, x_min_m_ + span - 1e-9);
  const double cy = std::clamp(y_m, y_min_m_, y_min_m_ + span - 1e-9);
  const int col = std::clamp(static_cast<int>((cx - x_min_m_) / cell_m_), 0, size_ - 1);
  const int row = std::clamp(static_cast<int>((cy - y_min_m_) / cell_m_), 0, size_ - 1);
  return cost_.at<float>(row, col) + std::hypot(x_m - cx, y_m - cy);
}

}  // namespace autochroma::freespace::drive
