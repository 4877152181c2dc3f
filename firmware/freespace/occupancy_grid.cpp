#include "freespace/occupancy_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autochroma::freespace {
namespace {

float logit(double p) {
  return static_cast<float>(std::log(p / (1.0 - p)));
}

}  // namespace

OccupancyGrid::OccupancyGrid(const OccupancyGridParams& params)
    : params_(params),
      n_(std::max(1, static_cast<int>(std::ceil(params.size_m / params.cell_m)))),
      log_odds_(static_cast<size_t>(n_) * static_cast<size_t>(n_), 0.0F),
      free_below_logit_(logit(params.free_below)),
      occupied_above_logit_(logit(params.occupied_above)) {}

void OccupancyGrid::clear() {
  std::fill(log_odds_.begin(), log_odds_.end(), 0.0F);
}

bool OccupancyGrid::index(double x_m, double y_m, int& ix, int& iy) const {
  const double fx = (x_m - params_.x_min_m) / params_.cell_m;
  const double fy = (y_m - params_.y_min_m) / params_.cell_m;
  if (!(fx >= 0 && fy >= 0 && fx < n_ && fy < n_)) return false;
  ix = static_cast<int>(fx);
  iy = static_cast<int>(fy);
  return true;
}

void OccupancyGrid::add(int ix, int iy, float delta) {
  float& l = log_odds_[static_cast<size_t>(iy) * static_cast<size_t>(n_) + static_cast<size_t>(ix)];
  l = std::clamp(l + delta, static_cast<float>(params_.log_odds_min),
                 static_cast<float>(params_.log_odds_max));
}

int OccupancyGrid::integrate(const hal::RangeScan& scan, const hal::Pose2D& laser_pose) {
  if (!scan.valid) return 0;
  const auto free = static_cast<float>(params_.log_odds_free);
  const auto occupied = static_cast<float>(params_.log_odds_occupied);
  const double cell = params_.cell_m;
  const double inf = std::numeric_limits<double>::infinity();
  const double fx = (laser_pose.x_m - params_.x_min_m) / cell;
  const double fy = (laser_pose.y_m - params_.y_min_m) / cell;
  int used = 0;
  for (size_t b = 0; b < scan.ranges_m.size(); ++b) {
    const double range = scan.ranges_m[b];
    const double angle =
        laser_pose.theta_rad + scan.start_angle_rad + static_cast<double>(b) * scan.increment_rad;
    const double c = std::cos(angle);
    const double s = std::sin(angle);
    const bool hit = range < scan.max_range_m * 0.999;
    // The free part stops one and a half cells short of the hit, so that the
    // wall's own cell is never cleared by the beam that found it.
    const double free_length = hit ? std::max(0.0, range - 1.5 * cell) : range;
    // Every cell the beam enters before free_length, in order, each once
    // (Amanatides & Woo): no cell it crosses is skipped, none lowered twice.
    int ix = static_cast<int>(std::floor(fx));
    int iy = static_cast<int>(std::floor(fy));
    const int step_x = c > 0 ? 1 : -1;
    const int step_y = s > 0 ? 1 : -1;
    const double delta_x = std::abs(c) > 1e-12 ? cell / std::abs(c) : inf;
    const double delta_y = std::abs(s) > 1e-12 ? cell / std::abs(s) : inf;
    double next_x =
        std::abs(c) > 1e-12 ? ((c > 0 ? ix + 1 - fx : fx - ix) * cell) / std::abs(c) : inf;
    double next_y =
        std::abs(s) > 1e-12 ? ((s > 0 ? iy + 1 - fy : fy - iy) * cell) / std::abs(s) : inf;
    double t = 0.0;
    while (t <= free_length && ix >= 0 && iy >= 0 && ix < n_ && iy < n_) {
      add(ix, iy, free);
      t = std::min(next_x, next_y);
      if (next_x < next_y) {
        ix += step_x;
        next_x += delta_x;
      } else {
        iy += step_y;
        next_y += delta_y;
      }
    }
    if (hit) {
      int hx = 0, hy = 0;
      if (index(laser_pose.x_m + c * range, laser_pose.y_m + s * range, hx, hy))
        add(hx, hy, occupied);
    }
    ++used;
  }
  return used;
}

Cell OccupancyGrid::cellAt(int ix, int iy) const {
  const float l =
      log_odds_[static_cast<size_t>(iy) * static_cast<size_t>(n_) + static_cast<size_t>(ix)];
  if (l < free_below_logit_) return Cell::kFree;
  if (l > occupied_above_logit_) return Cell::kOccupied;
  return Cell::kUnknown;
}

Cell OccupancyGrid::cell(double x_m, double y_m) const {
  int ix = 0, iy = 0;
  return index(x_m, y_m, ix, iy) ? cellAt(ix, iy) : Cell::kUnknown;
}

double OccupancyGrid::probabilityOccupied(double x_m, double y_m) const {
  int ix = 0, iy = 0;
  if (!index(x_m, y_m, ix, iy)) return 0.5;
  const float l =
      log_odds_[static_cast<size_t>(iy) * static_cast<size_t>(n_) + static_cast<size_t>(ix)];
  return 1.0 / (1.0 + std::exp(-static_cast<double>(l)));
}

}  // namespace autochroma::freespace
