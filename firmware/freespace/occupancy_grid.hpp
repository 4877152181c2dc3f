// Laser scans accumulated into an occupancy grid (seed 001, section 2.1.2):
// "multiple laser-range measurements can be accumulated in an occupancy grid,
// which indicates the probability that free space is present".
//
// The classic log-odds grid: each beam lowers the log-odds of the cells it
// passed through and raises the one it ended in. Log-odds add, so scans taken
// while driving combine in any order, and clamping keeps a cell able to change
// its mind when something moves. A beam that returns the maximum range saw
// nothing: the cells it crossed are free, and no cell is occupied.
#pragma once

#include <cstdint>
#include <vector>

#include "hal/pose.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace {

struct OccupancyGridParams {
  double x_min_m = -10.0;
  double y_min_m = -10.0;
  double size_m = 20.0;  // square, from (x_min, y_min)
  double cell_m = 0.04;
  double log_odds_free = -0.4;      // per beam through the cell
  double log_odds_occupied = 0.85;  // per beam ending in the cell
  double log_odds_min = -4.0;
  double log_odds_max = 4.0;
  // P(occupied) below this is free, above `occupied_above` occupied, else unknown.
  double free_below = 0.35;  // two beams through a fresh cell
  double occupied_above = 0.65;
};

enum class Cell : uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

class OccupancyGrid {
 public:
  explicit OccupancyGrid(const OccupancyGridParams& params = {});

  // Adds a scan taken with the laser at `laser_pose` (world frame). Invalid
  // scans are ignored. Returns the number of beams used.
  int integrate(const hal::RangeScan& scan, const hal::Pose2D& laser_pose);

  double probabilityOccupied(double x_m, double y_m) const;
  Cell cell(double x_m, double y_m) const;
  // The cell indices of a point, or false outside the grid.
  bool index(double x_m, double y_m, int& ix, int& iy) const;
  Cell cellAt(int ix, int iy) const;

  int cells() const { return n_; }
  const OccupancyGridParams& params() const { return params_; }
  void clear();

 private:
  void add(int ix, int iy, float delta);

  OccupancyGridParams params_;
  int n_ = 0;  // cells per side
  std::vector<float> log_odds_;
  float free_below_logit_ = 0.0F;
  float occupied_above_logit_ = 0.0F;
};

}  // namespace autochroma::freespace
