// The local planner: a dynamic-window choice among constant (v, omega) arcs
// (Fox, Burgard and Thrun's DWA). Each candidate arc is rolled forward a few
// seconds over the obstacle raster. An arc whose body disc comes closer to an
// obstacle than the safety margin within the first `commit_s` is refused,
// since the robot may be on it until the next decision and the map's next
// update. The others are scored by the progress they make down the navigation
// field, the clearance they keep, and their speed. With no admissible arc
// that moves, the robot turns on the spot (the body is a disc: turning never
// touches) toward the field's downhill direction.
#pragma once

#include "freespace/drive/navigation_field.hpp"
#include "freespace/drive/obstacle_raster.hpp"
#include "hal/joints.hpp"
#include "hal/pose.hpp"

namespace autochroma::freespace::drive {

struct PlannerParams {
  double body_radius_m = 0.25;
  double max_speed_mps = 0.35;
  double max_turn_radps = 1.2;
  int speeds = 6;            // 0 .. max in equal steps, 0 excluded (turning is the fallback)
  double reverse_mps = 0.1;  // one slow reverse speed besides (0: none): backing out
  int turns = 15;            // -max .. max
  double horizon_s = 2.5;
  double commit_s = 1.2;
  double sample_s = 0.1;
  double safety_m = 0.10;  // least clearance of the body's edge on the committed part
  // Already closer than safety_m (the map changed its mind, or a pocket of
  // the map): arcs may dip this much more, never below least_m, and must end
  // their committed part no closer than they began, so the robot moves out
  // rather than freezing or creeping further in.
  double pocket_allowance_m = 0.03;
  double least_m = 0.03;
  double clearance_cap_m = 0.4;  // clearance beyond this earns nothing more
  // Score weights.
  double w_progress = 1.0;
  double w_clearance = 0.6;
  double w_speed = 0.15;
  // An arc must bring the robot at least this share of `reach` down the
  // navigation field, or the robot turns on the spot instead.
  double min_progress = 0.02;
};

struct PlanChoice {
  hal::WalkCommand command;
  bool admissible = false;       // an arc that moves was found; false: turning on the spot
  double min_clearance_m = 0.0;  // of the chosen arc's body edge, over the horizon
  double score = 0.0;
  double progress = 0.0;  // down the field, as a share of max speed x horizon
};

class LocalPlanner {
 public:
  explicit LocalPlanner(const PlannerParams& params = {}) : params_(params) {}

  // `pose` in the raster's frame (the robot's dead reckoning).
  PlanChoice choose(const hal::Pose2D& pose, const ObstacleRaster& raster,
                    const NavigationField& field) const;

  const PlannerParams& params() const { return params_; }

 private:
  PlannerParams params_;
};

}  // namespace autochroma::freespace::drive
