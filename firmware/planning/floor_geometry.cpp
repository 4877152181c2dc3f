#include "planning/floor_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::planning {
namespace {

// Inside the rectangle `r` (on the floor, turned by its yaw) grown by grow_m
// (negative: shrunk) on every side.
bool insideRectangle(const FloorPoint& p, const CandidateRegion& r, double grow_m) {
  const double dx = p.x_m - r.x_m;
  const double dy = p.y_m - r.y_m;
  const double c = std::cos(r.yaw_rad);
  const double s = std::sin(r.yaw_rad);
  const double u = c * dx + s * dy;
  const double w = -s * dx + c * dy;
  return std::abs(u) <= r.width_m / 2 + grow_m && std::abs(w) <= r.height_m / 2 + grow_m;
}

// The ray from a lens `lens_height_m` above a to the floor at b meets the
// object: its ground track passes within `radius` of the object's centre, at
// or below the object's top. The ray falls as it goes, so it clears the
// object when it is still above the top where its track leaves the disc.
bool rayMeetsObject(const FloorPoint& a, const FloorPoint& b, double lens_height_m,
                    const Obstacle& o, double radius) {
  const double vx = b.x_m - a.x_m;
  const double vy = b.y_m - a.y_m;
  const double len2 = vx * vx + vy * vy;
  if (len2 <= 0) return std::hypot(a.x_m - o.x_m, a.y_m - o.y_m) <= radius;
  const double t = ((o.x_m - a.x_m) * vx + (o.y_m - a.y_m) * vy) / len2;
  const double off2 = std::pow(a.x_m + t * vx - o.x_m, 2) + std::pow(a.y_m + t * vy - o.y_m, 2);
  if (off2 > radius * radius) return false;
  const double half = std::sqrt((radius * radius - off2) / len2);
  if (t + half < 0.0 || t - half > 1.0) return false;  // the disc lies behind the lens or past b
  const double leaves = std::min(t + half, 1.0);
  return lens_height_m * (1.0 - leaves) <= o.height_m;
}

}  // namespace

std::optional<FloorPoint> floorPointAt(int x, int y, const hal::Pose2D& robot,
                                       const hal::CameraIntrinsics& camera,
                                       const hal::CameraPose& lens) {
  // The inverse of floorView() in target_pose.cpp, through the pixel's centre.
  return PinholeCamera(camera).floorPointAt(x + 0.5, y + 0.5, robot, lens);
}

bool showsFloorRegion(int x, int y, const CandidateRegion& floor,
                      std::span<const CandidateRegion> regions, std::span<const Obstacle> obstacles,
                      const hal::Pose2D& robot, const hal::CameraIntrinsics& camera,
                      const hal::CameraPose& lens, double margin_m) {
  const std::optional<FloorPoint> p = floorPointAt(x, y, robot, camera, lens);
  // A narrow floor (a line, a shadow) keeps its middle half across.
  const double inset = std::min(margin_m, 0.25 * std::min(floor.width_m, floor.height_m));
  if (!p || !insideRectangle(*p, floor, -inset)) return false;
  // Paint on it is smaller than it: the carpet under a line is no paint on
  // the line.
  for (const CandidateRegion& r : regions) {
    if (r.on_floor && r.color != floor.color && r.area() < floor.area() &&
        insideRectangle(*p, r, margin_m)) {
      return false;
    }
  }
  const FloorPoint eye{robot.x_m, robot.y_m};
  // A floor painted under an object (a robot's shadow) is seen past that
  // object's disc, or not at all: that disc hides nothing of it.
  const double floor_reach = 0.5 * std::hypot(floor.width_m, floor.height_m);
  for (const Obstacle& o : obstacles) {
    const bool under =
        std::hypot(floor.x_m - o.x_m, floor.y_m - o.y_m) + floor_reach <= o.radius_m + margin_m;
    if (!under && rayMeetsObject(eye, *p, lens.height_m, o, o.radius_m + margin_m)) return false;
  }
  return true;
}

}  // namespace autochroma::planning
