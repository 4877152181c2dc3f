#include "sim/wheeled_robot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace autochroma::sim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMaxStep_s = 0.02;
// Solids lower than this are driven over (a PLANE is not a solid at all).
constexpr float kGroundClearance_m = 0.02F;

// The body's motion for one step: an arc of length ds turning by dth, as a
// displacement in the frame at the step's start.
hal::Odometry arc(double ds, double dth) {
  if (std::abs(dth) < 1e-9) return {ds, 0.0, dth};
  const double r = ds / dth;
  return {r * std::sin(dth), r * (1.0 - std::cos(dth)), dth};
}

// Distance from (x, y) to a solid's footprint; negative inside (boxes: 0).
double footprintDistance(const Solid& s, double x, double y) {
  const double dx = x - s.center[0];
  const double dy = y - s.center[1];
  if (s.shape != Shape::kBox) return std::hypot(dx, dy) - s.half[0];
  const double lx = s.cos_yaw * dx + s.sin_yaw * dy;
  const double ly = -s.sin_yaw * dx + s.cos_yaw * dy;
  const double qx = std::abs(lx) - s.half[0];
  const double qy = std::abs(ly) - s.half[1];
  if (qx <= 0 && qy <= 0) return std::max(qx, qy);
  return std::hypot(std::max(qx, 0.0), std::max(qy, 0.0));
}

// The nearest point of a solid's footprint to (x, y): (x, y) itself inside.
void nearestFootprintPoint(const Solid& s, double x, double y, double& px, double& py) {
  const double dx = x - s.center[0];
  const double dy = y - s.center[1];
  if (s.shape != Shape::kBox) {
    const double d = std::max(std::hypot(dx, dy), 1e-9);
    const double r = std::min(d, static_cast<double>(s.half[0]));
    px = s.center[0] + dx / d * r;
    py = s.center[1] + dy / d * r;
    return;
  }
  const double lx = std::clamp(s.cos_yaw * dx + s.sin_yaw * dy, -static_cast<double>(s.half[0]),
                               static_cast<double>(s.half[0]));
  const double ly = std::clamp(-s.sin_yaw * dx + s.cos_yaw * dy, -static_cast<double>(s.half[1]),
                               static_cast<double>(s.half[1]));
  px = s.center[0] + s.cos_yaw * lx - s.sin_yaw * ly;
  py = s.center[1] + s.sin_yaw * lx + s.cos_yaw * ly;
}

}  // namespace

WheeledParams wheeledParams(const world::World& world) {
  WheeledParams p;
  const world::WheeledRobot& w = world.wheeled();
  const world::WheeledMotion& m = w.motion();
  if (m.max_speed_mps() > 0) p.max_speed_mps = m.max_speed_mps();
  if (m.max_turn_degps() > 0) p.max_turn_radps = m.max_turn_degps() * kDegToRad;
  p.odometry_noise = std::max(0.0, m.odometry_noise());
  p.slippage = std::clamp(m.slippage(), 0.0, 1.0);
  if (w.body_radius_m() > 0) p.body_radius_m = w.body_radius_m();
  if (w.body_height_m() > 0) p.body_height_m = w.body_height_m();
  return p;
}

WheeledRobot::WheeledRobot(const Scene& scene, const WheeledParams& params,
                           const hal::Pose2D& start, uint64_t seed)
    : room_x_min_(scene.room_x_min),
      room_x_max_(scene.room_x_max),
      room_y_min_(scene.room_y_min),
      room_y_max_(scene.room_y_max),
      params_(params),
      rng_(seed),
      pose_(start) {
  for (const Solid& s : scene.solids) {
    if (s.aabb_min[2] < static_cast<float>(params_.body_height_m) &&
        s.aabb_max[2] > kGroundClearance_m) {
      obstacles_.push_back(s);
    }
  }
}

hal::Odometry WheeledRobot::readOdometry() {
  const hal::Odometry out{odometry_.x_m, odometry_.y_m, odometry_.theta_rad};
  odometry_ = {};
  return out;
}

void WheeledRobot::nearestObstaclePoint(double x_m, double y_m, double& px_m, double& py_m) const {
  // The room's walls first, then any solid nearer.
  const double walls[4] = {x_m - room_x_min_, room_x_max_ - x_m, y_m - room_y_min_,
                           room_y_max_ - y_m};
  const int k = static_cast<int>(std::min_element(walls, walls + 4) - walls);
  double best = walls[k];
  px_m = k == 0 ? room_x_min_ : k == 1 ? room_x_max_ : x_m;
  py_m = k == 2 ? room_y_min_ : k == 3 ? room_y_max_ : y_m;
  for (const Solid& s : obstacles_) {
    double qx = 0, qy = 0;
    nearestFootprintPoint(s, x_m, y_m, qx, qy);
    const double d = std::hypot(qx - x_m, qy - y_m);
    if (d < best) {
      best = d;
      px_m = qx;
      py_m = qy;
    }
  }
}

double WheeledRobot::clearance(double x_m, double y_m) const {
  double d = std::min({x_m - room_x_min_, room_x_max_ - x_m, y_m - room_y_min_, room_y_max_ - y_m});
  for (const Solid& s : obstacles_)
    d = std::min(d, footprintDistance(s, x_m, y_m));
  return d - params_.body_radius_m;
}

