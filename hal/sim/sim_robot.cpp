#include "sim/sim_robot.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace autochroma::sim {

SimRobotParams simRobotParams(const world::World& world) {
  SimRobotParams p;
  const world::Sim& sim = world.sim();
  p.slippage = std::clamp(sim.slippage(), 0.0, 1.0);
  p.odometry_noise = std::max(0.0, sim.odometry_noise());
  p.head_jitter_rad = std::max(0.0, sim.head_jitter_deg()) * std::numbers::pi / 180.0;
  return p;
}

SimRobot::SimRobot(const Scene& scene, const SimRobotParams& params, const hal::Pose2D& start,
                   double lens_height_m, uint64_t seed)
    : scene_(scene), params_(params), lens_height_m_(lens_height_m), rng_(seed), pose_(start) {}

hal::Odometry SimRobot::readOdometry() {
  const hal::Odometry out = odometry_;
  odometry_ = {};
  return out;
}

SimRobot::Contact SimRobot::contact(double x, double y) const {
  const double r = params_.body_radius_m;
  Contact deepest;
  const auto consider = [&](double depth, double nx, double ny) {
    if (depth > deepest.depth) deepest = {depth, nx, ny};
  };
  // The room's walls, each a plane.
  consider(scene_.room_x_min + r - x, 1, 0);
  consider(x - (scene_.room_x_max - r), -1, 0);
  consider(scene_.room_y_min + r - y, 0, 1);
  consider(y - (scene_.room_y_max - r), 0, -1);
  // Solids the body cannot pass: anything reaching below the body's top.
  for (const Solid& s : scene_.solids) {
    if (s.aabb_min[2] > 0.25F) continue;
    // A ball is pushed aside, not walked into: the sim does not move it, so
    // the robot passes through it.
    if (s.aabb_max[2] < 0.1F) continue;
    // The disc against the box's footprint: the nearest point of the
    // footprint, and how far inside the radius it is. A corner pushes the
    // body away along the diagonal, so a grazed corner turns it aside.
    const double cx =
        std::clamp(x, static_cast<double>(s.aabb_min[0]), static_cast<double>(s.aabb_max[0]));
    const double cy =
        std::clamp(y, static_cast<double>(s.aabb_min[1]), static_cast<double>(s.aabb_max[1]));
    const double d = std::hypot(x - cx, y - cy);
    if (d > 0.0) {
      consider(r - d, (x - cx) / d, (y - cy) / d);
      continue;
    }
    // The centre inside the footprint: out through the nearest face.
    const double to_x0 = x - s.aabb_min[0];
    const double to_x1 = s.aabb_max[0] - x;
    const double to_y0 = y - s.aabb_min[1];
    const double to_y1 = s.aabb_max[1] - y;
    const double nearest = std::min({to_x0, to_x1, to_y0, to_y1});
    if (nearest == to_x0)
      consider(r + to_x0, -1, 0);
    else if (nearest == to_x1)
      consider(r + to_x1, 1, 0);
    else if (nearest == to_y0)
      consider(r + to_y0, 0, -1);
    else
      consider(r + to_y1, 0, 1);
  }
  return deepest;
}

