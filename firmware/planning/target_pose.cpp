#include "planning/target_pose.hpp"

#include <algorithm>
#include <cmath>

#include "planning/occlusion.hpp"
#include "planning/pinhole.hpp"

namespace autochroma::planning {

double viewingDistance(const CandidateRegion& region, const hal::CameraIntrinsics& camera,
                       const ViewParams& params) {
  // An object of width w at distance d spans 2 atan(w / 2d); it fits `fill` of
  // the FOV when d >= w / (2 tan(fill * fov / 2)). A wall is one colour from
  // end to end, so part of it is as good as all: fitted whole, a 1.5 m border
  // segment 12 cm tall stood 2.4 m off and showed a strip 9 px high.
  const double d_width =
      region.face ? 0.0
                  : region.width_m / (2.0 * std::tan(params.fill * camera.fov_horizontal_rad / 2));
  const double top = region.z_m + region.height_m / 2 - params.camera_height_m;
  const double bottom = region.z_m - region.height_m / 2 - params.camera_height_m;
  // The learner keeps the head level, so the object's foot and top must each
  // lie within `fill` of the half vertical FOV of the optical axis: a ball
  // 30 cm away lies below the image, a beacon's top band 40 cm away above it.
  const double half_allowed = std::tan(params.fill * camera.fov_vertical_rad / 2);
  const double d_level = std::max({0.0, -bottom / half_allowed, top / half_allowed});
  // The vertical angle from the object's foot to its top, seen from the lens,
  // falls as the robot backs off; find where it drops to the allowed share.
  const auto span = [&](double d) { return std::atan2(top, d) - std::atan2(bottom, d); };
  const double allowed = params.fill * camera.fov_vertical_rad;
  // For an object wholly above or below the lens the angle first grows with
  // distance, peaking at sqrt(top * bottom); beyond that it only falls.
  double near = top * bottom > 0 ? std::sqrt(top * bottom) : 1e-3;
  double far = params.max_distance_m;
  if (span(far) <= allowed) {
    for (int i = 0; i < 60; ++i) {
      const double mid = 0.5 * (near + far);
      (span(mid) > allowed ? near : far) = mid;
    }
  }
  // Those distances are to the seen face; the robot walks to the centre's.
  const double to_centre = region.on_floor ? 0.0 : region.depth_m / 2;
  return std::clamp(std::max({d_width, far, d_level}) + to_centre, params.min_distance_m,
                    params.max_distance_m);
}

bool onFloorRegion(const CandidateRegion& region, const hal::Pose2D& robot) {
  const double dx = robot.x_m - region.x_m;
  const double dy = robot.y_m - region.y_m;
  const double c = std::cos(region.yaw_rad);
  const double s = std::sin(region.yaw_rad);
  // Well inside: a robot beside a line or a shadow is not standing on it.
  constexpr double kBody = 0.15;
  return std::abs(c * dx + s * dy) <= region.width_m / 2 - kBody &&
         std::abs(-s * dx + c * dy) <= region.height_m / 2 - kBody;
}

namespace {

// The pose `d` from the region's centre along `direction`, inside the field,
// facing the centre.
hal::Pose2D standOff(const CandidateRegion& region, double direction_rad, double d,
                     const FieldBounds& bounds) {
  hal::Pose2D target{region.x_m + std::cos(direction_rad) * d,
                     region.y_m + std::sin(direction_rad) * d, 0.0};
  target.x_m = std::clamp(target.x_m, bounds.x_min_m, bounds.x_max_m);
  target.y_m = std::clamp(target.y_m, bounds.y_min_m, bounds.y_max_m);
  target.theta_rad = std::atan2(region.y_m - target.y_m, region.x_m - target.x_m);
  return target;
}

}  // namespace

hal::Pose2D bestTargetPose(const CandidateRegion& region, const hal::Pose2D& robot,
                           const hal::CameraIntrinsics& camera, const FieldBounds& bounds,
                           const ViewParams& params, std::span<const CandidateRegion> objects) {
  // Standing on the floor to learn (the carpet), the robot needs only face
  // into it: walked back by the viewing distance the target lands outside
  // the field when the robot starts by its edge.
  if (region.on_floor && onFloorRegion(region, robot)) {
    const double dx = region.x_m - robot.x_m;
    const double dy = region.y_m - robot.y_m;
    const double heading = std::hypot(dx, dy) > 0.3 ? std::atan2(dy, dx) : robot.theta_rad;
    return {robot.x_m, robot.y_m, heading};
  }
  const double d = viewingDistance(region, camera, params);
  double dx = robot.x_m - region.x_m;
  double dy = robot.y_m - region.y_m;
  if (region.face) {
    // A wall is seen whole from in front of it, on the robot's side: from
    // along the line to the robot a border segment 2 m off lies edge-on.
    const double nx = std::cos(region.yaw_rad);
    const double ny = std::sin(region.yaw_rad);
    const double side = nx * dx + ny * dy >= 0 ? 1.0 : -1.0;
    dx = side * nx;
    dy = side * ny;
  }
  if (std::hypot(dx, dy) < 1e-6) {  // standing on it: back off along the robot's heading
    dx = -std::cos(robot.theta_rad);
    dy = -std::sin(robot.theta_rad);
  }
  const double nominal = std::atan2(dy, dx);
  const hal::Pose2D straight = standOff(region, nominal, d, bounds);
  if (objects.empty() || region.on_floor) return straight;
  // Objects in the way (robots before a goal): the nearest turn of the line
  // of sight about the region that sees it clearly, and no object stands on.
  // Failing that, the clearest of them.
  // The robot's side of the line of sight first: the shorter walk.
  const double lateral =
      -std::sin(nominal) * (robot.x_m - region.x_m) + std::cos(nominal) * (robot.y_m - region.y_m);
  const int first = lateral >= 0 ? 1 : -1;
  hal::Pose2D best = straight;
  double best_hidden = 2.0;
  for (int k = 0; k <= 2 * params.occlusion_turns; ++k) {
    const int step = (k + 1) / 2 * (k % 2 == 1 ? first : -first);
    const hal::Pose2D at = standOff(region, nominal + step * params.occlusion_turn_rad, d, bounds);
    if (collides(at, params.body_radius_m, objects)) continue;
    const double hidden = occludedFraction(region, at, params.camera_height_m, objects);
    if (hidden <= params.max_occluded_fraction) return at;
    if (hidden < best_hidden) {
      best = at;
      best_hidden = hidden;
    }
  }
  return best;
}

namespace {

// A floor rectangle's image: the bounding box of a grid of its points that lie
// in front of the lens, within the FOV and nearer than max_range_m.
ExpectedView floorView(const CandidateRegion& region, const hal::Pose2D& robot,
                       const hal::CameraIntrinsics& camera, const hal::CameraPose& lens) {
  constexpr int kGrid = 24;
  constexpr double kMaxRange = 3.0;
  ExpectedView v;
  const PinholeCamera pinhole(camera);
  const double c = std::cos(region.yaw_rad);
  const double s = std::sin(region.yaw_rad);
  double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
  int seen = 0;
  for (int i = 0; i <= kGrid; ++i) {
    for (int j = 0; j <= kGrid; ++j) {
      const double u = (static_cast<double>(i) / kGrid - 0.5) * region.width_m;
      const double w = (static_cast<double>(j) / kGrid - 0.5) * region.height_m;
      const double px = region.x_m + c * u - s * w;
      const double py = region.y_m + s * u + c * w;
      const double dx = px - robot.x_m;
      const double dy = py - robot.y_m;
      const double dist = std::hypot(dx, dy);
      if (dist > kMaxRange || dist < 0.05) continue;
      const double bearing = hal::wrapAngle(std::atan2(dy, dx) - robot.theta_rad - lens.pan_rad);
      if (std::abs(bearing) >= camera.fov_horizontal_rad / 2) continue;
      const double ix = pinhole.columnOfBearing(bearing);
      const double elevation = std::atan2(-lens.height_m, dist * std::cos(bearing));
      const double iy = pinhole.rowOfElevation(elevation, lens.tilt_rad);
      if (iy < 0 || iy > camera.height_px) continue;
      x0 = std::min(x0, ix);
      x1 = std::max(x1, ix);
      y0 = std::min(y0, iy);
      y1 = std::max(y1, iy);
      ++seen;
    }
  }
  if (seen < 2) return v;
  v.visible = true;
  v.center_x_px = 0.5 * (x0 + x1);
  v.center_y_px = 0.5 * (y0 + y1);
  v.width_px = std::max(1.0, x1 - x0);
  v.height_px = std::max(1.0, y1 - y0);
  v.distance_m = std::hypot(region.x_m - robot.x_m, region.y_m - robot.y_m);
  v.bearing_rad =
      hal::wrapAngle(std::atan2(region.y_m - robot.y_m, region.x_m - robot.x_m) - robot.theta_rad);
  return v;
}

}  // namespace

namespace {

// The largest upright box inside a face's trapezoid (corners by end and by
// edge: foot, top), within the image. The top and foot edges stay straight
// lines in the image, so a box spanning columns [u, v] fits between the lower
// of the top edge's two heights there and the higher of the foot's; a grid of
// (u, v) pairs finds the widest-by-tallest.
void fitInnerBox(const double (&x)[2][2], const double (&y)[2][2],
                 const hal::CameraIntrinsics& camera, ExpectedView& v) {
  // The ends' columns, inner side first: a tilted head leans the ends.
  const int left = x[0][0] + x[0][1] <= x[1][0] + x[1][1] ? 0 : 1;
  const int right = 1 - left;
  const double xl = std::max(std::max(x[left][0], x[left][1]), 0.0);
  const double xr = std::min(std::min(x[right][0], x[right][1]), double(camera.width_px));
  if (xr <= xl) return;
  const auto along = [&](int edge, double at) {
    const double span = x[right][edge] - x[left][edge];
    const double s = std::abs(span) < 1e-9 ? 0.5 : (at - x[left][edge]) / span;
    return y[left][edge] + s * (y[right][edge] - y[left][edge]);
  };
  constexpr int kSteps = 16;
  double best = 0;
  for (int i = 0; i < kSteps; ++i) {
    for (int j = i + 1; j <= kSteps; ++j) {
      const double u = xl + (xr - xl) * i / kSteps;
      const double w = xl + (xr - xl) * j / kSteps;
      // Image y grows downward: the top edge is the smaller y.
      const double top_full = std::max(along(1, u), along(1, w));
      const double foot_full = std::min(along(0, u), along(0, w));
      const double top = std::max(top_full, 0.0);
      const double foot = std::min(foot_full, double(camera.height_px));
      const double area = (w - u) * (foot - top);
      if (foot > top && area > best) {
        v.inner_full_height_px = foot_full - top_full;
        best = area;
        v.has_inner = true;
        v.inner_x0_px = u;
        v.inner_x1_px = w;
        v.inner_y0_px = top;
        v.inner_y1_px = foot;
      }
    }
  }
}

// An upright face's image: its four corners through the pinhole the
// simulator's camera is (forward, left and up axes tilted by the head), after
// cutting off what lies behind the lens. Along a straight edge in front of the
// lens the image coordinates run monotonically, so the corners bound the face.
// They may fall outside the image: width_px and height_px are the whole face's.
ExpectedView faceView(const CandidateRegion& region, const hal::Pose2D& robot,
                      const hal::CameraIntrinsics& camera, const hal::CameraPose& lens) {
  constexpr double kNearM = 0.05;
  ExpectedView v;
  const double heading = robot.theta_rad + lens.pan_rad;
  const double hx = std::cos(heading);
  const double hy = std::sin(heading);
  const double cx = region.x_m - robot.x_m;
  const double cy = region.y_m - robot.y_m;
  const double wx = -std::sin(region.yaw_rad);  // along the face
  const double wy = std::cos(region.yaw_rad);
  // Level lens-frame coordinates of the foot line C + t w: ahead f0 + t fw,
  // left l0 + t lw.
  const double f0 = cx * hx + cy * hy;
  const double fw = wx * hx + wy * hy;
  const double l0 = -cx * hy + cy * hx;
  const double lw = -wx * hy + wy * hx;
  double t0 = -region.width_m / 2;
  double t1 = region.width_m / 2;
  if (std::abs(fw) < 1e-12) {
    if (f0 < kNearM) return v;
  } else if (fw > 0) {
    t0 = std::max(t0, (kNearM - f0) / fw);
  } else {
    t1 = std::min(t1, (kNearM - f0) / fw);
  }
  if (t0 >= t1) return v;
  const PinholeCamera pinhole(camera);
  double x0 = 1e18, x1 = -1e18, y0 = 1e18, y1 = -1e18;
  // Corners by end (t0, t1) and edge (foot, top), for the inner box.
  double cx_px[2][2], cy_px[2][2];
  for (int end = 0; end < 2; ++end) {
    const double t = end == 0 ? t0 : t1;
    for (int edge = 0; edge < 2; ++edge) {
      const double z = region.z_m + (edge == 0 ? -0.5 : 0.5) * region.height_m;
      const ImagePoint p = pinhole.projectLensPoint(f0 + t * fw, l0 + t * lw, z - lens.height_m,
                                                    lens.tilt_rad, kNearM);
      const double x = p.x_px;
      const double y = p.y_px;
      cx_px[end][edge] = x;
      cy_px[end][edge] = y;
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
      y0 = std::min(y0, y);
      y1 = std::max(y1, y);
    }
  }
  if (x1 <= 0 || x0 >= camera.width_px) return v;  // outside the horizontal FOV
  fitInnerBox(cx_px, cy_px, camera, v);
  v.visible = true;
  v.distance_m = std::hypot(cx, cy);
  v.bearing_rad = hal::wrapAngle(std::atan2(cy, cx) - robot.theta_rad);
  v.center_x_px = 0.5 * (x0 + x1);
  v.width_px = x1 - x0;
  v.center_y_px = 0.5 * (y0 + y1);
  v.height_px = y1 - y0;
  return v;
}

}  // namespace

ExpectedView expectedView(const CandidateRegion& region, const hal::Pose2D& robot,
                          const hal::CameraIntrinsics& camera, const hal::CameraPose& lens) {
  if (region.on_floor) return floorView(region, robot, camera, lens);
  if (region.face) return faceView(region, robot, camera, lens);
  ExpectedView v;
  const double dx = region.x_m - robot.x_m;
  const double dy = region.y_m - robot.y_m;
  v.distance_m = std::hypot(dx, dy);
  v.bearing_rad = hal::wrapAngle(std::atan2(dy, dx) - robot.theta_rad);
  const double half_fov = camera.fov_horizontal_rad / 2;
  if (v.distance_m < 1e-6) return v;
  // Partly in view counts: a beacon whose centre is just past the image's side
  // shows half its width there, and the boxes that keep other objects out of
  // a colour's samples must take it in (corridor 1's ground took in a beacon's
  // pink and blue bands from a floor view that cut it). Short of 90 degrees,
  // where the pinhole's tangent is still finite.
  const double reach = std::atan2(0.5 * std::max(region.width_m, region.depth_m), v.distance_m);
  constexpr double kMaxPartlySeenBearingRad = 1.4;
  if (std::abs(v.bearing_rad) >= std::min(half_fov + reach, kMaxPartlySeenBearingRad)) return v;
  const PinholeCamera pinhole(camera);
  const double focal_px = pinhole.focalHorizontalPx();
  v.visible = true;
  v.center_x_px = pinhole.columnOfBearing(v.bearing_rad);
  v.width_px = focal_px * region.width_m / v.distance_m;
  v.height_px = focal_px * region.height_m / v.distance_m;
  v.face_width_px = v.width_px;
  if (region.elongated_box) {
    // Across the line of sight the width face (along the box's local y) and
    // the end face (along its local x) show |cos| and |sin| of themselves.
    // Corridor 2's goal box, seen from near its end, showed 48 px of end
    // face where its 0.8 m width predicted 122, and the search found no
    // uniform box that wide.
    const double ux = dx / v.distance_m;
    const double uy = dy / v.distance_m;
    const double c = std::cos(region.yaw_rad);
    const double s = std::sin(region.yaw_rad);
    v.face_width_px = focal_px *
                      std::max(region.width_m * std::abs(ux * c + uy * s),
                               region.depth_m * std::abs(ux * s - uy * c)) /
                      v.distance_m;
  }
  const double elevation = std::atan2(region.z_m - lens.height_m, v.distance_m);
  v.center_y_px = pinhole.rowOfElevation(elevation, lens.tilt_rad);
  return v;
}

namespace {

// [x0, x1) x [y0, y1) in image coordinates, rounded to pixels and clipped.
ImageBox roundedInImage(double x0, double y0, double x1, double y1,
                        const hal::CameraIntrinsics& camera) {
  const auto clampTo = [](double v, int hi) {
    return static_cast<int>(std::clamp(std::lround(v), 0L, static_cast<long>(hi)));
  };
  return ImageBox{clampTo(x0, camera.width_px), clampTo(y0, camera.height_px),
                  clampTo(x1, camera.width_px), clampTo(y1, camera.height_px)};
}

}  // namespace

ImageBox clippedBox(const ExpectedView& view, const hal::CameraIntrinsics& camera, double grow) {
  if (!view.visible) return {};
  const double hw = view.width_px * grow / 2;
  const double hh = view.height_px * grow / 2;
  return roundedInImage(view.center_x_px - hw, view.center_y_px - hh, view.center_x_px + hw,
                        view.center_y_px + hh, camera);
}

ImageBox innerBox(const ExpectedView& view, const hal::CameraIntrinsics& camera, double dx_px,
                  double dy_px) {
  if (!view.visible) return {};
  if (!view.has_inner) {
    const double hw = view.sampleWidthPx() / 2;
    const double hh = view.height_px / 2;
    return roundedInImage(view.center_x_px + dx_px - hw, view.center_y_px + dy_px - hh,
                          view.center_x_px + dx_px + hw, view.center_y_px + dy_px + hh, camera);
  }
  return roundedInImage(view.inner_x0_px + dx_px, view.inner_y0_px + dy_px,
                        view.inner_x1_px + dx_px, view.inner_y1_px + dy_px, camera);
}

bool plausibleRegion(const ExpectedView& expected, double center_x_px, double width_px,
                     double height_px, const RegionCheckParams& params) {
  if (!expected.visible || width_px <= 0 || height_px <= 0) return false;
  return sizeFits(width_px, expected.width_px, params.size_tolerance) &&
         sizeFits(height_px, expected.height_px, params.size_tolerance) &&
         std::abs(center_x_px - expected.center_x_px) <= params.bearing_tolerance_px;
}

}  // namespace autochroma::planning
