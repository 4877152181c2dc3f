// What a local planner needs of a map: a square window round the robot,
// world-aligned, saying per cell whether it is an obstacle, and how far each
// cell is from the nearest obstacle (a distance transform). Made from the
// camera's fused free-space map or from the laser's occupancy grid, so the
// same planner drives on either and the comparison is of the sensing alone.
//
// Cells the map has never seen are not obstacles: the planner is optimistic
// about what it has not looked at, and the camera sees a few metres all round.
#pragma once

#include <opencv2/core.hpp>

#include "freespace/fused_map.hpp"
#include "freespace/occupancy_grid.hpp"

namespace autochroma::freespace::drive {

struct ObstacleRaster {
  double x_min_m = 0.0;  // the window's south-west corner
  double y_min_m = 0.0;
  double cell_m = 0.04;
  int size = 0;         // cells per side
  cv::Mat obstacle;     // CV_8UC1, 1 = obstacle; row = y, column = x
  cv::Mat clearance_m;  // CV_32FC1, distance from the cell's centre to the nearest obstacle cell

  bool index(double x_m, double y_m, int& col, int& row) const;
  // Distance to the nearest obstacle; `far_m` outside the window.
  double clearanceAt(double x_m, double y_m, double far_m = 10.0) const;
  bool obstacleAt(double x_m, double y_m) const;
};

struct RasterParams {
  int size = 200;  // 8 m at 4 cm: the planner's arcs and the next waypoint fit
  double cell_m = 0.04;
  // Fused map: a seen cell with P(obstacle) above this is an obstacle.
  double obstacle_above = 0.75;
  // Obstacle blobs of fewer cells than this are dropped as the classifier's
  // speckle (0 keeps all). A wall or a crate seen from 3 m is hundreds.
  int min_blob_cells = 20;
};

// The window centred on (x, y), from either map; clearance computed.
ObstacleRaster rasterOf(const FusedMap& map, double x_m, double y_m, const RasterParams& params);
ObstacleRaster rasterOf(const OccupancyGrid& grid, double x_m, double y_m,
                        const RasterParams& params);

// Fills clearance_m from obstacle (a Euclidean distance transform).
void computeClearance(ObstacleRaster& raster);

}  // namespace autochroma::freespace::drive
