#include "freespace/drive/local_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

namespace autochroma::freespace::drive {
namespace {

// Where a constant (v, w) arc from `pose` is after t seconds.
hal::Pose2D alongArc(const hal::Pose2D& pose, double v, double w, double t) {
  if (std::abs(w) < 1e-9)
    return {pose.x_m + v * t * std::cos(pose.theta_rad),
            pose.y_m + v * t * std::sin(pose.theta_rad), pose.theta_rad};
  const double theta = pose.theta_rad + w * t;
  const double r = v / w;
  return {pose.x_m + r * (std::sin(theta) - std::sin(pose.theta_rad)),
          pose.y_m - r * (std::cos(theta) - std::cos(pose.theta_rad)), theta};
}

}  // namespace

PlanChoice LocalPlanner::choose(const hal::Pose2D& pose, const ObstacleRaster& raster,
                                const NavigationField& field) const {
  const PlannerParams& p = params_;
  const double start_edge = raster.clearanceAt(pose.x_m, pose.y_m) - p.body_radius_m;
  // Inside the margin already: arcs may lose a little more, down to least_m,
  // so that the robot can leave a pocket instead of freezing in it.
  const bool in_pocket = start_edge < p.safety_m;
  const double floor_m =
      in_pocket ? std::max(p.least_m, start_edge - p.pocket_allowance_m) : p.safety_m;
  const double cost_now = field.costAt(pose.x_m, pose.y_m);
  const double reach = p.max_speed_mps * p.horizon_s;

  std::vector<double> speeds;
  for (int iv = 1; iv <= p.speeds; ++iv)
    speeds.push_back(p.max_speed_mps * iv / p.speeds);
  if (p.reverse_mps > 0) speeds.push_back(-p.reverse_mps);

  PlanChoice best;
  best.score = -std::numeric_limits<double>::infinity();
  for (const double v : speeds) {
    for (int iw = 0; iw < p.turns; ++iw) {
      const double w =
          p.turns == 1 ? 0.0 : -p.max_turn_radps + 2.0 * p.max_turn_radps * iw / (p.turns - 1);
      double min_edge = std::numeric_limits<double>::infinity();
      bool refused = false;
      double committed_edge = start_edge;  // at the end of the committed part
      hal::Pose2D end = pose;              // the last safe point of the arc
      for (double t = p.sample_s; t <= p.horizon_s + 1e-9; t += p.sample_s) {
        const hal::Pose2D at = alongArc(pose, v, w, t);
        const double edge = raster.clearanceAt(at.x_m, at.y_m) - p.body_radius_m;
        if (edge < floor_m) {
          // On the committed part: refused. Beyond it the arc is cut short
          // there: what lies past the obstacle is not progress.
          refused = t <= p.commit_s + 1e-9;
          break;
        }
        if (t <= p.commit_s + 1e-9) committed_edge = edge;
        min_edge = std::min(min_edge, edge);
        end = at;
      }
      // In a pocket, an arc may dip but must leave it no closer than it
      // began: otherwise cycle after cycle would ratchet the body in.
      if (in_pocket && committed_edge < start_edge) refused = true;
      if (refused) continue;
      const double progress =
          std::clamp((cost_now - field.costAt(end.x_m, end.y_m)) / reach, -1.0, 1.0);
      // An arc that makes no headway down the field is worse than turning
      // on the spot toward the way down.
      if (progress <= p.min_progress) continue;
      const double clearance = std::clamp(min_edge, 0.0, p.clearance_cap_m) / p.clearance_cap_m;
      const double score = p.w_progress * progress + p.w_clearance * clearance +
                           p.w_speed * std::abs(v) / p.max_speed_mps;
      if (score > best.score) {
        best.score = score;
        best.command = {v, 0.0, w};
        best.admissible = true;
        best.min_clearance_m = min_edge;
        best.progress = progress;
      }
    }
  }
  if (best.admissible) return best;

  // Turn on the spot toward the field's steepest way down.
  double best_angle = pose.theta_rad;
  double lowest = std::numeric_limits<double>::infinity();
  constexpr int kDirections = 24;
  const double probe_m = 0.3;
  for (int k = 0; k < kDirections; ++k) {
    const double a = 2.0 * std::numbers::pi * k / kDirections;
    const double c =
        field.costAt(pose.x_m + probe_m * std::cos(a), pose.y_m + probe_m * std::sin(a));
    if (c < lowest) {
      lowest = c;
      best_angle = a;
    }
  }
  const double error = hal::wrapAngle(best_angle - pose.theta_rad);
  PlanChoice turn;
  turn.command = {0.0, 0.0, std::clamp(2.0 * error, -p.max_turn_radps, p.max_turn_radps)};
  if (std::abs(turn.command.omega_radps) < 0.3) turn.command.omega_radps = error >= 0 ? 0.3 : -0.3;
  turn.admissible = false;
  turn.min_clearance_m = start_edge;
  turn.score = 0.0;
  return turn;
}

}  // namespace autochroma::freespace::drive
