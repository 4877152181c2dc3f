// The blind baseline: a robot with no model of what it sees drives straight
// at each waypoint by odometry, as the route's operator would, and learns of
// a wall only by running into it. A bump stops it; it backs off, turns away
// from the side it touched and drives on a short way before aiming at the
// waypoint again.
#pragma once

#include "hal/bump_sensor.hpp"
#include "hal/joints.hpp"
#include "hal/pose.hpp"

namespace autochroma::freespace::drive {

struct BumpDriverParams {
  double cruise_mps = 0.35;
  double max_turn_radps = 1.2;
  double turn_on_spot_rad = 0.5;  // heading error beyond which it turns before driving
  double back_off_s = 0.6;
  double back_off_mps = 0.2;
  double turn_away_rad = 0.9;
  double side_step_m = 0.4;  // driven after turning away, before aiming again
};

class BumpDriver {
 public:
  explicit BumpDriver(const BumpDriverParams& params = {}) : params_(params) {}

  // The command for this cycle of `dt_s` at `pose` (odometry) toward `goal`.
  hal::WalkCommand command(const hal::Pose2D& pose, const hal::Pose2D& goal,
                           const hal::BumpReading& bump, double dt_s);

 private:
  enum class Phase { kPursue, kBackOff, kTurnAway, kSideStep };
  BumpDriverParams params_;
  Phase phase_ = Phase::kPursue;
  double phase_left_ = 0.0;  // seconds, radians or metres still to go in the phase
  double turn_sign_ = 1.0;
};

}  // namespace autochroma::freespace::drive
