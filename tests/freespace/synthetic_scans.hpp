// Laser scans of a synthetic floor plan of wall segments, cast exactly, for
// the scan matcher's tests and benchmark: a known scene, known poses, and
// optional Gaussian range noise from a seed.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "base/random.hpp"
#include "freespace/scan_match.hpp"
#include "freespace/scan_match_field.hpp"
#include "hal/frontends.hpp"
#include "hal/pose.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace::testing {

struct Segment {
  double x0, y0, x1, y1;
};

// A 6 m x 4 m room with an inner wall and a box: corners and walls in every
// direction, so every direction of a pose is constrained.
inline std::vector<Segment> roomWithCorners() {
  return {{-3, -2, 3, -2},      {3, -2, 3, 2},        {3, 2, -3, 2},
          {-3, 2, -3, -2},      {-1, -2, -1, 0.2},    {1.2, 0.6, 2.0, 0.6},
          {2.0, 0.6, 2.0, 1.1}, {2.0, 1.1, 1.2, 1.1}, {1.2, 1.1, 1.2, 0.6}};
}

// A corridor along x, 1.6 m wide and far longer than the laser reaches: only
// y and theta can be told from a scan of it.
inline std::vector<Segment> longCorridor() {
  return {{-50, -0.8, 50, -0.8}, {-50, 0.8, 50, 0.8}};
}

// The range along a ray from (x, y) at world heading `a`, or `max_range`.
inline double castRay(const std::vector<Segment>& walls, double x, double y, double a,
                      double max_range) {
  const double dx = std::cos(a), dy = std::sin(a);
  double best = max_range;
  for (const Segment& s : walls) {
    const double ex = s.x1 - s.x0, ey = s.y1 - s.y0;
    const double den = dx * ey - dy * ex;
    if (std::abs(den) < 1e-12) continue;
    const double wx = s.x0 - x, wy = s.y0 - y;
    const double t = (wx * ey - wy * ex) / den;  // along the ray
    const double u = (wx * dy - wy * dx) / den;  // along the segment
    if (t > 1e-9 && u >= 0.0 && u <= 1.0 && t < best) best = t;
  }
  return best;
}

// A 180-degree, half-degree scan (361 beams) from a laser at `laser`, with
// range noise of `sigma_m` (0: exact) drawn from `seed`.
inline hal::RangeScan castScan(const std::vector<Segment>& walls, const hal::Pose2D& laser,
                               double sigma_m = 0.0, uint64_t seed = 1, double max_range_m = 8.0) {
  hal::RangeScan scan;
  scan.start_angle_rad = -std::numbers::pi / 2;
  scan.increment_rad = std::numbers::pi / 360;
  scan.max_range_m = max_range_m;
  base::Random rng(seed);
  for (int b = 0; b <= 360; ++b) {
    const double a = laser.theta_rad + scan.start_angle_rad + b * scan.increment_rad;
    double r = castRay(walls, laser.x_m, laser.y_m, a, max_range_m);
    if (r < max_range_m && sigma_m > 0)
      r = std::clamp(r + sigma_m * rng.normal(), 0.0, max_range_m);
    scan.ranges_m.push_back(static_cast<float>(r));
  }
  hal::validateScan(scan);
  return scan;
}

// The points of a scan at `pose`, in the world frame (a map made of it).
inline std::vector<ScanPoint> worldPoints(const hal::RangeScan& scan, const hal::Pose2D& pose) {
  std::vector<ScanPoint> out;
  const double c = std::cos(pose.theta_rad), s = std::sin(pose.theta_rad);
  for (const ScanPoint& p : scanPoints(scan))
    out.push_back({static_cast<float>(pose.x_m + c * p.x_m - s * p.y_m),
                   static_cast<float>(pose.y_m + s * p.x_m + c * p.y_m)});
  return out;
}

// A map of `walls` as several scans would build it: scans from `poses`.
inline std::vector<ScanPoint> mapFromPoses(const std::vector<Segment>& walls,
                                           const std::vector<hal::Pose2D>& poses,
                                           double sigma_m = 0.0) {
  std::vector<ScanPoint> out;
  uint64_t seed = 100;
  for (const hal::Pose2D& p : poses) {
    const std::vector<ScanPoint> points = worldPoints(castScan(walls, p, sigma_m, seed++), p);
    out.insert(out.end(), points.begin(), points.end());
  }
  return out;
}

// A drive through roomWithCorners(): along y = 1 past the inner wall's end in
// 5 cm steps, a right turn on the spot in 5° steps, down along x = -0.2.
inline std::vector<hal::Pose2D> driveThroughRoom() {
  std::vector<hal::Pose2D> path;
  for (int i = 0; i <= 40; ++i)
    path.push_back({-2.2 + 0.05 * i, 1.0, 0.0});
  for (int i = 1; i <= 18; ++i)
    path.push_back({-0.2, 1.0, -i * 5.0 * std::numbers::pi / 180});
  for (int i = 1; i <= 30; ++i)
    path.push_back({-0.2, 1.0 - 0.05 * i, -std::numbers::pi / 2});
  return path;
}

}  // namespace autochroma::freespace::testing
