// Labels the bird-eye pixels from the laser (seed 001, figure 3): free where
// the occupancy grid says the floor is free, obstacle where it says occupied
// and everywhere behind such a cell as seen from the mirror (the walls are
// taller than the viewpoint, so what the camera sees there is the wall), and
// unknown elsewhere. Unknown pixels and the robot's own body are neither
// trained on nor scored.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>

#include "freespace/bird_eye.hpp"
#include "freespace/occupancy_grid.hpp"
#include "hal/pose.hpp"

namespace autochroma::freespace {

inline constexpr uint8_t kObstacle = 0;
inline constexpr uint8_t kFree = 1;
inline constexpr uint8_t kUnknown = 255;

// The label mask (CV_8UC1: kFree, kObstacle, kUnknown) of the view taken with
// the mirror axis at `camera` (world frame; theta is the robot's heading).
void labelBirdEye(const BirdEyeView& view, const OccupancyGrid& grid, const hal::Pose2D& camera,
                  cv::Mat& labels);

}  // namespace autochroma::freespace