void SimRobot::advance(double dt_s) {
  // The head moves toward its target at the joints' rate.
  const double step = params_.head_rate_radps * dt_s;
  head_.pan_rad += std::clamp(head_target_.pan_rad - head_.pan_rad, -step, step);
  head_.tilt_rad += std::clamp(head_target_.tilt_rad - head_.tilt_rad, -step, step);

  if (status_ == hal::JointStatus::kFault) return;
  const double vx = std::clamp(command_.vx_mps, -params_.max_speed_mps, params_.max_speed_mps);
  const double vy = std::clamp(command_.vy_mps, -params_.max_speed_mps, params_.max_speed_mps);
  const double w =
      std::clamp(command_.omega_radps, -params_.max_turn_radps, params_.max_turn_radps);
  const bool walking = vx != 0 || vy != 0 || w != 0;
  if (!walking) {
    jerk_pan_ = jerk_tilt_ = 0.0;
    return;
  }
  // What the legs believe they did, and what the odometry reports of it.
  const double dx = vx * dt_s;
  const double dy = vy * dt_s;
  const double dth = w * dt_s;
  const double moved = std::hypot(dx, dy) + 0.1 * std::abs(dth);
  const double sigma = params_.odometry_noise * moved;
  odometry_.dx_m += dx + rng_.normal(0.0, sigma);
  odometry_.dy_m += dy + rng_.normal(0.0, sigma);
  odometry_.dtheta_rad += dth + rng_.normal(0.0, sigma);

  // What the body did: a random share lost to slippage, and a heading drift.
  const double slip = std::clamp(params_.slippage * (1.0 + 0.5 * rng_.normal()), 0.0, 1.0);
  const double keep = 1.0 - slip;
  const hal::Pose2D next = hal::compose(
      pose_, {dx * keep, dy * keep,
              dth * keep + rng_.normal(0.0, params_.slippage * 0.2 * std::hypot(dx, dy))});
  // A step into a solid is refused; one out of it is not, so a body that
  // starts against a wall can back away from it. A refused step slides along
  // the surface it met instead (the part of the step along the contact's
  // normal is dropped): legs that graze a corner are pushed around it, as a
  // real robot's are, rather than walking on the spot for as long as they push.
  const double here = contact(pose_.x_m, pose_.y_m).depth;
  const Contact met = contact(next.x_m, next.y_m);
  stalled_ = met.depth > 0.0 && met.depth >= here;
  if (!stalled_) {
    pose_ = next;
  } else {
    const double step_x = next.x_m - pose_.x_m;
    const double step_y = next.y_m - pose_.y_m;
    const double along_normal = step_x * met.nx + step_y * met.ny;
    double slide_x = pose_.x_m + step_x - along_normal * met.nx;
    double slide_y = pose_.y_m + step_y - along_normal * met.ny;
    // Around a corner the tangent leaves the body a hair inside the curve:
    // it is pushed back out, to no deeper than it was.
    const Contact after = contact(slide_x, slide_y);
    const double deeper = std::max(0.0, after.depth - here);
    slide_x += deeper * after.nx;
    slide_y += deeper * after.ny;
    if (contact(slide_x, slide_y).depth <= std::max(here, 1e-9)) {
      pose_.x_m = slide_x;
      pose_.y_m = slide_y;
    }
    pose_.theta_rad = next.theta_rad;  // it can still turn on the spot
  }
  gait_phase_ =
      std::fmod(gait_phase_ + 2 * std::numbers::pi * params_.gait_hz * dt_s, 2 * std::numbers::pi);
  jerk_pan_ = rng_.normal(0.0, params_.head_jitter_rad);
  jerk_tilt_ = rng_.normal(0.0, params_.head_jitter_rad);
}

void SimRobot::teleport(const hal::Pose2D& pose) {
  pose_ = pose;
  odometry_ = {};
}

ViewPose SimRobot::lens() const {
  const bool walking = command_.vx_mps != 0 || command_.vy_mps != 0 || command_.omega_radps != 0;
  const double bob = walking ? params_.bob_rad * std::sin(gait_phase_) : 0.0;
  return {pose_.x_m, pose_.y_m, lens_height_m_ + (walking ? 0.005 * std::sin(2 * gait_phase_) : 0),
          pose_.theta_rad + head_.pan_rad + jerk_pan_, head_.tilt_rad + bob + jerk_tilt_};
}

SimCamera::SimCamera(Renderer& renderer, const SimRobot& robot, const hal::Clock& clock,
                     uint64_t seed, const LightingSchedule* schedule)
    : renderer_(renderer), robot_(robot), clock_(clock), noise_(seed), schedule_(schedule) {}

std::optional<hal::Frame> SimCamera::grab(hal::CameraStatus* status) {
  if (failure_ != hal::CameraStatus::kOk) {
    if (status != nullptr) *status = failure_;
    return std::nullopt;
  }
  // The head's motion since the last frame, over the exposure, streaks this one.
  const ViewPose lens = robot_.lens();
  const int64_t now_us = clock_.nowUs();
  const MotionStreak streak =
      has_last_
          ? renderer_.streakBetween(last_lens_, lens, static_cast<double>(now_us - last_us_) * 1e-6)
          : MotionStreak{};
  if (schedule_ != nullptr && !schedule_->empty()) {
    renderer_.setLighting(schedule_->at(static_cast<double>(now_us) * 1e-6));
  }
  renderer_.render(lens, noise_, view_, streak);
  last_lens_ = lens;
  last_us_ = now_us;
  has_last_ = true;
  view_.frame.timestamp_us = now_us;
  view_.frame.sequence = sequence_++;
  if (status != nullptr) *status = hal::CameraStatus::kOk;
  return view_.frame;
}

}  // namespace autochroma::sim