void WheeledRobot::advance(double dt_s) {
  if (!(dt_s > 0)) return;
  if (fault_) {
    status_ = hal::JointStatus::kFault;
    return;
  }
  const double v = std::clamp(command_.vx_mps, -params_.max_speed_mps, params_.max_speed_mps);
  const double w =
      std::clamp(command_.omega_radps, -params_.max_turn_radps, params_.max_turn_radps);
  if (v == 0 && w == 0) {
    stalled_ = false;
    in_contact_ = false;
    status_ = hal::JointStatus::kOk;
    return;
  }
  const int n = std::max(1, static_cast<int>(std::ceil(dt_s / kMaxStep_s - 1e-9)));
  stalled_ = false;
  for (int i = 0; i < n; ++i)
    step(dt_s / n, v, w);
  status_ = stalled_ ? hal::JointStatus::kStalled : hal::JointStatus::kMoving;
  if (stalled_ && !in_contact_) {
    ++contacts_;
    double px = 0, py = 0;
    nearestObstaclePoint(pose_.x_m, pose_.y_m, px, py);
    contact_bearing_rad_ =
        hal::wrapAngle(std::atan2(py - pose_.y_m, px - pose_.x_m) - pose_.theta_rad);
  }
  in_contact_ = stalled_;
}

void WheeledRobot::step(double dt_s, double v, double w) {
  const double b = params_.track_m;
  // What the motors turn each wheel by.
  const double left = (v - w * b / 2) * dt_s;
  const double right = (v + w * b / 2) * dt_s;

  // What the encoders count of it.
  const double sigma = params_.odometry_noise;
  const double enc_left = left + rng_.normal(0.0, sigma * std::sqrt(std::abs(left)));
  const double enc_right = right + rng_.normal(0.0, sigma * std::sqrt(std::abs(right)));
  const hal::Odometry counted = arc((enc_left + enc_right) / 2, (enc_right - enc_left) / b);
  odometry_ = hal::compose(odometry_, counted);

  // What the floor lets the body do: each wheel loses its own share.
  const auto slip = [&] {
    if (params_.slippage <= 0) return 0.0;
    return std::clamp(params_.slippage * (1.0 + 0.5 * rng_.normal()), 0.0, 1.0);
  };
  const double true_left = left * (1.0 - slip());
  const double true_right = right * (1.0 - slip());
  const hal::Odometry moved = arc((true_left + true_right) / 2, (true_right - true_left) / b);
  const hal::Pose2D next = hal::compose(pose_, moved);
  const double now = clearance(pose_.x_m, pose_.y_m);
  const double then = clearance(next.x_m, next.y_m);
  // Into something: the body stays, turning on the spot. A body already
  // overlapping may still move out.
  if (then < 0 && then < now) {
    stalled_ = true;
    pose_.theta_rad = next.theta_rad;
  } else {
    pose_ = next;
  }
}

void WheeledRobot::teleport(const hal::Pose2D& pose) {
  pose_ = pose;
  odometry_ = {};
  stalled_ = false;
  in_contact_ = false;
}

void SimBumper::latch() {
  if (robot_.contacts() != read_contacts_ || robot_.inContact()) {
    latched_ = true;
    bearing_rad_ = robot_.contactBearing();
  }
}

hal::BumpReading SimBumper::read() {
  latch();
  hal::BumpReading r;
  r.pressed = latched_;
  r.bearing_rad = latched_ ? bearing_rad_ : 0.0;
  r.presses = robot_.contacts();
  read_contacts_ = robot_.contacts();
  latched_ = false;
  return r;
}

RouteOperator::RouteOperator(std::vector<hal::Pose2D> waypoints, double speed_mps,
                             double turn_radps, double tolerance_m)
    : waypoints_(std::move(waypoints)),
      speed_mps_(speed_mps),
      turn_radps_(turn_radps),
      tolerance_m_(tolerance_m) {}

hal::WalkCommand RouteOperator::command(const hal::Pose2D& pose) {
  while (next_ < waypoints_.size()) {
    const hal::Pose2D& goal = waypoints_[next_];
    const double dx = goal.x_m - pose.x_m;
    const double dy = goal.y_m - pose.y_m;
    const double d = std::hypot(dx, dy);
    if (d < tolerance_m_) {
      ++next_;
      continue;
    }
    const double error = hal::wrapAngle(std::atan2(dy, dx) - pose.theta_rad);
    // Turn on the spot when far off the bearing; otherwise drive and steer,
    // slowing as the error grows and near the waypoint.
    const double omega = std::clamp(2.0 * error, -turn_radps_, turn_radps_);
    constexpr double kTurnOnSpot_rad = 0.5;
    if (std::abs(error) > kTurnOnSpot_rad) return {0.0, 0.0, omega};
    const double speed = speed_mps_ * std::cos(error) * std::min(1.0, 0.5 + d);
    return {speed, 0.0, omega};
  }
  return {};
}

RouteOperator routeOperator(const world::World& world, const WheeledParams& params) {
  std::vector<hal::Pose2D> waypoints;
  for (const world::Pose2& p : world.wheeled().route())
    waypoints.push_back({p.x_m(), p.y_m(), p.theta_deg() * kDegToRad});
  const double speed =
      world.wheeled().route_speed_mps() > 0 ? world.wheeled().route_speed_mps() : 0.35;
  return RouteOperator(std::move(waypoints), std::min(speed, params.max_speed_mps),
                       params.max_turn_radps);
}

}  // namespace autochroma::sim
