#include "freespace/laser_labeler.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace autochroma::freespace {
namespace {

constexpr float kNever = std::numeric_limits<float>::infinity();

// Free, or a gap between the laser's beams: far out the cells one beam
// clears form a line one cell wide, and an unknown cell with free ones on
// opposite sides lies between two such lines, not in floor the laser never saw.
bool seenFree(const OccupancyGrid& grid, int ix, int iy, Cell here) {
  if (here == Cell::kFree) return true;
  if (here != Cell::kUnknown) return false;
  const int n = grid.cells();
  const auto free = [&](int x, int y) {
    return x >= 0 && y >= 0 && x < n && y < n && grid.cellAt(x, y) == Cell::kFree;
  };
  return (free(ix - 1, iy) && free(ix + 1, iy)) || (free(ix, iy - 1) && free(ix, iy + 1));
}

// Along one line of sight from (x, y) in direction (c, s), from `from` to
// `to` metres: where it first enters an occupied cell, and where the first
// stretch of unknown cells (not beside free ones) longer than `gap` begins;
// leaving the grid is an endless one. Cells are visited in order, each once
// (Amanatides & Woo).
void traceLineOfSight(const OccupancyGrid& grid, double x, double y, double c, double s,
                      double from, double to, double gap, float& occupied, float& unknown) {
  occupied = kNever;
  unknown = kNever;
  const OccupancyGridParams& p = grid.params();
  const double cell = p.cell_m;
  double fx = (x + c * from - p.x_min_m) / cell;
  double fy = (y + s * from - p.y_min_m) / cell;
  int ix = static_cast<int>(std::floor(fx));
  int iy = static_cast<int>(std::floor(fy));
  const int step_x = c > 0 ? 1 : -1;
  const int step_y = s > 0 ? 1 : -1;
  const double inf = std::numeric_limits<double>::infinity();
  const double delta_x = std::abs(c) > 1e-12 ? cell / std::abs(c) : inf;
  const double delta_y = std::abs(s) > 1e-12 ? cell / std::abs(s) : inf;
  double next_x =
      std::abs(c) > 1e-12 ? from + ((c > 0 ? ix + 1 - fx : fx - ix) * cell) / std::abs(c) : inf;
  double next_y =
      std::abs(s) > 1e-12 ? from + ((s > 0 ? iy + 1 - fy : fy - iy) * cell) / std::abs(s) : inf;
  double t = from;
  double run_from = -1.0;  // where the current stretch of unknown cells began
  const int n = grid.cells();
  while (t < to) {
    if (ix < 0 || iy < 0 || ix >= n || iy >= n) {
      unknown = static_cast<float>(run_from >= 0 ? run_from : t);
      return;
    }
    const Cell here = grid.cellAt(ix, iy);
    if (here == Cell::kOccupied) {
      occupied = static_cast<float>(t);
      return;
    }
    const double exit = std::min(next_x, next_y);
    if (!seenFree(grid, ix, iy, here)) {
      if (run_from < 0) run_from = t;
      if (exit - run_from > gap && unknown == kNever) unknown = static_cast<float>(run_from);
    } else {
      run_from = -1.0;
    }
    t = exit;
    if (next_x < next_y) {
      ix += step_x;
      next_x += delta_x;
    } else {
      iy += step_y;
      next_y += delta_y;
    }
  }
}

}  // namespace

