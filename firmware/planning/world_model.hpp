// What the robot is told about its world (seed 000, Algorithm 1's Require
// lines): the colours to learn, Colors[], and for each colour its candidate
// regions, Regions[][]: known objects with a size and a 3-D position. The
// simulator's appearance data is not here; the robot never sees it.
#pragma once

#include <string>
#include <vector>

#include "hal/pose.hpp"

namespace autochroma::planning {

using ColorIndex = int;

struct CandidateRegion {
  std::string object;  // "beacon_pink_yellow", "ball", ...
  ColorIndex color = 0;
  double x_m = 0.0;  // centre, field frame
  double y_m = 0.0;
  double z_m = 0.0;       // height of the centre above the floor
  double width_m = 0.0;   // seen face, horizontal
  double height_m = 0.0;  // vertical
  // Colours that must be known before this region can be told apart: a pink
  // band on a beacon is found as "the band next to the yellow one".
  std::vector<ColorIndex> needs;
  // A rectangle painted on the floor (carpet, lines): width_m along its local
  // x, height_m along its local y, turned by yaw_rad. Seen from a robot it is
  // foreshortened, not a face.
  bool on_floor = false;
  double yaw_rad = 0.0;
  // A flat box standing upright (a goal's back wall, a border segment, a
  // corridor's wall): its width_m x height_m face looks along yaw_rad, either
  // way, and is foreshortened when seen from the side. Other standing objects
  // (cylinders, spheres, cubes) look about the same from every side.
  bool face = false;
  // A standing box too deep to be a face but longer than it is deep
  // (corridor 2's goal box): seen from its end, its end face shows, not
  // width_m. Cubes (a robot's body) look about the same from every side.
  bool elongated_box = false;
  // Front to back: the seen face stands this much nearer than the centre
  // (half of it). A box's depth_m; a cylinder's or sphere's diameter.
  double depth_m = 0.0;

  double area() const { return width_m * height_m; }
};

struct FieldBounds {
  double x_min_m = -3.0;
  double x_max_m = 3.0;
  double y_min_m = -2.0;
  double y_max_m = 2.0;
};

struct WorldModel {
  std::vector<std::string> colors;       // Colors[]
  std::vector<CandidateRegion> regions;  // Regions[][], flattened
  // Paint on the floor that is no candidate (the field's lines, too narrow to
  // learn from): known, so that a floor's samples leave it out.
  std::vector<CandidateRegion> markings;
  FieldBounds bounds;
  // Where the robot works after learning (issue 27): the world's test
  // points, walked in turn.
  std::vector<hal::Pose2D> patrol;
};

}  // namespace autochroma::planning
