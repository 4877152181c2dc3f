#include "planning/occlusion.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::planning {
namespace {

struct Point3 {
  double x, y, z;
};

bool skipped(const CandidateRegion& region, const CandidateRegion& other) {
  return &other == &region || other.on_floor || other.color == region.color ||
         stackedTogether(region, other);
}

// Where along the ray (0 at the lens, 1 at the target) it passes `other`'s
// footprint; negative when it does not.
double crossing(const Point3& lens, const Point3& target, const CandidateRegion& other) {
  const double rx = target.x - lens.x;
  const double ry = target.y - lens.y;
  const double len2 = rx * rx + ry * ry;
  if (len2 < 1e-12) return -1.0;
  if (other.face) {
    // The face's segment: through its centre, across its normal.
    const double ux = -std::sin(other.yaw_rad);
    const double uy = std::cos(other.yaw_rad);
    const double denom = rx * uy - ry * ux;
    if (std::abs(denom) < 1e-12) return -1.0;  // parallel
    const double ox = other.x_m - lens.x;
    const double oy = other.y_m - lens.y;
    const double t = (ox * uy - oy * ux) / denom;
    const double s = (ox * ry - oy * rx) / denom;
    return std::abs(s) <= other.width_m / 2 ? t : -1.0;
  }
  // A disc: the ray's closest approach to its centre.
  const double t = ((other.x_m - lens.x) * rx + (other.y_m - lens.y) * ry) / len2;
  const double px = lens.x + t * rx - other.x_m;
  const double py = lens.y + t * ry - other.y_m;
  return std::hypot(px, py) <= other.width_m / 2 ? t : -1.0;
}

bool blocked(const Point3& lens, const Point3& target, const CandidateRegion& other) {
  const double t = crossing(lens, target, other);
  // Near the target the ray reaches the region itself: an object touching it
  // from behind does not hide it.
  constexpr double kNearTarget = 0.97;
  if (t <= 0.0 || t >= kNearTarget) return false;
  const double z = lens.z + t * (target.z - lens.z);
  return z >= other.z_m - other.height_m / 2 && z <= other.z_m + other.height_m / 2;
}

}  // namespace

bool stackedTogether(const CandidateRegion& a, const CandidateRegion& b) {
  constexpr double kGapM = 0.02;
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m) <= (a.width_m + b.width_m) / 2 + kGapM &&
         !a.face && !b.face && !a.on_floor && !b.on_floor;
}

double occludedFraction(const CandidateRegion& region, const hal::Pose2D& from,
                        double lens_height_m, std::span<const CandidateRegion> objects) {
  if (region.on_floor) return 0.0;
  const Point3 lens{from.x_m, from.y_m, lens_height_m};
  // The seen face runs across the face's normal, or across the line of sight.
  double ux = 0.0, uy = 0.0;
  if (region.face) {
    ux = -std::sin(region.yaw_rad);
    uy = std::cos(region.yaw_rad);
  } else {
    const double dx = region.x_m - from.x_m;
    const double dy = region.y_m - from.y_m;
    const double len = std::max(std::hypot(dx, dy), 1e-9);
    ux = -dy / len;
    uy = dx / len;
  }
  constexpr double kSpread[] = {-0.35, 0.0, 0.35};
  int rays = 0;
  int hidden = 0;
  for (double a : kSpread) {
    for (double b : kSpread) {
      const Point3 p{region.x_m + a * region.width_m * ux, region.y_m + a * region.width_m * uy,
                     region.z_m + b * region.height_m};
      ++rays;
      for (const CandidateRegion& other : objects) {
        if (skipped(region, other)) continue;
        if (blocked(lens, p, other)) {
          ++hidden;
          break;
        }
      }
    }
  }
  return static_cast<double>(hidden) / rays;
}

bool collides(const hal::Pose2D& at, double body_radius_m,
              std::span<const CandidateRegion> objects) {
  return std::any_of(objects.begin(), objects.end(), [&](const CandidateRegion& o) {
    return !o.on_floor && !o.face &&
           std::hypot(at.x_m - o.x_m, at.y_m - o.y_m) < o.width_m / 2 + body_radius_m;
  });
}

}  // namespace autochroma::planning
