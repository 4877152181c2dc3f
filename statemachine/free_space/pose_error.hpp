// How far a drive's pose estimate is from where the robot really was, where a
// simulator knows it: at each kept view from the start of the drive, and
// within each view's window of scans (the scans' poses relative to the
// view's), which is what the view's labels depend on.
#pragma once

#include <vector>

#include "hal/pose.hpp"

namespace autochroma::free_space {

struct PoseErrors {
  int views = 0;
  double mean_m = 0.0;  // at the views, from the start of the drive
  double max_m = 0.0;
  double max_heading_rad = 0.0;
  int window_scans = 0;        // scan-to-view pairs within the windows
  double window_mean_m = 0.0;  // a scan's pose relative to its view's
  double window_max_m = 0.0;
  double window_max_heading_rad = 0.0;
};

// One pose, estimated and true (the truth from the drive's start), with the
// odometer reading when it was taken.
struct PosePair {
  hal::Pose2D estimate;
  hal::Pose2D truth;
  double travelled_m = 0.0;
};

// `a` seen from `b`: the pose of `a` in `b`'s frame.
hal::Pose2D relativePose(const hal::Pose2D& a, const hal::Pose2D& b);

PoseErrors poseErrors(const std::vector<PosePair>& views, const std::vector<PosePair>& scans,
                      double window_m);

}  // namespace autochroma::free_space
