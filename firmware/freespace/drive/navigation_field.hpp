// A navigation function over an obstacle raster: for every cell, the cost of
// the cheapest 8-connected path from it to the goal (Dijkstra from the goal).
// The local planner follows it downhill, so a goal behind a wall is reached
// through the gap rather than by pushing toward it in a straight line.
//
// A step costs its length, more the nearer it passes an obstacle (so paths
// keep to the middle of a corridor), and far more through cells too close for
// the body. Those are not forbidden: a goal that odometry drift has put inside
// a wall still has a finite cost round it, and the planner, which refuses
// arcs that touch, only goes as near as the clearance allows.
#pragma once

#include <opencv2/core.hpp>

#include "freespace/drive/obstacle_raster.hpp"

namespace autochroma::freespace::drive {

struct NavigationParams {
  double body_radius_m = 0.25;
  double blocked_margin_m = 0.03;  // closer than radius + this: the body cannot pass
  double blocked_cost = 25.0;      // per metre through such cells
  double comfort_m = 0.55;         // clearance below this costs extra...
  double near_cost = 3.0;          // ...up to this much more per metre at the blocked line
};

class NavigationField {
 public:
  // The goal is clamped into the raster's window (a goal beyond it is aimed
  // at through the window's edge).
  void compute(const ObstacleRaster& raster, double goal_x_m, double goal_y_m,
               const NavigationParams& params);
  // Path cost from (x, y) to the goal, in metres-equivalent; outside the
  // window, the straight-line distance plus the cost at the nearest edge cell.
  double costAt(double x_m, double y_m) const;
  bool ready() const { return !cost_.empty(); }

 private:
  double x_min_m_ = 0.0, y_min_m_ = 0.0, cell_m_ = 0.04;
  int size_ = 0;
  double goal_x_m_ = 0.0, goal_y_m_ = 0.0;
  cv::Mat cost_;  // CV_32FC1
};

}  // namespace autochroma::freespace::drive
