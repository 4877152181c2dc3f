// A route as the robot holds it: waypoints in its own dead-reckoning frame,
// taken in order. A waypoint is reached when the robot's pose (odometry) comes
// within the tolerance, or, when the robot's own map says the body does not
// fit at the waypoint (drift has put it against a wall) and the robot has
// stopped getting nearer, within a wider tolerance: as near as the map allows. One not reached
// within its time budget (the straight line's time at cruising speed, times a factor, plus a
// constant) is given up and the next one taken. Nothing here knows the true
// pose.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include "hal/pose.hpp"

namespace autochroma::freespace::drive {

struct RouteParams {
  double tolerance_m = 0.3;
  double blocked_tolerance_m = 0.6;  // for a waypoint where the body does not fit...
  double stalled_s = 3.0;            // ...once the robot has come no nearer for this long
  double progress_m = 0.02;          // (by this much)
  double cruise_mps = 0.35;
  double budget_factor = 4.0;
  double budget_extra_s = 25.0;
};

class RouteFollower {
 public:
  RouteFollower(std::vector<hal::Pose2D> waypoints, const RouteParams& params = {});

  // Whether the body fits at a point, by the robot's map.
  using Fits = std::function<bool(double x_m, double y_m)>;
  // Advances past every waypoint reached or timed out at `pose`, `now_s`.
  void update(const hal::Pose2D& pose, double now_s, const Fits& fits = nullptr);
  bool done() const { return next_ >= waypoints_.size(); }
  const hal::Pose2D& goal() const { return waypoints_[next_]; }
  size_t next() const { return next_; }
  size_t size() const { return waypoints_.size(); }
  size_t reached() const { return reached_; }
  size_t givenUp() const { return given_up_; }
  size_t reachedBlocked() const { return reached_blocked_; }  // of reached(): as near as allowed
  enum class Outcome : uint8_t { kPending, kReached, kGivenUp };
  Outcome outcome(size_t i) const { return outcomes_[i]; }
  const std::vector<hal::Pose2D>& waypoints() const { return waypoints_; }

 private:
  void startLeg(const hal::Pose2D& from, double now_s);

  std::vector<hal::Pose2D> waypoints_;
  std::vector<Outcome> outcomes_;
  RouteParams params_;
  size_t next_ = 0;
  size_t reached_ = 0;
  size_t given_up_ = 0;
  size_t reached_blocked_ = 0;
  bool started_ = false;
  double deadline_s_ = 0.0;
  double nearest_m_ = 0.0;    // to the goal, this leg
  double nearer_at_s_ = 0.0;  // when it last came nearer
};

}  // namespace autochroma::freespace::drive
