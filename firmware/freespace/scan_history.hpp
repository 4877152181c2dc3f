// The laser scans of a drive, each with the pose it was taken from and the
// distance driven so far, so that a bird-eye view is labelled from the scans
// taken near it rather than from the whole drive. Odometry drifts: scans from
// far along the route disagree with the view's pose by more than a wall's
// thickness, while the scans within a few metres of driving agree to
// centimetres.
#pragma once

#include <vector>

#include "freespace/occupancy_grid.hpp"
#include "hal/pose.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace {

class ScanHistory {
 public:
  void add(const hal::RangeScan& scan, const hal::Pose2D& laser_pose, double travelled_m);
  size_t size() const { return scans_.size(); }
  void clear() { scans_.clear(); }

  // Clears `grid` and integrates every scan taken within `window_m` of driving
  // of `travelled_m`. Returns the number of scans used.
  int buildGrid(double travelled_m, double window_m, OccupancyGrid& grid) const;

 private:
  struct Record {
    hal::RangeScan scan;
    hal::Pose2D laser_pose;
    double travelled_m = 0.0;
  };
  std::vector<Record> scans_;
};

}  // namespace autochroma::freespace
