#include "freespace/drive/route_follower.hpp"

#include <cmath>
#include <utility>

namespace autochroma::freespace::drive {

RouteFollower::RouteFollower(std::vector<hal::Pose2D> waypoints, const RouteParams& params)
    : waypoints_(std::move(waypoints)),
      outcomes_(waypoints_.size(), Outcome::kPending),
      params_(params) {}

void RouteFollower::startLeg(const hal::Pose2D& from, double now_s) {
  if (done()) return;
  const double d = std::hypot(goal().x_m - from.x_m, goal().y_m - from.y_m);
  deadline_s_ = now_s + params_.budget_factor * d / params_.cruise_mps + params_.budget_extra_s;
  nearest_m_ = d;
  nearer_at_s_ = now_s;
}

void RouteFollower::update(const hal::Pose2D& pose, double now_s, const Fits& fits) {
  if (!started_) {
    started_ = true;
    startLeg(pose, now_s);
  }
  while (!done()) {
    const double d = std::hypot(goal().x_m - pose.x_m, goal().y_m - pose.y_m);
    if (d < nearest_m_ - params_.progress_m) {
      nearest_m_ = d;
      nearer_at_s_ = now_s;
    }
    // As near as the map allows: near, the body does not fit there, and the
    // robot has come no nearer for a while.
    const bool blocked_near = d < params_.blocked_tolerance_m &&
                              now_s - nearer_at_s_ >= params_.stalled_s && fits &&
                              !fits(goal().x_m, goal().y_m);
    if (d < params_.tolerance_m || blocked_near) {
      ++reached_;
      if (d >= params_.tolerance_m) ++reached_blocked_;
      outcomes_[next_] = Outcome::kReached;
    } else if (now_s > deadline_s_) {
      ++given_up_;
      outcomes_[next_] = Outcome::kGivenUp;
    } else {
      return;
    }
    ++next_;
    startLeg(pose, now_s);
  }
}

}  // namespace autochroma::freespace::drive
