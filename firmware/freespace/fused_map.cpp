#include "freespace/fused_map.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "freespace/laser_labeler.hpp"

namespace autochroma::freespace {
namespace {

double probabilityOfLogOdds(float l) {
  return 1.0 / (1.0 + std::exp(-static_cast<double>(l)));
}

int64_t worldCell(double v_m, double cell_m) {
  return static_cast<int64_t>(std::floor(v_m / cell_m));
}

}  // namespace

FusedMap::FusedMap(const FusedMapParams& params)
    : params_(params),
      origin_x_(-params_.cells / 2),
      origin_y_(-params_.cells / 2),
      log_odds_(static_cast<size_t>(params_.cells) * static_cast<size_t>(params_.cells), 0.0F),
      seen_(log_odds_.size(), 0) {}

void FusedMap::clear() {
  std::fill(log_odds_.begin(), log_odds_.end(), 0.0F);
  std::fill(seen_.begin(), seen_.end(), uint8_t{0});
}

bool FusedMap::index(double x_m, double y_m, int& ix, int& iy) const {
  const int64_t wx = worldCell(x_m, params_.cell_m) - origin_x_;
  const int64_t wy = worldCell(y_m, params_.cell_m) - origin_y_;
  if (wx < 0 || wy < 0 || wx >= params_.cells || wy >= params_.cells) return false;
  ix = static_cast<int>(wx);
  iy = static_cast<int>(wy);
  return true;
}

double FusedMap::probabilityOccupied(double x_m, double y_m) const {
  int ix = 0, iy = 0;
  if (!index(x_m, y_m, ix, iy)) return 0.5;
  return probabilityOfLogOdds(logOddsAt(ix, iy));
}

bool FusedMap::seen(double x_m, double y_m) const {
  int ix = 0, iy = 0;
  return index(x_m, y_m, ix, iy) && seenAt(ix, iy);
}

MapCell FusedMap::cell(double x_m, double y_m, double free_below, double obstacle_above) const {
  if (!seen(x_m, y_m)) return MapCell::kUnseen;
  const double p = probabilityOccupied(x_m, y_m);
  if (p < free_below) return MapCell::kOpen;
  if (p > obstacle_above) return MapCell::kBlocked;
  return MapCell::kUnseen;
}

void FusedMap::recentre(double x_m, double y_m) {
  const int64_t ox = worldCell(x_m, params_.cell_m) - params_.cells / 2;
  const int64_t oy = worldCell(y_m, params_.cell_m) - params_.cells / 2;
  if (ox != origin_x_ || oy != origin_y_) shiftTo(ox, oy);
}

void FusedMap::shiftTo(int64_t origin_x, int64_t origin_y) {
  const int n = params_.cells;
  std::vector<float> log_odds(log_odds_.size(), 0.0F);
  std::vector<uint8_t> seen(seen_.size(), 0);
  const int64_t dx = origin_x - origin_x_;  // new (ix) = old (ix) - dx
  const int64_t dy = origin_y - origin_y_;
  for (int iy = 0; iy < n; ++iy) {
    const int64_t old_y = iy + dy;
    if (old_y < 0 || old_y >= n) continue;
    for (int ix = 0; ix < n; ++ix) {
      const int64_t old_x = ix + dx;
      if (old_x < 0 || old_x >= n) continue;
      const size_t from = offset(static_cast<int>(old_x), static_cast<int>(old_y));
      log_odds[offset(ix, iy)] = log_odds_[from];
      seen[offset(ix, iy)] = seen_[from];
    }
  }
  log_odds_.swap(log_odds);
  seen_.swap(seen);
  origin_x_ = origin_x;
  origin_y_ = origin_y;
}

int FusedMap::integrate(const cv::Mat& classes, const cv::Mat& valid, const hal::Pose2D& camera,
                        double metres_per_px) {
  if (classes.empty() || classes.type() != CV_8UC1 || metres_per_px <= 0) return 0;
  const bool use_valid = !valid.empty() && valid.size == classes.size && valid.type() == CV_8UC1;
  const double cell = params_.cell_m;
  const double half_view_m = 0.5 * std::max(classes.rows, classes.cols) * metres_per_px;
  const double reach = std::min(params_.max_range_m, half_view_m * std::numbers::sqrt2);

  // Recentre if the view's disc would leave the grid (one cell of slack).
  const double size_m = params_.cells * cell;
  if (camera.x_m - reach < xMin() + cell || camera.x_m + reach > xMin() + size_m - cell ||
      camera.y_m - reach < yMin() + cell || camera.y_m + reach > yMin() + size_m - cell)
    recentre(camera.x_m, camera.y_m);

  // The view's bounding box in grid cells, clipped to the grid.
  const int n = params_.cells;
  const auto clampCell = [n](int64_t v) {
    return static_cast<int>(std::clamp<int64_t>(v, 0, n - 1));
  };
  const int box_x0 = clampCell(worldCell(camera.x_m - reach, cell) - origin_x_);
  const int box_x1 = clampCell(worldCell(camera.x_m + reach, cell) - origin_x_);
  const int box_y0 = clampCell(worldCell(camera.y_m - reach, cell) - origin_y_);
  const int box_y1 = clampCell(worldCell(camera.y_m + reach, cell) - origin_y_);
  const int box_w = box_x1 - box_x0 + 1;
  const int box_h = box_y1 - box_y0 + 1;
  const size_t box_cells = static_cast<size_t>(box_w) * static_cast<size_t>(box_h);
  free_count_.assign(box_cells, 0);
  obstacle_count_.assign(box_cells, 0);

  const double c = std::cos(camera.theta_rad);
  const double s = std::sin(camera.theta_rad);
  const double half_rows = classes.rows / 2.0;
  const double half_cols = classes.cols / 2.0;
  const double max_r2 = reach * reach;
  const double min_r2 = params_.min_range_m * params_.min_range_m;
  const double grid_x0 = xMin() + box_x0 * cell;  // the box's south-west corner
  const double grid_y0 = yMin() + box_y0 * cell;
  for (int row = 0; row < classes.rows; ++row) {
    const uint8_t* cls = classes.ptr<uint8_t>(row);
    const uint8_t* ok = use_valid ? valid.ptr<uint8_t>(row) : nullptr;
    const double forward = (half_rows - (row + 0.5)) * metres_per_px;
    for (int col = 0; col < classes.cols; ++col) {
      const uint8_t k = cls[col];
      if (k == kUnknown || (ok != nullptr && ok[col] == 0)) continue;
      const double left = (half_cols - (col + 0.5)) * metres_per_px;
      const double r2 = forward * forward + left * left;
      if (r2 > max_r2 || r2 < min_r2) continue;
      const double bx = (camera.x_m + c * forward - s * left - grid_x0) / cell;
      const double by = (camera.y_m + s * forward + c * left - grid_y0) / cell;
      if (!(bx >= 0 && by >= 0 && bx < box_w && by < box_h)) continue;
      const size_t at = static_cast<size_t>(static_cast<int>(by)) * static_cast<size_t>(box_w) +
                        static_cast<size_t>(static_cast<int>(bx));
      uint16_t& count = k == kFree ? free_count_[at] : obstacle_count_[at];
      if (count < UINT16_MAX) ++count;
    }
  }

  const auto lo = static_cast<float>(params_.log_odds_min);
  const auto hi = static_cast<float>(params_.log_odds_max);
  const auto per_free = static_cast<float>(params_.log_odds_free);
  const auto per_obstacle = static_cast<float>(params_.log_odds_obstacle);
  int updated = 0;
  for (int by = 0; by < box_h; ++by) {
    for (int bx = 0; bx < box_w; ++bx) {
      const size_t at =
          static_cast<size_t>(by) * static_cast<size_t>(box_w) + static_cast<size_t>(bx);
      const float nf = free_count_[at];
      const float no = obstacle_count_[at];
      if (nf + no == 0.0F) continue;
      const size_t cell_at = offset(box_x0 + bx, box_y0 + by);
      float& l = log_odds_[cell_at];
      l = std::clamp(l + (nf * per_free + no * per_obstacle) / (nf + no), lo, hi);
      seen_[cell_at] = 1;
      ++updated;
    }
  }
  return updated;
}

FusedMapCrop FusedMap::crop(double x_m, double y_m, int width, int height, double cell_m) const {
  FusedMapCrop out;
  if (width <= 0 || height <= 0 || cell_m <= 0) return out;
  out.width = width;
  out.height = height;
  out.cell_m = cell_m;
  out.x_min_m = x_m - 0.5 * width * cell_m;
  out.y_min_m = y_m - 0.5 * height * cell_m;
  const size_t total = static_cast<size_t>(width) * static_cast<size_t>(height);
  out.p_free.assign(total, 0);
  out.p_obstacle.assign(total, 0);
  const double grid_cell = params_.cell_m;
  const int n = params_.cells;
  // Grid cells whose centre lies in [from, to), as indices along one axis.
  const auto span = [grid_cell](double from, double to, double grid_min, int& i0, int& i1) {
    i0 = static_cast<int>(std::ceil((from - grid_min) / grid_cell - 0.5));
    i1 = static_cast<int>(std::ceil((to - grid_min) / grid_cell - 0.5)) - 1;
  };
  for (int row = 0; row < height; ++row) {
    const double y0 = out.y_min_m + row * cell_m;
    int iy0 = 0, iy1 = 0;
    span(y0, y0 + cell_m, yMin(), iy0, iy1);
    if (iy1 < iy0)
      iy0 = iy1 = static_cast<int>(std::floor((y0 + 0.5 * cell_m - yMin()) / grid_cell));
    for (int col = 0; col < width; ++col) {
      const double x0 = out.x_min_m + col * cell_m;
      int ix0 = 0, ix1 = 0;
      span(x0, x0 + cell_m, xMin(), ix0, ix1);
      if (ix1 < ix0)
        ix0 = ix1 = static_cast<int>(std::floor((x0 + 0.5 * cell_m - xMin()) / grid_cell));
      double sum = 0.0;
      int count = 0;
      for (int iy = std::max(iy0, 0); iy <= std::min(iy1, n - 1); ++iy)
        for (int ix = std::max(ix0, 0); ix <= std::min(ix1, n - 1); ++ix)
          if (seenAt(ix, iy)) {
            sum += probabilityOfLogOdds(logOddsAt(ix, iy));
            ++count;
          }
      if (count == 0) continue;
      const auto obstacle = static_cast<uint8_t>(std::lround(255.0 * sum / count));
      const size_t at =
          static_cast<size_t>(row) * static_cast<size_t>(width) + static_cast<size_t>(col);
      out.p_obstacle[at] = obstacle;
      out.p_free[at] = static_cast<uint8_t>(255 - obstacle);
    }
  }
  return out;
}

}  // namespace autochroma::freespace
