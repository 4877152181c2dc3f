#include "freespace/scan_match_field.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace autochroma::freespace {

void LikelihoodField::build(std::span<const ScanPoint> points,
                            const LikelihoodFieldParams& params) {
  params_ = params;
  points_ = 0;
  n_x_ = n_y_ = 0;
  fine_.clear();
  coarse_.clear();
  if (points.empty() || !(params.cell_m > 0) || !(params.sigma_m > 0)) return;
  float x_min = points[0].x_m, x_max = x_min, y_min = points[0].y_m, y_max = y_min;
  for (const ScanPoint& p : points) {
    x_min = std::min(x_min, p.x_m);
    x_max = std::max(x_max, p.x_m);
    y_min = std::min(y_min, p.y_m);
    y_max = std::max(y_max, p.y_m);
  }
  const double cell = params.cell_m;
  const int max_cells = std::max(8, params.max_cells);
  // The box of the points and the margin, shrunk about its centre to at most
  // max_cells a side: points outside it are dropped.
  const auto side = [&](double lo, double hi, double& origin) {
    const double want = hi - lo + 2 * params.margin_m;
    const int n = std::clamp(static_cast<int>(std::ceil(want / cell)), 1, max_cells);
    origin = (lo + hi) / 2 - n * cell / 2;
    return n;
  };
  n_x_ = side(x_min, x_max, x0_m_);
  n_y_ = side(y_min, y_max, y0_m_);
  fine_.assign(static_cast<size_t>(n_x_) * static_cast<size_t>(n_y_), 0.0F);
  coarse_.assign(fine_.size(), 0.0F);

  // The Gaussian is separable, and tabulated at kPhases sub-cell positions
  // of the point: a stamp is (2R+1)^2 products, no exponential.
  radius_ = std::max(1, static_cast<int>(std::ceil(3.0 * params.sigma_m / cell)));
  const int width = 2 * radius_ + 1;
  kernel_.resize(static_cast<size_t>(kPhases) * static_cast<size_t>(width));
  const double inv_two_sigma2 = 1.0 / (2.0 * params.sigma_m * params.sigma_m);
  for (int phase = 0; phase < kPhases; ++phase) {
    const double at = (phase + 0.5) / kPhases;  // the point within its cell, 0..1
    for (int k = -radius_; k <= radius_; ++k) {
      const double d = (k + 0.5 - at) * cell;  // from the point to cell k's centre
      kernel_[static_cast<size_t>(phase * width + k + radius_)] =
          static_cast<float>(std::exp(-d * d * inv_two_sigma2));
    }
  }
  int box[4] = {n_x_, n_y_, -1, -1};
  for (const ScanPoint& p : points)
    if (stamp(p, box)) ++points_;
  if (points_ == 0) {
    n_x_ = n_y_ = 0;
    fine_.clear();
    coarse_.clear();
    return;
  }
  dilate(box);
}

size_t LikelihoodField::add(std::span<const ScanPoint> points) {
  if (empty()) return points.size();
  int box[4] = {n_x_, n_y_, -1, -1};
  size_t dropped = 0;
  for (const ScanPoint& p : points) {
    if (stamp(p, box))
      ++points_;
    else
      ++dropped;
  }
  if (box[2] >= box[0]) dilate(box);
  return dropped;
}

bool LikelihoodField::contains(double x_m, double y_m) const {
  const int ix = cellX(x_m), iy = cellY(y_m);
  return ix >= 0 && iy >= 0 && ix < n_x_ && iy < n_y_;
}

