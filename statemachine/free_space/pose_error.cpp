#include "free_space/pose_error.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::free_space {

hal::Pose2D relativePose(const hal::Pose2D& a, const hal::Pose2D& b) {
  const double c = std::cos(b.theta_rad);
  const double s = std::sin(b.theta_rad);
  const double dx = a.x_m - b.x_m;
  const double dy = a.y_m - b.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, hal::wrapAngle(a.theta_rad - b.theta_rad)};
}

PoseErrors poseErrors(const std::vector<PosePair>& views, const std::vector<PosePair>& scans,
                      double window_m) {
  PoseErrors e;
  double sum = 0.0, window_sum = 0.0;
  for (const PosePair& v : views) {
    const double d = std::hypot(v.estimate.x_m - v.truth.x_m, v.estimate.y_m - v.truth.y_m);
    sum += d;
    e.max_m = std::max(e.max_m, d);
    e.max_heading_rad = std::max(
        e.max_heading_rad, std::abs(hal::wrapAngle(v.estimate.theta_rad - v.truth.theta_rad)));
    ++e.views;
    for (const PosePair& s : scans) {
      if (std::abs(s.travelled_m - v.travelled_m) > window_m) continue;
      const hal::Pose2D est = relativePose(s.estimate, v.estimate);
      const hal::Pose2D truth = relativePose(s.truth, v.truth);
      const double w = std::hypot(est.x_m - truth.x_m, est.y_m - truth.y_m);
      window_sum += w;
      e.window_max_m = std::max(e.window_max_m, w);
      e.window_max_heading_rad = std::max(
          e.window_max_heading_rad, std::abs(hal::wrapAngle(est.theta_rad - truth.theta_rad)));
      ++e.window_scans;
    }
  }
  if (e.views > 0) e.mean_m = sum / e.views;
  if (e.window_scans > 0) e.window_mean_m = window_sum / e.window_scans;
  return e;
}

}  // namespace autochroma::free_space
