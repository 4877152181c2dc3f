// The laser labeler's settings (laser_labeler.hpp), apart so that a robot's
// parameters can hold them without the label constants coming along.
#pragma once

namespace autochroma::freespace {

struct LaserLabelerParams {
  double max_unknown_gap_m = 0.02;  // along a line of sight, before the floor beyond is unknown
  double rays_per_pixel = 2.0;      // lines of sight per bird-eye pixel at the view's edge
};

}  // namespace autochroma::freespace
