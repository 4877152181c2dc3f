#include "app/fused_map_message.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autochroma::app {
namespace {
constexpr float kLevels = 16.0f;
}  // namespace

wire::ProbabilityGrid fusedMapGrid(const freespace::FusedMap& map, double centre_x_m,
                                   double centre_y_m, int cells, double cell_m,
                                   const hal::Pose2D& robot, uint32_t views_fused) {
  const freespace::FusedMapCrop crop = map.crop(centre_x_m, centre_y_m, cells, cells, cell_m);
  wire::ProbabilityGrid g;
  g.width = static_cast<uint32_t>(crop.width);
  g.height = static_cast<uint32_t>(crop.height);
  g.resolution_m = static_cast<float>(crop.cell_m);
  g.origin_x_m = static_cast<float>(crop.x_min_m);
  g.origin_y_m = static_cast<float>(crop.y_min_m);
  g.frame = telemetry::FreeSpaceMap::ODOMETRY;
  g.robot_x_m = static_cast<float>(robot.x_m);
  g.robot_y_m = static_cast<float>(robot.y_m);
  g.robot_theta_rad = static_cast<float>(robot.theta_rad);
  g.views_fused = views_fused;
  // One layer: where a view has seen the cell P(free) is 1 - P(obstacle),
  // so sending both would double the bytes for nothing. And 16 levels are
  // as many as a display or a planner's threshold uses, while they make the
  // runs the link's coding compresses: 44 kB for both layers at full
  // resolution, 12.6 kB this way on the normal maze.
  const size_t n = crop.p_free.size();
  g.occupancy_probability.resize(n);
  constexpr float kUnseen = std::numeric_limits<float>::quiet_NaN();
  for (size_t i = 0; i < n; ++i) {
    // The crop says 0 and 0 where no view has seen the cell.
    const bool seen = crop.p_free[i] != 0 || crop.p_obstacle[i] != 0;
    g.occupancy_probability[i] =
        seen ? std::round(crop.p_obstacle[i] / 255.0f * kLevels) / kLevels : kUnseen;
  }
  return g;
}

uint32_t fuseViews(const freespace::FreeSpaceClassifier& classifier,
                   const std::vector<freespace::LabelledView>& views, const cv::Mat& valid,
                   double metres_per_px, freespace::FusedMap& map) {
  cv::Mat classes;
  uint32_t fused = 0;
  for (const freespace::LabelledView& v : views) {
    classifier.classify(v.view, valid, classes);
    map.integrate(classes, valid, v.pose, metres_per_px);
    ++fused;
  }
  return fused;
}

wire::ProbabilityGrid driveMapGrid(const freespace::FreeSpaceClassifier& classifier,
                                   const std::vector<freespace::LabelledView>& views,
                                   const cv::Mat& valid, double metres_per_px, int max_cells) {
  if (views.empty()) return {};
  double x_lo = views.front().pose.x_m, x_hi = x_lo;
  double y_lo = views.front().pose.y_m, y_hi = y_lo;
  for (const freespace::LabelledView& v : views) {
    x_lo = std::min(x_lo, v.pose.x_m);
    x_hi = std::max(x_hi, v.pose.x_m);
    y_lo = std::min(y_lo, v.pose.y_m);
    y_hi = std::max(y_hi, v.pose.y_m);
  }
  freespace::FusedMapParams params;
  const double reach = params.max_range_m;
  const double side = std::max(x_hi - x_lo, y_hi - y_lo) + 2 * reach;
  // One grid holds the whole drive: no view scrolls another off it.
  params.cells = static_cast<int>(std::ceil(side / params.cell_m)) + 2;
  freespace::FusedMap map(params);
  const double cx = (x_lo + x_hi) / 2, cy = (y_lo + y_hi) / 2;
  map.recentre(cx, cy);
  const uint32_t fused = fuseViews(classifier, views, valid, metres_per_px, map);
  const double cell = std::max(params.cell_m, side / max_cells);
  const int cells = std::min(max_cells, static_cast<int>(std::ceil(side / cell)));
  return fusedMapGrid(map, cx, cy, cells, cell, views.back().pose, fused);
}

}  // namespace autochroma::app