bool LikelihoodField::stamp(const ScanPoint& p, int box[4]) {
  const double fx = (p.x_m - x0_m_) / params_.cell_m;
  const double fy = (p.y_m - y0_m_) / params_.cell_m;
  if (!(fx >= 0 && fy >= 0 && fx < n_x_ && fy < n_y_)) return false;
  const int cx = static_cast<int>(fx);
  const int cy = static_cast<int>(fy);
  const int width = 2 * radius_ + 1;
  const float* kx =
      kernel_.data() + std::min(kPhases - 1, static_cast<int>((fx - cx) * kPhases)) * width;
  const float* ky =
      kernel_.data() + std::min(kPhases - 1, static_cast<int>((fy - cy) * kPhases)) * width;
  const int x0 = std::max(0, cx - radius_), x1 = std::min(n_x_ - 1, cx + radius_);
  const int y0 = std::max(0, cy - radius_), y1 = std::min(n_y_ - 1, cy + radius_);
  for (int iy = y0; iy <= y1; ++iy) {
    float* row = fine_.data() + static_cast<size_t>(iy) * static_cast<size_t>(n_x_);
    const float wy = ky[iy - cy + radius_];
    for (int ix = x0; ix <= x1; ++ix)
      row[ix] = std::max(row[ix], wy * kx[ix - cx + radius_]);
  }
  box[0] = std::min(box[0], x0);
  box[1] = std::min(box[1], y0);
  box[2] = std::max(box[2], x1);
  box[3] = std::max(box[3], y1);
  return true;
}

void LikelihoodField::dilate(const int box[4]) {
  // The coarse level over the cells whose neighbourhood changed: the changed
  // box widened by the radius, computed from the box widened twice.
  const int r = std::max(0, params_.coarse_radius_cells);
  const cv::Rect out =
      cv::Rect(box[0] - r, box[1] - r, box[2] - box[0] + 1 + 2 * r, box[3] - box[1] + 1 + 2 * r) &
      cv::Rect(0, 0, n_x_, n_y_);
  const cv::Rect in = cv::Rect(out.x - r, out.y - r, out.width + 2 * r, out.height + 2 * r) &
                      cv::Rect(0, 0, n_x_, n_y_);
  const cv::Mat fine(n_y_, n_x_, CV_32FC1, fine_.data());
  cv::Mat coarse(n_y_, n_x_, CV_32FC1, coarse_.data());
  cv::Mat dilated;
  cv::dilate(fine(in), dilated, cv::getStructuringElement(cv::MORPH_RECT, {2 * r + 1, 2 * r + 1}),
             {-1, -1}, 1, cv::BORDER_CONSTANT, cv::Scalar(0));
  dilated(cv::Rect(out.x - in.x, out.y - in.y, out.width, out.height)).copyTo(coarse(out));
}

int LikelihoodField::cellX(double x_m) const {
  return static_cast<int>(std::floor((x_m - x0_m_) / params_.cell_m));
}

int LikelihoodField::cellY(double y_m) const {
  return static_cast<int>(std::floor((y_m - y0_m_) / params_.cell_m));
}

float LikelihoodField::fine(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= n_x_ || iy >= n_y_) return 0.0F;
  return fine_[static_cast<size_t>(iy) * static_cast<size_t>(n_x_) + static_cast<size_t>(ix)];
}

float LikelihoodField::coarse(int ix, int iy) const {
  if (ix < 0 || iy < 0 || ix >= n_x_ || iy >= n_y_) return 0.0F;
  return coarse_[static_cast<size_t>(iy) * static_cast<size_t>(n_x_) + static_cast<size_t>(ix)];
}

float LikelihoodField::interpolate(double x_m, double y_m, double& dfdx, double& dfdy) const {
  dfdx = dfdy = 0.0;
  if (empty()) return 0.0F;
  // Cell centres sit at integer + 0.5.
  const double fx = (x_m - x0_m_) / params_.cell_m - 0.5;
  const double fy = (y_m - y0_m_) / params_.cell_m - 0.5;
  const double x0 = std::floor(fx);
  const double y0 = std::floor(fy);
  const double ax = fx - x0;
  const double ay = fy - y0;
  const int ix = static_cast<int>(x0);
  const int iy = static_cast<int>(y0);
  const double f00 = fine(ix, iy), f10 = fine(ix + 1, iy);
  const double f01 = fine(ix, iy + 1), f11 = fine(ix + 1, iy + 1);
  dfdx = ((1 - ay) * (f10 - f00) + ay * (f11 - f01)) / params_.cell_m;
  dfdy = ((1 - ax) * (f01 - f00) + ax * (f11 - f10)) / params_.cell_m;
  return static_cast<float>((1 - ay) * ((1 - ax) * f00 + ax * f10) +
                            ay * ((1 - ax) * f01 + ax * f11));
}

}  // namespace autochroma::freespace
