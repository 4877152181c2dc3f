// What the robot sees of a landmark, and how likely a pose makes it.
//
// A colour-coded landmark (a two-colour beacon, a goal) is identified by its
// colours, so an observation names the landmark it saw: there is no data
// association to solve. The camera gives the bearing; the distance, estimated
// from the blob's size, is optional because a partly occluded or cut-off blob
// gives a bearing that is still good and a size that is not.
#pragma once

#include <cstddef>
#include <span>
#include <string>

#include "hal/pose.hpp"

namespace autochroma::localization {

struct Landmark {
  std::string name;  // "beacon_pink_yellow", "goal_blue", ...
  double x_m = 0.0;  // field frame
  double y_m = 0.0;
};

struct LandmarkObservation {
  int landmark = -1;                // index into the landmark table passed to update()
  double bearing_rad = 0.0;         // robot frame, counter-clockwise (left) positive
  double distance_m = 0.0;          // used only when has_distance
  double bearing_sigma_rad = 0.05;  // one standard deviation
  double distance_sigma_m = 0.2;
  bool has_distance = false;
};

// Whether `observation` can be used with a table of `landmarks`: the landmark
// exists and has a finite position, and every number the model reads is finite
// with a positive sigma. Anything else is dropped rather than let a NaN reach
// the weights, where it would poison every particle at once.
bool isUsable(const LandmarkObservation& observation, std::span<const Landmark> landmarks);

// Log-likelihood of one usable observation from `pose`: an unnormalised
// Gaussian on the wrapped bearing error, times one on the distance error when
// there is a distance, so a perfect match scores 0. The result is clamped
// below at `floor_log`: a misread landmark (a colour confused under new
// lighting) then costs a bounded amount instead of annihilating the particles
// that are right about everything else.
double observationLogLikelihood(const hal::Pose2D& pose, const LandmarkObservation& observation,
                                const Landmark& landmark, double floor_log);

}  // namespace autochroma::localization
