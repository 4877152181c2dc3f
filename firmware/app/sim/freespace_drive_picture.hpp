// The picture of a drive trial, in the world frame: the maze's walls and
// crates (truth, dark), the map the robot drove on (its fused free-space map,
// or the laser's grid) placed where the robot's dead-reckoning frame began,
// the true path (blue), the path the robot believed it drove (orange), the
// waypoints (green reached, red given up) and each collision (a red ring).
// Where the map and the walls disagree, the map is wrong or odometry drifted.
#pragma once

#include <opencv2/core.hpp>
#include <string>
#include <vector>

#include "app/sim/sim_freespace_drive.hpp"
#include "sim/scene.hpp"
#include "vision/picture_labels.hpp"

namespace autochroma::app {

// One trial at `px_per_m` over the scene's room, RGB (CV_8UC3).
cv::Mat drivePicture(const sim::Scene& scene, const DriveTrial& trial, const MazeRoute& route,
                     double px_per_m = 60.0);

// What drivePicture's colours mean, for the picture's legend.
std::vector<vision::LegendEntry> driveLegend();
// Drive pictures (one, or tiled) under `title`, over driveLegend().
vision::RgbImage drivePage(const cv::Mat& pictures, const std::string& title);
inline constexpr const char* kSeedPictureTitle =
    "Seed 1's drive trials: a row a route, a column a robot; 50 px a metre";

// Panels side by side and rows under each other, with a gap.
cv::Mat tilePictures(const std::vector<std::vector<cv::Mat>>& rows, int gap = 6);

}  // namespace autochroma::app
