// Odometry corrected by scan matching, incrementally (SLAM-lite): each scan
// is matched against a local map of the scans before it, placed at their
// corrected poses, and the corrected pose is where the next prediction
// starts from. The map is a sliding window of key scans (one every
// `key_distance_m` of driving or `key_angle_rad` of turning) from the last
// `window_m` of driving: it stays consistent with the scans that built it,
// never mixes two passes of the same place (no loop closure), and its size
// is bounded by `max_key_scans`, so one scan costs at most one match and one
// field rebuild. A new key scan is usually stamped into the field as it is;
// the field is rebuilt from the window's key scans only when the new one
// falls partly outside it, or when `stale_key_scans` have left the window.
#pragma once

#include <deque>
#include <vector>

#include "freespace/scan_match.hpp"
#include "freespace/scan_match_field.hpp"
#include "hal/pose.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace {

struct LocalScanMapParams {
  LikelihoodFieldParams field;
  ScanMatchParams match;
  double key_distance_m = 0.1;
  double key_angle_rad = 0.087;  // 5 degrees
  double window_m = 3.0;         // of driving: the key scans the map keeps
  size_t max_key_scans = 48;
  size_t stale_key_scans = 8;     // out of the window but still in the field
  double outside_share = 0.05;    // of a new key scan's points, beyond the field: rebuild
  int reset_after_refusals = 10;  // in a row: the map is let go and starts again
};

struct ScanMatchCounts {
  int matched = 0;
  int partial = 0;
  int refused = 0;
};

class LocalScanMap {
 public:
  explicit LocalScanMap(const LocalScanMapParams& params = {});

  // Corrects `predicted` (the laser's pose in the world when `scan` was
  // taken, from the last correction and odometry since) by matching `scan`
  // against the map; the scan then joins the map if it is a key scan. An
  // invalid scan is refused and changes nothing.
  ScanMatch correct(const hal::RangeScan& scan, const hal::Pose2D& predicted, double travelled_m);

  void clear();
  size_t keyScans() const { return keys_.size(); }
  int rebuilds() const { return rebuilds_; }
  int resets() const { return resets_; }
  const ScanMatchCounts& counts() const { return counts_; }
  const LocalScanMapParams& params() const { return params_; }

 private:
  struct KeyScan {
    std::vector<ScanPoint> world;  // the scan's points at its corrected pose
    hal::Pose2D pose;
    double travelled_m = 0.0;
  };
  void rebuild();

  LocalScanMapParams params_;
  std::deque<KeyScan> keys_;
  LikelihoodField field_;
  std::vector<ScanPoint> merged_;
  ScanMatchCounts counts_;
  size_t stale_ = 0;  // key scans dropped from the window since the last rebuild
  int rebuilds_ = 0;
  int refusals_ = 0;  // in a row
  int resets_ = 0;
};

}  // namespace autochroma::freespace
