// A bird-eye view with the labels the laser gave it, as the classifiers train
// and are scored on (seed 001, figure 3).
#pragma once

#include <opencv2/core.hpp>

#include "hal/pose.hpp"

namespace autochroma::freespace {

struct LabelledView {
  cv::Mat view;              // bird-eye, YCbCr (CV_8UC3)
  cv::Mat labels;            // from the laser: kFree, kObstacle, kUnknown (laser_labeler.hpp)
  cv::Mat truth;             // from the simulator when there is one, else empty
  hal::Pose2D pose;          // odometry, scan-matched, when the view was taken
  double travelled_m = 0.0;  // odometer reading when the view was taken
  double route_m = 0.0;      // how far along the route it was taken
};

}  // namespace autochroma::freespace
