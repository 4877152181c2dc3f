// Classified bird-eye views fused into one free-space map (issue 28, item 4).
//
// One view says, per pixel, free, obstacle or unknown (FreeSpaceClassifier::
// classify). A single view is noisy and only sees what is around the robot
// now; the map accumulates every view into a world-aligned grid of log-odds
// (positive: obstacle), the way the laser's OccupancyGrid accumulates scans.
// Each view adds to a cell once, weighted by how many of the view's pixels
// in the cell were free and how many obstacle, so the evidence does not
// depend on how many bird-eye pixels a cell happens to cover. Log-odds are
// clamped, so later views can change a cell's mind (a wall seen from the
// wrong side hides floor that a later view sees as free).
//
// Memory is bounded: the grid is a fixed square of cells that scrolls by
// whole cells to keep the camera's view inside it, forgetting what falls
// off the far edge. Cells never seen are unknown (P = 0.5, `seen` false).
//
// Frames: the map is in whatever frame the camera poses are given in (a
// camera-only robot's dead reckoning). Bird-eye views have forward up and
// left to the left, the mirror axis at their centre (freespace/bird_eye.hpp).
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "hal/pose.hpp"

namespace autochroma::freespace {

struct FusedMapParams {
  double cell_m = 0.04;
  int cells = 256;  // per side: 10.24 m at 4 cm
  // Per view, for a cell whose pixels were all free (or all obstacle).
  double log_odds_free = -0.5;
  double log_odds_obstacle = 0.7;
  double log_odds_min = -3.5;
  double log_odds_max = 3.5;
  // Pixels farther than this from the camera are not fused: the bird-eye
  // view's resolution (and the classifier's) falls with distance.
  double max_range_m = 3.0;
  // Cells near the camera closer than this are not fused either (the robot's
  // body is masked in the view anyway; this keeps its rim out).
  double min_range_m = 0.0;
};

// A map cell as a planner or a display sees it.
// (Not kFree and kObstacle: GCC 12 takes scoped enumerators for shadows of
// laser_labeler.hpp's constants.)
enum class MapCell : uint8_t { kUnseen = 0, kOpen = 1, kBlocked = 2 };

// A world-aligned crop of the map for telemetry: row 0 is the crop's
// southern edge (lowest y), column 0 its western edge (lowest x). Per cell,
// P(free) and P(obstacle) in 0..255; both are 0 where no view has seen the
// cell, and they sum to 255 (to rounding) where one has.
struct FusedMapCrop {
  int width = 0;
  int height = 0;
  double cell_m = 0.0;
  double x_min_m = 0.0;  // the crop's south-west corner
  double y_min_m = 0.0;
  std::vector<uint8_t> p_free;  // row-major, width * height
  std::vector<uint8_t> p_obstacle;
};

class FusedMap {
 public:
  explicit FusedMap(const FusedMapParams& params = {});

  // Fuses one classified view (CV_8UC1 of kFree / kObstacle / kUnknown, from
  // freespace/laser_labeler.hpp) taken with the mirror axis at `camera`
  // (theta: the robot's heading). Pixels outside `valid` (CV_8UC1, non-zero
  // where usable; may be empty) are skipped. Recentres the grid first if the
  // view would leave it. Returns the number of cells updated.
  int integrate(const cv::Mat& classes, const cv::Mat& valid, const hal::Pose2D& camera,
                double metres_per_px);

  // P(obstacle) of the cell holding (x, y); 0.5 outside the grid or unseen.
  double probabilityOccupied(double x_m, double y_m) const;
  double probabilityFree(double x_m, double y_m) const {
    return 1.0 - probabilityOccupied(x_m, y_m);
  }
  bool seen(double x_m, double y_m) const;
  // Free below `free_below`, obstacle above `obstacle_above`, else unknown;
  // one view is enough either way at the defaults.
  MapCell cell(double x_m, double y_m, double free_below = 0.4, double obstacle_above = 0.6) const;

  // Keeps the grid's centre within a cell of (x, y), shifting what is kept.
  void recentre(double x_m, double y_m);
  void clear();

  // A width x height crop of `cell_m` cells centred on (x, y), world-aligned.
  // Where a crop cell covers several grid cells, their seen probabilities
  // are averaged.
  FusedMapCrop crop(double x_m, double y_m, int width, int height, double cell_m) const;

  // Raw access for planners and pictures.
  int cells() const { return params_.cells; }
  double cellSize() const { return params_.cell_m; }
  double xMin() const { return origin_x_ * params_.cell_m; }  // the grid's south-west corner
  double yMin() const { return origin_y_ * params_.cell_m; }
  bool index(double x_m, double y_m, int& ix, int& iy) const;
  float logOddsAt(int ix, int iy) const { return log_odds_[offset(ix, iy)]; }
  bool seenAt(int ix, int iy) const { return seen_[offset(ix, iy)] != 0; }
  const FusedMapParams& params() const { return params_; }

 private:
  size_t offset(int ix, int iy) const {
    return static_cast<size_t>(iy) * static_cast<size_t>(params_.cells) + static_cast<size_t>(ix);
  }
  void shiftTo(int64_t origin_x, int64_t origin_y);

  FusedMapParams params_;
  int64_t origin_x_ = 0;  // world cell index of grid cell (0, 0)
  int64_t origin_y_ = 0;
  std::vector<float> log_odds_;
  std::vector<uint8_t> seen_;
  // Per-view scratch: free and obstacle pixel counts per cell of the view's box.
  std::vector<uint16_t> free_count_, obstacle_count_;
};

}  // namespace autochroma::freespace
