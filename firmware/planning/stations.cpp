#include "planning/stations.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace autochroma::planning {

ViewParams stationView(const ViewParams& view, bool several, const StationParams& params) {
  ViewParams v = view;
  if (several) v.max_distance_m = std::min(v.max_distance_m, params.max_distance_m);
  return v;
}

std::vector<CandidateRegion> samplingStations(const CandidateRegion& region,
                                              const hal::Pose2D& robot,
                                              const hal::CameraIntrinsics& camera,
                                              const FieldBounds& bounds, const ViewParams& view,
                                              const StationParams& params) {
  if (region.on_floor && onFloorRegion(region, robot) && params.floor_turns > 0)
    return std::vector<CandidateRegion>(static_cast<size_t>(params.floor_turns) + 2, region);
  if (!region.face || region.width_m < params.min_width_m || params.max_stations < 2)
    return {region};
  // The face runs along w from its centre c: p(t) = c + t w, |t| <= width / 2.
  const double wx = -std::sin(region.yaw_rad);
  const double wy = std::cos(region.yaw_rad);
  double t0 = -region.width_m / 2;
  double t1 = region.width_m / 2;
  // Along each axis the face moves on, the field's extent limits t.
  const auto limit = [&](double c, double w, double lo, double hi) {
    if (std::abs(w) < 1e-6) return;
    const double a = (lo - c) / w;
    const double b = (hi - c) / w;
    t0 = std::max(t0, std::min(a, b));
    t1 = std::min(t1, std::max(a, b));
  };
  limit(region.x_m, wx, bounds.x_min_m, bounds.x_max_m);
  limit(region.y_m, wy, bounds.y_min_m, bounds.y_max_m);
  if (t1 <= t0) return {region};
  // From the viewing distance the view spans 2 d tan(fov / 2) of the face.
  const double covered = 2.0 * viewingDistance(region, camera, stationView(view, true, params)) *
                         std::tan(camera.fov_horizontal_rad / 2);
  const double length = t1 - t0;
  const int n =
      std::clamp(static_cast<int>(std::ceil(length / covered - 1e-9)), 1, params.max_stations);
  if (n == 1) return {region};
  // Walk from the nearer end.
  const double t_robot = (robot.x_m - region.x_m) * wx + (robot.y_m - region.y_m) * wy;
  const bool reverse = std::abs(t_robot - t1) < std::abs(t_robot - t0);
  std::vector<CandidateRegion> stations;
  stations.reserve(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    const int i = reverse ? n - 1 - k : k;
    const double t = t0 + (i + 0.5) * length / n;
    CandidateRegion part = region;
    part.x_m = region.x_m + t * wx;
    part.y_m = region.y_m + t * wy;
    part.width_m = length / n;
    stations.push_back(std::move(part));
  }
  return stations;
}

double floorViewHeading(double facing_rad, size_t k, size_t views, const StationParams& params) {
  if (k == 0 || k + 1 >= views) return facing_rad;
  const double steps = static_cast<double>((k - 1) / 2 + 1);
  const double side = (k - 1) % 2 == 0 ? 1.0 : -1.0;
  return hal::wrapAngle(facing_rad + side * steps * params.floor_view_step_rad);
}

}  // namespace autochroma::planning
