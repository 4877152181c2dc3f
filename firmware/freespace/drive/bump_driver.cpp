#include "freespace/drive/bump_driver.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::freespace::drive {

hal::WalkCommand BumpDriver::command(const hal::Pose2D& pose, const hal::Pose2D& goal,
                                     const hal::BumpReading& bump, double dt_s) {
  const BumpDriverParams& p = params_;
  if (bump.pressed && phase_ != Phase::kBackOff) {
    phase_ = Phase::kBackOff;
    phase_left_ = p.back_off_s;
    // Turn away from the touched side: contact on the left, turn right.
    turn_sign_ = bump.bearing_rad >= 0 ? -1.0 : 1.0;
  }
  switch (phase_) {
    case Phase::kBackOff:
      phase_left_ -= dt_s;
      if (phase_left_ <= 0) {
        phase_ = Phase::kTurnAway;
        phase_left_ = p.turn_away_rad;
      }
      return {-p.back_off_mps, 0.0, 0.0};
    case Phase::kTurnAway:
      phase_left_ -= p.max_turn_radps * dt_s;
      if (phase_left_ <= 0) {
        phase_ = Phase::kSideStep;
        phase_left_ = p.side_step_m;
      }
      return {0.0, 0.0, turn_sign_ * p.max_turn_radps};
    case Phase::kSideStep:
      phase_left_ -= p.cruise_mps * dt_s;
      if (phase_left_ <= 0) phase_ = Phase::kPursue;
      return {p.cruise_mps, 0.0, 0.0};
    case Phase::kPursue:
      break;
  }
  const double dx = goal.x_m - pose.x_m;
  const double dy = goal.y_m - pose.y_m;
  const double error = hal::wrapAngle(std::atan2(dy, dx) - pose.theta_rad);
  const double omega = std::clamp(2.0 * error, -p.max_turn_radps, p.max_turn_radps);
  if (std::abs(error) > p.turn_on_spot_rad) return {0.0, 0.0, omega};
  const double d = std::hypot(dx, dy);
  return {p.cruise_mps * std::cos(error) * std::min(1.0, 0.5 + d), 0.0, omega};
}

}  // namespace autochroma::freespace::drive
