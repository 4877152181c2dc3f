// The laser scans of a drive, each with the pose it was taken from and the
// distance driven so far, so that a bird-eye view is labelled from the scans
// taken near it rather than from the whole drive. Odometry drifts: scans from
// far along the route disagree with the view's pose by more than a wall's
// thickness. Scan matching (scan_match_map.hpp) keeps the scans within a few
// metres of driving consistent to millimetres; dead reckoning alone, to
// centimetres.
//
// Each scan keeps two poses: the robot's estimate (scan-matched, or dead
// reckoning when matching is off) and dead reckoning alone, so that the two
// can be compared on one drive.
#pragma once

#include <cstdint>
#include <vector>

#include "freespace/occupancy_grid.hpp"
#include "hal/pose.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace {

enum class ScanPose : uint8_t { kEstimate, kDeadReckoning };

class ScanHistory {
 public:
  void add(const hal::RangeScan& scan, const hal::Pose2D& laser_pose, double travelled_m) {
    add(scan, laser_pose, laser_pose, travelled_m);
  }
  void add(const hal::RangeScan& scan, const hal::Pose2D& laser_pose,
           const hal::Pose2D& dead_reckoning_laser_pose, double travelled_m);
  size_t size() const { return scans_.size(); }
  void clear() { scans_.clear(); }

  // Clears `grid` and integrates every scan taken within `window_m` of driving
  // of `travelled_m`, each at the pose `which`. Returns the number of scans used.
  int buildGrid(double travelled_m, double window_m, OccupancyGrid& grid,
                ScanPose which = ScanPose::kEstimate) const;

 private:
  struct Record {
    hal::RangeScan scan;
    hal::Pose2D laser_pose;
    hal::Pose2D dead_reckoning_pose;
    double travelled_m = 0.0;
  };
  std::vector<Record> scans_;
};

}  // namespace autochroma::freespace