LaserLabeler::LaserLabeler(const BirdEyeView& view, const LaserLabelerParams& params)
    : params_(params), size_(view.size()) {
  const cv::Mat& valid = view.validMask();
  const hal::OmniIntrinsics& omni = view.omni();
  sample_of_pixel_.assign(static_cast<size_t>(size_) * static_cast<size_t>(size_), -1);
  min_range_m_ = std::numeric_limits<double>::infinity();
  for (int row = 0; row < size_; ++row) {
    for (int col = 0; col < size_; ++col) {
      if (valid.at<uint8_t>(row, col) == 0) continue;
      // The omni pixel the view samples (nearest: pixel i covers [i, i + 1))
      // and the floor point its centre's ray meets (eqs. 1-3 backwards).
      double gx = 0, gy = 0, u = 0, v = 0;
      view.groundOfPixel(col, row, gx, gy);
      view.omniOfGround(gx, gy, u, v);
      const double forward_px = omni.center_y_px - (std::floor(v) + 0.5);
      const double left_px = omni.center_x_px - (std::floor(u) + 0.5);
      const double rho = std::hypot(forward_px, left_px);
      const double theta = 2.0 * std::atan(rho / omni.horizon_radius_px);
      if (!(rho > 0) || theta >= std::numbers::pi / 2 - 1e-6) continue;
      const double range = omni.viewpoint_height_m * std::tan(theta);
      Sample s;
      s.pixel = row * size_ + col;
      s.x_m = static_cast<float>(range * forward_px / rho);
      s.y_m = static_cast<float>(range * left_px / rho);
      s.range_m = static_cast<float>(range);
      s.ray = 0;
      sample_of_pixel_[static_cast<size_t>(s.pixel)] = static_cast<int>(samples_.size());
      samples_.push_back(s);
      min_range_m_ = std::min(min_range_m_, range);
      max_range_m_ = std::max(max_range_m_, range);
    }
  }
  if (samples_.empty()) {
    min_range_m_ = 0.0;
    return;
  }
  const double edge_px = size_ / 2.0 * std::numbers::sqrt2;
  rays_ = std::max(8, static_cast<int>(std::ceil(2.0 * std::numbers::pi * edge_px *
                                                 std::max(0.25, params_.rays_per_pixel))));
  ray_cos_.resize(static_cast<size_t>(rays_));
  ray_sin_.resize(static_cast<size_t>(rays_));
  for (int k = 0; k < rays_; ++k) {
    const double a = 2.0 * std::numbers::pi * k / rays_;
    ray_cos_[static_cast<size_t>(k)] = static_cast<float>(std::cos(a));
    ray_sin_[static_cast<size_t>(k)] = static_cast<float>(std::sin(a));
  }
  for (Sample& s : samples_) {
    double a = std::atan2(s.y_m, s.x_m);
    if (a < 0) a += 2.0 * std::numbers::pi;
    s.ray = static_cast<int>(std::lround(a / (2.0 * std::numbers::pi) * rays_)) % rays_;
  }
}

bool LaserLabeler::sampleOf(int col, int row, double& x_m, double& y_m) const {
  if (col < 0 || row < 0 || col >= size_ || row >= size_) return false;
  const int i = sample_of_pixel_[static_cast<size_t>(row) * static_cast<size_t>(size_) +
                                 static_cast<size_t>(col)];
  if (i < 0) return false;
  x_m = samples_[static_cast<size_t>(i)].x_m;
  y_m = samples_[static_cast<size_t>(i)].y_m;
  return true;
}

void LaserLabeler::label(const OccupancyGrid& grid, const hal::Pose2D& camera,
                         cv::Mat& labels) const {
  labels.create(size_, size_, CV_8UC1);
  labels.setTo(kUnknown);
  if (samples_.empty()) return;
  const double c = std::cos(camera.theta_rad);
  const double s = std::sin(camera.theta_rad);
  // Every line of sight once: where it is first blocked, and where the floor
  // along it stops being known.
  std::vector<float> occupied(static_cast<size_t>(rays_)), unknown(static_cast<size_t>(rays_));
  const double to = max_range_m_ + grid.params().cell_m;
  for (int k = 0; k < rays_; ++k) {
    const double rc = ray_cos_[static_cast<size_t>(k)];
    const double rs = ray_sin_[static_cast<size_t>(k)];
    traceLineOfSight(grid, camera.x_m, camera.y_m, c * rc - s * rs, s * rc + c * rs, min_range_m_,
                     to, params_.max_unknown_gap_m, occupied[static_cast<size_t>(k)],
                     unknown[static_cast<size_t>(k)]);
  }
  uint8_t* out = labels.ptr<uint8_t>(0);
  for (const Sample& p : samples_) {
    int ix = 0, iy = 0;
    if (!grid.index(camera.x_m + c * p.x_m - s * p.y_m, camera.y_m + s * p.x_m + c * p.y_m, ix, iy))
      continue;
    const Cell own = grid.cellAt(ix, iy);
    const auto k = static_cast<size_t>(p.ray);
    if (own == Cell::kOccupied || p.range_m >= occupied[k])
      out[p.pixel] = kObstacle;
    else if (p.range_m < unknown[k] && seenFree(grid, ix, iy, own))
      out[p.pixel] = kFree;
  }
}

void labelBirdEye(const BirdEyeView& view, const OccupancyGrid& grid, const hal::Pose2D& camera,
                  cv::Mat& labels) {
  LaserLabeler(view).label(grid, camera, labels);
}

}  // namespace autochroma::freespace
