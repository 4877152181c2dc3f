#include "freespace/scan_history.hpp"

#include <cmath>

namespace autochroma::freespace {

void ScanHistory::add(const hal::RangeScan& scan, const hal::Pose2D& laser_pose,
                      const hal::Pose2D& dead_reckoning_laser_pose, double travelled_m) {
  if (!scan.valid) return;
  scans_.push_back({scan, laser_pose, dead_reckoning_laser_pose, travelled_m});
}

int ScanHistory::buildGrid(double travelled_m, double window_m, OccupancyGrid& grid,
                           ScanPose which) const {
  grid.clear();
  int used = 0;
  for (const Record& r : scans_) {
    if (std::abs(r.travelled_m - travelled_m) > window_m) continue;
    grid.integrate(r.scan, which == ScanPose::kEstimate ? r.laser_pose : r.dead_reckoning_pose);
    ++used;
  }
  return used;
}

}  // namespace autochroma::freespace
