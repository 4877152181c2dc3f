#include "world/geometry.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::planning::detail {
namespace {

constexpr double kDefaultRoomHeight_m = 2.5;

}  // namespace

Bounds fieldBounds(const world::World& w) {
  const world::Field& f = w.field();
  return {f.x_min_m(), f.x_max_m(), f.y_min_m(), f.y_max_m()};
}

Bounds roomBounds(const world::World& w) {
  if (w.sim().has_room_bounds()) {
    const world::Field& r = w.sim().room_bounds();
    return {r.x_min_m(), r.x_max_m(), r.y_min_m(), r.y_max_m()};
  }
  const Bounds f = fieldBounds(w);
  return {f.x_min - 1.0, f.x_max + 1.0, f.y_min - 1.0, f.y_max + 1.0};
}

double roomHeight(const world::World& w) {
  return w.sim().room_height_m() > 0 ? w.sim().room_height_m() : kDefaultRoomHeight_m;
}

Footprint footprint(const world::Object& o) {
  switch (o.geometry()) {
    case world::BOX:
      return {false, o.depth_m() / 2, o.width_m() / 2};
    case world::PLANE:
      return {false, o.width_m() / 2, o.height_m() / 2};
    default:  // CYLINDER, SPHERE: a disc of diameter width_m
      return {true, o.width_m() / 2, o.width_m() / 2};
  }
}

double bottom(const world::Object& o) {
  switch (o.geometry()) {
    case world::PLANE:
      return 0.0;
    case world::SPHERE:
      return o.position().z_m() - o.width_m() / 2;
    default:
      return o.position().z_m() - o.height_m() / 2;
  }
}

double top(const world::Object& o) {
  switch (o.geometry()) {
    case world::PLANE:
      return 0.0;
    case world::SPHERE:
      return o.position().z_m() + o.width_m() / 2;
    default:
      return bottom(o) + o.height_m();
  }
}

Bounds extent(const world::Object& o) {
  const Footprint f = footprint(o);
  const double c = std::abs(std::cos(o.yaw_deg() * kDegToRad));
  const double s = std::abs(std::sin(o.yaw_deg() * kDegToRad));
  const double hx = f.round ? f.half_x : c * f.half_x + s * f.half_y;
  const double hy = f.round ? f.half_y : s * f.half_x + c * f.half_y;
  const double x = o.position().x_m();
  const double y = o.position().y_m();
  return {x - hx, x + hx, y - hy, y + hy};
}

bool inside(const world::Object& o, double x, double y) {
  const Footprint f = footprint(o);
  const double dx = x - o.position().x_m();
  const double dy = y - o.position().y_m();
  if (f.round) return std::hypot(dx, dy) < f.half_x;
  const double c = std::cos(o.yaw_deg() * kDegToRad);
  const double s = std::sin(o.yaw_deg() * kDegToRad);
  const double lx = c * dx + s * dy;
  const double ly = -s * dx + c * dy;
  return std::abs(lx) < f.half_x && std::abs(ly) < f.half_y;
}

double footprintDistance(const world::Object& o, double x, double y) {
  const Footprint f = footprint(o);
  const double dx = x - o.position().x_m();
  const double dy = y - o.position().y_m();
  if (f.round) return std::max(0.0, std::hypot(dx, dy) - f.half_x);
  const double c = std::cos(o.yaw_deg() * kDegToRad);
  const double s = std::sin(o.yaw_deg() * kDegToRad);
  const double qx = std::max(0.0, std::abs(c * dx + s * dy) - f.half_x);
  const double qy = std::max(0.0, std::abs(-s * dx + c * dy) - f.half_y);
  return std::hypot(qx, qy);
}

int obstacleNear(const world::World& w, double ax, double ay, double bx, double by, double radius,
                 double height) {
  const double length = std::hypot(bx - ax, by - ay);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.02)));
  for (int i = 0; i < w.objects_size(); ++i) {
    const world::Object& o = w.objects(i);
    if (o.geometry() == world::PLANE || bottom(o) >= height || top(o) <= 0.02) continue;
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      if (footprintDistance(o, ax + t * (bx - ax), ay + t * (by - ay)) < radius - kEps) return i;
    }
  }
  return -1;
}

}  // namespace autochroma::planning::detail
