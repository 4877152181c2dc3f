// The fused free-space map (freespace/fused_map.hpp) as FreeSpaceMap
// telemetry: what the ground station draws, for a laser robot that has just
// learnt its model and for a camera-only robot driving with one.
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <vector>

#include "freespace/fused_map.hpp"
#include "freespace/labelled_view.hpp"
#include "freespace/trainer.hpp"
#include "hal/pose.hpp"
#include "wire/image_messages.hpp"

namespace autochroma::app {

// A `cells` x `cells` crop of `cell_m` cells centred on (x, y), in the map's
// (odometry) frame, with the robot's pose: P(obstacle) in 16 levels, NaN
// where no view saw the cell (P(free) is one minus it, and not sent).
wire::ProbabilityGrid fusedMapGrid(const freespace::FusedMap& map, double centre_x_m,
                                   double centre_y_m, int cells, double cell_m,
                                   const hal::Pose2D& robot, uint32_t views_fused);

// Classifies every view with `classifier` and fuses it at its pose. Returns
// the number of views fused.
uint32_t fuseViews(const freespace::FreeSpaceClassifier& classifier,
                   const std::vector<freespace::LabelledView>& views, const cv::Mat& valid,
                   double metres_per_px, freespace::FusedMap& map);

// The map of a whole drive, as the laser robot publishes it: every view
// fused into a grid large enough to hold them all, cropped to their poses
// plus a view's reach and sent at no more than `max_cells` a side.
wire::ProbabilityGrid driveMapGrid(const freespace::FreeSpaceClassifier& classifier,
                                   const std::vector<freespace::LabelledView>& views,
                                   const cv::Mat& valid, double metres_per_px, int max_cells = 160);

}  // namespace autochroma::app
