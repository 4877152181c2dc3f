#include "localization/observation_model.hpp"

#include <algorithm>
#include <cmath>

namespace autochroma::localization {

bool isUsable(const LandmarkObservation& observation, std::span<const Landmark> landmarks) {
  if (observation.landmark < 0 ||
      static_cast<std::size_t>(observation.landmark) >= landmarks.size())
    return false;
  const Landmark& landmark = landmarks[static_cast<std::size_t>(observation.landmark)];
  if (!std::isfinite(landmark.x_m) || !std::isfinite(landmark.y_m)) return false;
  if (!std::isfinite(observation.bearing_rad)) return false;
  if (!std::isfinite(observation.bearing_sigma_rad) || !(observation.bearing_sigma_rad > 0.0))
    return false;
  if (observation.has_distance) {
    if (!std::isfinite(observation.distance_m) || observation.distance_m < 0.0) return false;
    if (!std::isfinite(observation.distance_sigma_m) || !(observation.distance_sigma_m > 0.0))
      return false;
  }
  return true;
}

double observationLogLikelihood(const hal::Pose2D& pose, const LandmarkObservation& observation,
                                const Landmark& landmark, double floor_log) {
  const double dx_m = landmark.x_m - pose.x_m;
  const double dy_m = landmark.y_m - pose.y_m;
  const double predicted_bearing_rad = std::atan2(dy_m, dx_m) - pose.theta_rad;
  // Wrapping the difference, not each bearing, makes +179 deg against -179 deg
  // a 2 deg error rather than 358 deg.
  const double bearing_error = hal::wrapAngle(observation.bearing_rad - predicted_bearing_rad) /
                               observation.bearing_sigma_rad;
  double log_likelihood = -0.5 * bearing_error * bearing_error;
  if (observation.has_distance) {
    const double distance_error = (observation.distance_m - std::sqrt(dx_m * dx_m + dy_m * dy_m)) /
                                  observation.distance_sigma_m;
    log_likelihood -= 0.5 * distance_error * distance_error;
  }
  return std::max(log_likelihood, floor_log);
}

}  // namespace autochroma::localization
