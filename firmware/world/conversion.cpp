#include "world/conversion.hpp"

#include <algorithm>
#include <string>

#include "world/geometry.hpp"

namespace autochroma::planning {
namespace {

using detail::kDegToRad;
constexpr double kDefaultHorizon_m = 0.6;
// A box at least this many times as wide as it is deep is a face (a wall),
// seen foreshortened from the side; a chunkier one looks alike from all sides.
constexpr double kFaceAspect = 3.0;
constexpr double kElongatedAspect = 1.5;

}  // namespace

WorldModel toWorldModel(const world::World& w) {
  WorldModel model;
  model.colors.assign(w.colors().begin(), w.colors().end());
  model.bounds = {w.field().x_min_m(), w.field().x_max_m(), w.field().y_min_m(),
                  w.field().y_max_m()};
  const auto index = [&](const std::string& color) {
    for (size_t i = 0; i < model.colors.size(); ++i) {
      if (model.colors[i] == color) return static_cast<ColorIndex>(i);
    }
    return ColorIndex{-1};
  };
  for (const world::Object& o : w.objects()) {
    if (o.not_a_candidate() && o.geometry() != world::PLANE) continue;
    CandidateRegion r;
    r.object = o.label();
    r.color = index(o.color());
    r.x_m = o.position().x_m();
    r.y_m = o.position().y_m();
    r.z_m = o.position().z_m();
    r.width_m = o.width_m();
    r.height_m = o.height_m();
    r.on_floor = o.geometry() == world::PLANE;
    r.depth_m = o.geometry() == world::BOX ? o.depth_m() : r.on_floor ? 0.0 : o.width_m();
    r.yaw_rad = o.yaw_deg() * kDegToRad;
    r.face = o.geometry() == world::BOX && o.width_m() >= kFaceAspect * o.depth_m();
    r.elongated_box =
        o.geometry() == world::BOX && !r.face &&
        std::max(o.width_m(), o.depth_m()) >= kElongatedAspect * std::min(o.width_m(), o.depth_m());
    for (const std::string& need : o.needs())
      r.needs.push_back(index(need));
    (o.not_a_candidate() ? model.markings : model.regions).push_back(std::move(r));
  }
  model.patrol = testPoints(w);
  return model;
}

std::vector<hal::Pose2D> testPoints(const world::World& w) {
  std::vector<hal::Pose2D> points;
  for (const world::Pose2& p : w.test_points())
    points.push_back({p.x_m(), p.y_m(), p.theta_deg() * kDegToRad});
  if (!points.empty()) return points;
  const world::Field& f = w.field();
  const double width = f.x_max_m() - f.x_min_m();
  const double height = f.y_max_m() - f.y_min_m();
  const double fx[5] = {0.5, 0.25, 0.75, 0.25, 0.75};
  const double fy[5] = {0.5, 0.25, 0.25, 0.75, 0.75};
  for (int i = 0; i < 5; ++i) {
    points.push_back(
        {f.x_min_m() + fx[i] * width, f.y_min_m() + fy[i] * height, i * 90.0 * kDegToRad});
  }
  return points;
}

hal::Pose2D startPose(const world::World& w) {
  return {w.start().x_m(), w.start().y_m(), w.start().theta_deg() * kDegToRad};
}

hal::CameraIntrinsics cameraIntrinsics(const world::World& w) {
  hal::CameraIntrinsics c;  // ERS-7 defaults
  const world::Camera& f = w.camera();
  if (f.width_px() > 0) c.width_px = f.width_px();
  if (f.height_px() > 0) c.height_px = f.height_px();
  if (f.fov_horizontal_deg() > 0) c.fov_horizontal_rad = f.fov_horizontal_deg() * kDegToRad;
  if (f.fov_vertical_deg() > 0) c.fov_vertical_rad = f.fov_vertical_deg() * kDegToRad;
  if (f.frame_rate_hz() > 0) c.frame_rate_hz = f.frame_rate_hz();
  c.distortion_k1 = f.has_distortion_k1() ? f.distortion_k1() : hal::kErs7DistortionK1;
  c.distortion_k2 = f.has_distortion_k2() ? f.distortion_k2() : hal::kErs7DistortionK2;
  return c;
}

double cameraHeight(const world::World& w) {
  return w.camera().height_m() > 0 ? w.camera().height_m() : 0.18;
}

double horizonHeight(const world::World& w) {
  return w.horizon_m() > 0 ? w.horizon_m() : kDefaultHorizon_m;
}

hal::OmniIntrinsics omniIntrinsics(const world::World& w) {
  hal::OmniIntrinsics c;
  const world::OmniRig& f = w.wheeled().omni();
  if (f.width_px() > 0) c.width_px = f.width_px();
  if (f.height_px() > 0) c.height_px = f.height_px();
  c.center_x_px = f.center_x_px() > 0 ? f.center_x_px() : c.width_px / 2.0;
  c.center_y_px = f.center_y_px() > 0 ? f.center_y_px() : c.height_px / 2.0;
  if (f.horizon_radius_px() > 0) c.horizon_radius_px = f.horizon_radius_px();
  if (f.rim_radius_px() > 0) c.rim_radius_px = f.rim_radius_px();
  if (f.body_mask_radius_px() > 0) c.body_mask_radius_px = f.body_mask_radius_px();
  if (f.viewpoint_height_m() > 0) c.viewpoint_height_m = f.viewpoint_height_m();
  if (f.frame_rate_hz() > 0) c.frame_rate_hz = f.frame_rate_hz();
  return c;
}

hal::Pose2D laserMount(const world::World& w) {
  return {w.wheeled().laser().mount_x_m(), 0.0, 0.0};
}

}  // namespace autochroma::planning
