#include "world/wheeled_checks.hpp"

#include <cmath>
#include <string>

#include "world/conversion.hpp"
#include "world/geometry.hpp"
#include "world/world_checks.hpp"

namespace autochroma::planning::detail {
namespace {

// The wheeled robot's defaults (proto/world.proto, WheeledRobot).
constexpr double kDefaultBodyRadius_m = 0.25;
constexpr double kDefaultBodyHeight_m = 0.25;

void checkOmniRig(const world::World& w, double body_radius, double body_height, Check& check) {
  const world::OmniRig& o = w.wheeled().omni();
  const std::string f = "wheeled.omni.";
  check.inRange(f + "width_px", o.width_px(), 0, 4096);
  check.inRange(f + "height_px", o.height_px(), 0, 4096);
  if (check.failed()) return;
  const hal::OmniIntrinsics in = omniIntrinsics(w);
  check.inRange(f + "center_x_px", o.center_x_px(), 0, in.width_px);
  check.inRange(f + "center_y_px", o.center_y_px(), 0, in.height_px);
  check.atLeast(f + "horizon_radius_px", o.horizon_radius_px(), 0);
  check.atLeast(f + "rim_radius_px", o.rim_radius_px(), 0);
  check.atLeast(f + "body_mask_radius_px", o.body_mask_radius_px(), 0);
  check.inRange(f + "viewpoint_height_m", o.viewpoint_height_m(), 0, roomHeight(w));
  check.inRange(f + "frame_rate_hz", o.frame_rate_hz(), 0, 1000);
  if (check.failed()) return;
  if (!(in.body_mask_radius_px < in.rim_radius_px)) {
    return check.fail(f + "body_mask_radius_px: must be less than rim_radius_px (" +
                      fmt(in.rim_radius_px) + ")");
  }
  if (!(body_height < in.viewpoint_height_m)) {
    return check.fail("wheeled.body_height_m: " + fmt(body_height) +
                      " m must be below the camera's viewpoint (wheeled.omni.viewpoint_height_m, " +
                      fmt(in.viewpoint_height_m) + " m)");
  }
  // The robot's top must lie inside the mask, or free-space learning would
  // take the robot for floor (seed 001: "the top of the robot is always visible").
  const double theta = std::atan2(body_radius, in.viewpoint_height_m - body_height);
  const double edge_px = in.horizon_radius_px * std::tan(theta / 2);
  if (in.body_mask_radius_px < edge_px) {
    check.fail(f + "body_mask_radius_px: " + fmt(in.body_mask_radius_px) +
               " px does not cover the robot's top, which reaches " + fmt(std::ceil(edge_px)) +
               " px");
  }
}

}  // namespace

void checkWheeled(const world::World& w, Check& check) {
  if (!w.has_wheeled() || check.failed()) return;
  const world::WheeledRobot& r = w.wheeled();
  check.inRange("wheeled.body_radius_m", r.body_radius_m(), 0, 2);
  check.inRange("wheeled.body_height_m", r.body_height_m(), 0, 2);
  check.atLeast("wheeled.route_speed_mps", r.route_speed_mps(), 0);
  if (check.failed()) return;
  const double radius = r.body_radius_m() > 0 ? r.body_radius_m() : kDefaultBodyRadius_m;
  const double height = r.body_height_m() > 0 ? r.body_height_m() : kDefaultBodyHeight_m;
  checkOmniRig(w, radius, height, check);

  const world::Laser& l = r.laser();
  check.inRange("wheeled.laser.mount_x_m", l.mount_x_m(), -radius, radius);
  check.inRange("wheeled.laser.mount_height_m", l.mount_height_m(), 0, roomHeight(w));
  check.inRange("wheeled.laser.fov_deg", l.fov_deg(), 0, 360);
  check.inRange("wheeled.laser.step_deg", l.step_deg(), 0, 10);
  check.atLeast("wheeled.laser.max_range_m", l.max_range_m(), 0);
  check.atLeast("wheeled.laser.range_sigma_m", l.range_sigma_m(), 0);
  check.inRange("wheeled.laser.scan_rate_hz", l.scan_rate_hz(), 0, 1000);
  if (!check.failed() && l.step_deg() > 0 && l.step_deg() > (l.fov_deg() > 0 ? l.fov_deg() : 180)) {
    check.fail("wheeled.laser.step_deg: must not exceed fov_deg");
  }
  const world::WheeledMotion& m = r.motion();
  check.atLeast("wheeled.motion.max_speed_mps", m.max_speed_mps(), 0);
  check.atLeast("wheeled.motion.max_turn_degps", m.max_turn_degps(), 0);
  check.atLeast("wheeled.motion.odometry_noise", m.odometry_noise(), 0);
  check.inRange("wheeled.motion.slippage", m.slippage(), 0, 1);
  if (check.failed()) return;

  // The operator drives straight from the start through every waypoint: each
  // leg must leave room for the body.
  double x = w.start().x_m();
  double y = w.start().y_m();
  std::string from = "start";
  for (int i = 0; i < r.route_size() && !check.failed(); ++i) {
    const world::Pose2& p = r.route(i);
    const std::string field = at("wheeled.route", i);
    checkPose(w, field, p, check);
    if (check.failed()) return;
    const int hit = obstacleNear(w, x, y, p.x_m(), p.y_m(), radius, height);
    if (hit >= 0) {
      return check.fail(field + ": the way from " + from + " passes within " + fmt(radius) +
                        " m (wheeled.body_radius_m) of " + objectName(hit, w.objects(hit)));
    }
    x = p.x_m();
    y = p.y_m();
    from = field;
  }
}

}  // namespace autochroma::planning::detail
