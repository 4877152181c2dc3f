#include "freespace/drive/obstacle_raster.hpp"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

namespace autochroma::freespace::drive {
namespace {

ObstacleRaster emptyWindow(double x_m, double y_m, const RasterParams& params) {
  ObstacleRaster r;
  r.cell_m = params.cell_m;
  r.size = params.size;
  // Snap to the cell grid so a window moved by a fraction of a cell does not
  // resample the map differently.
  r.x_min_m = (std::floor(x_m / params.cell_m) - params.size / 2) * params.cell_m;
  r.y_min_m = (std::floor(y_m / params.cell_m) - params.size / 2) * params.cell_m;
  r.obstacle = cv::Mat::zeros(params.size, params.size, CV_8UC1);
  return r;
}

void dropSmallBlobs(cv::Mat& obstacle, int min_cells) {
  if (min_cells <= 1) return;
  cv::Mat labels, stats, centroids;
  const int n = cv::connectedComponentsWithStats(obstacle, labels, stats, centroids, 8, CV_32S);
  for (int row = 0; row < obstacle.rows; ++row) {
    const int* l = labels.ptr<int>(row);
    uint8_t* o = obstacle.ptr<uint8_t>(row);
    for (int col = 0; col < obstacle.cols; ++col)
      if (l[col] > 0 && l[col] < n && stats.at<int>(l[col], cv::CC_STAT_AREA) < min_cells)
        o[col] = 0;
  }
}

}  // namespace

bool ObstacleRaster::index(double x_m, double y_m, int& col, int& row) const {
  const double fc = (x_m - x_min_m) / cell_m;
  const double fr = (y_m - y_min_m) / cell_m;
  if (!(fc >= 0 && fr >= 0 && fc < size && fr < size)) return false;
  col = static_cast<int>(fc);
  row = static_cast<int>(fr);
  return true;
}

double ObstacleRaster::clearanceAt(double x_m, double y_m, double far_m) const {
  // Bilinear between cell centres, so a move of a centimetre changes the
  // clearance by about a centimetre rather than by a whole cell.
  const double fc = (x_m - x_min_m) / cell_m - 0.5;
  const double fr = (y_m - y_min_m) / cell_m - 0.5;
  if (!(fc >= 0 && fr >= 0 && fc < size - 1 && fr < size - 1)) {
    int col = 0, row = 0;
    if (!index(x_m, y_m, col, row)) return far_m;
    return std::min(far_m, static_cast<double>(clearance_m.at<float>(row, col)));
  }
  const int c0 = static_cast<int>(fc);
  const int r0 = static_cast<int>(fr);
  const double ac = fc - c0;
  const double ar = fr - r0;
  const float* lo = clearance_m.ptr<float>(r0);
  const float* hi = clearance_m.ptr<float>(r0 + 1);
  const double d =
      (1 - ar) * ((1 - ac) * lo[c0] + ac * lo[c0 + 1]) + ar * ((1 - ac) * hi[c0] + ac * hi[c0 + 1]);
  return std::min(far_m, d);
}

bool ObstacleRaster::obstacleAt(double x_m, double y_m) const {
  int col = 0, row = 0;
  return index(x_m, y_m, col, row) && obstacle.at<uint8_t>(row, col) != 0;
}

void computeClearance(ObstacleRaster& raster) {
  // distanceTransform measures to the nearest zero pixel: free cells are
  // non-zero, obstacles zero.
  cv::Mat free_cells = raster.obstacle == 0;
  if (cv::countNonZero(raster.obstacle) == 0) {
    raster.clearance_m = cv::Mat(raster.size, raster.size, CV_32FC1,
                                 cv::Scalar(static_cast<float>(raster.size * raster.cell_m)));
    return;
  }
  cv::distanceTransform(free_cells, raster.clearance_m, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  raster.clearance_m *= raster.cell_m;
}

ObstacleRaster rasterOf(const FusedMap& map, double x_m, double y_m, const RasterParams& params) {
  ObstacleRaster r = emptyWindow(x_m, y_m, params);
  for (int row = 0; row < r.size; ++row) {
    uint8_t* o = r.obstacle.ptr<uint8_t>(row);
    const double y = r.y_min_m + (row + 0.5) * r.cell_m;
    for (int col = 0; col < r.size; ++col) {
      const double x = r.x_min_m + (col + 0.5) * r.cell_m;
      int ix = 0, iy = 0;
      if (!map.index(x, y, ix, iy) || !map.seenAt(ix, iy)) continue;
      const double p = 1.0 / (1.0 + std::exp(-static_cast<double>(map.logOddsAt(ix, iy))));
      if (p > params.obstacle_above) o[col] = 1;
    }
  }
  dropSmallBlobs(r.obstacle, params.min_blob_cells);
  computeClearance(r);
  return r;
}

ObstacleRaster rasterOf(const OccupancyGrid& grid, double x_m, double y_m,
                        const RasterParams& params) {
  ObstacleRaster r = emptyWindow(x_m, y_m, params);
  // Every grid cell a raster cell covers, so a finer grid's thin walls stay:
  // the raster cell is an obstacle if any of them is occupied.
  const int sub = std::max(1, static_cast<int>(std::lround(r.cell_m / grid.params().cell_m)));
  const double step = r.cell_m / sub;
  for (int row = 0; row < r.size; ++row) {
    uint8_t* o = r.obstacle.ptr<uint8_t>(row);
    for (int col = 0; col < r.size; ++col) {
      for (int k = 0; k < sub * sub && o[col] == 0; ++k) {
        const double x = r.x_min_m + col * r.cell_m + (k % sub + 0.5) * step;
        const double y = r.y_min_m + row * r.cell_m + (k / sub + 0.5) * step;
        if (grid.cell(x, y) == Cell::kOccupied) o[col] = 1;
      }
    }
  }
  dropSmallBlobs(r.obstacle, params.min_blob_cells);
  computeClearance(r);
  return r;
}

}  // namespace autochroma::freespace::drive
