// The localisation landmarks of a world, and what the object detector needs to
// recognise each one, derived from the world model's candidate regions alone
// (no object names are interpreted):
//  - a beacon is two regions of different colours stacked at the same x, y, one
//    band directly on top of the other; which colour is on top tells the
//    beacons apart (seed 000's field has pink over yellow and yellow over pink);
//  - a goal is a single region at one end of the field (x near x_min or x_max)
//    that is wider than it is tall;
//  - a ball is a single small region about as wide as tall resting on the floor.
//    It is detected, but it moves, so it is not a landmark.
// Regions lying on the floor (centre at z = 0: carpet, lines, shadows) and
// anything else (robots) are not detected. In a stack of more than two regions
// the top two are the bands and the rest a base (a beacon's white pole). A beacon or goal that
// another one shares its colours with cannot be identified by colour, so both are left out.
#pragma once

#include <string>
#include <vector>

#include "localization/observation_model.hpp"
#include "planning/world_model.hpp"

namespace autochroma::perception {

struct BeaconSpec {
  int landmark = -1;  // index into LandmarkTable::landmarks
  planning::ColorIndex top_color = 0;
  planning::ColorIndex bottom_color = 0;
  double top_center_z_m = 0.0;  // height of each band's centre above the floor
  double bottom_center_z_m = 0.0;
  double top_height_m = 0.0;  // each band's vertical extent
  double bottom_height_m = 0.0;
  double width_m = 0.0;  // the bands' mean width (the cylinder's diameter)
  // The pole's colour under the bottom band, or -1: its region joins whatever
  // of that colour stands behind (the white border wall), and hides nothing.
  planning::ColorIndex base_color = -1;

  double topZ() const { return top_center_z_m + top_height_m / 2; }
  // Where the bands meet: the mean of the two faces, which a well-formed beacon
  // has at the same height.
  double boundaryZ() const {
    return 0.5 * ((top_center_z_m - top_height_m / 2) + (bottom_center_z_m + bottom_height_m / 2));
  }
  double bottomZ() const { return bottom_center_z_m - bottom_height_m / 2; }
};

struct GoalSpec {
  int landmark = -1;
  planning::ColorIndex color = 0;
  double center_z_m = 0.0;
  double width_m = 0.0;
  double height_m = 0.0;

  double topZ() const { return center_z_m + height_m / 2; }
  double bottomZ() const { return center_z_m - height_m / 2; }
};

struct BallSpec {
  planning::ColorIndex color = 0;
  double center_z_m = 0.0;
  double diameter_m = 0.0;
};

struct LandmarkTable {
  // Beacons first, then goals, each in the order of its first region; named
  // "beacon_<top>_<bottom>" and "goal_<colour>" from the colour names.
  std::vector<localization::Landmark> landmarks;
  std::vector<BeaconSpec> beacons;
  std::vector<GoalSpec> goals;
  std::vector<BallSpec> balls;
  // Colours of regions lying on the floor (carpet, lines, shadows): what meets
  // the foot of a goal without hiding it.
  std::vector<planning::ColorIndex> floor_colors;
  // One line per region (or stack) left out and why, for logs and tests.
  std::vector<std::string> ignored;
};

struct LandmarkTableParams {
  double same_place_m = 0.02;  // regions whose x, y agree this closely are one object
  // The gap or overlap allowed between the faces of two stacked bands.
  double band_adjacency_m = 0.02;
  double min_band_width_ratio = 0.7;  // narrower band over wider
  double floor_z_m = 1e-3;            // a centre this low lies on the floor
  // A goal's centre is this close to x_min or x_max, or beyond.
  double goal_end_distance_m = 0.5;
  double ball_max_size_m = 0.3;
  double ball_aspect_tolerance = 0.25;  // |width - height| over the larger
  double ball_floor_tolerance = 0.25;   // |z - height / 2| over the height
};

LandmarkTable buildLandmarkTable(const planning::WorldModel& world,
                                 const LandmarkTableParams& params = {});

}  // namespace autochroma::perception
