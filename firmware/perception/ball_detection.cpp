// The ball: one compact region below the horizon (object_detector.hpp).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "perception/object_detector.hpp"
#include "perception/region_edges.hpp"

namespace autochroma::perception {

using detail::bottom;
using detail::fill;
using detail::label;
using detail::left;
using detail::right;
using detail::top;
using detail::within;
using vision::Region;

bool ObjectDetector::detectBall(const Region& r, int ball, const hal::CameraPose& camera,
                                Detection& out) const {
  const BallSpec& spec = table_.balls[static_cast<std::size_t>(ball)];
  if (r.area_px < params_.min_ball_area_px || fill(r) < params_.min_fill) return false;
  const double radius = spec.diameter_m / 2;
  if (!horizonAllows(r, spec.center_z_m - radius, spec.center_z_m + radius, camera)) return false;
  out = Detection{};
  out.kind = DetectionKind::kBall;
  out.landmark = -1;
  out.spec = ball;
  out.box = {r.x_min, r.y_min, r.x_max + 1, r.y_max + 1};
  out.clipped = touchesBorder(r);
  setBearing(left(r), right(r), r.x_min <= 0 || r.x_max >= geometry_.width() - 1, camera, out);
  out.confidence = std::min(1.0, r.area_px / (4.0 * params_.min_ball_area_px));
  if (out.clipped) {
    out.confidence *= 0.5;
    return true;
  }
  const double aspect = static_cast<double>(r.width()) / r.height();
  if (!within(aspect, 1.0, params_.ball_aspect_tolerance)) return false;
  // The angular diameter: the larger of the two, as a partly hidden ball loses one.
  const double across = geometry_.bearingOfColumn(left(r)) - geometry_.bearingOfColumn(right(r));
  const double up = geometry_.elevationOfRow(top(r), camera.tilt_rad) -
                    geometry_.elevationOfRow(bottom(r), camera.tilt_rad);
  const double angle = std::max(across, up);
  if (!(angle > 0 && angle < std::numbers::pi)) return false;
  const double range = radius / std::sin(angle / 2);  // lens to the ball's centre
  const double dz = spec.center_z_m - camera.height_m;
  if (range <= std::abs(dz)) return false;
  const double d = std::sqrt(range * range - dz * dz);
  if (!(d >= params_.min_distance_m && d <= params_.max_distance_m)) return false;
  setDistance(d, std::max(r.width(), r.height()), out);
  return true;
}

}  // namespace autochroma::perception
