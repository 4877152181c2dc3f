// Algorithm 1 line 7, "Perform Motion {monitored using visual input and
// localization}": a walk that has lost its pose turns to look at two known
// landmarks in turn, until the particle filter has found it again, then walks
// on. One landmark's bearing and distance leave the pose free along a circle
// about it: looking at the nearest beacon alone, the estimate stayed 0.2 m
// off with a spread of 0.2 m.
//
// Across the lab from the blue goal to the yellow one, facing the yellow goal
// (not yet learnt) with the beacons out of view to either side, dead reckoning
// alone left the robot 0.4 m off in y and 5 degrees off in heading; the
// filter's spread had grown from 0.14 to 0.50 m. The prediction of the goal
// then fell on the room wall beside it, and yellow was learnt from the wall.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "hal/joints.hpp"
#include "localization/observation_model.hpp"
#include "localization/particle_filter.hpp"
#include "perception/landmarks.hpp"

namespace autochroma::perception {

struct RelocaliseParams {
  double lost_spread_m = 0.3;    // a walk turns to a landmark beyond this spread
  double found_spread_m = 0.15;  // and walks on below it
  double max_turn_s = 10.0;      // or after this long: the landmarks did not show
  double look_s = 1.5;           // facing a landmark, it looks this long
  // The second landmark's bearing differs from the first's by at least this.
  double min_separation_rad = 0.7853981633974483;
  double cooldown_s = 5.0;  // before it may turn again
  // Landmarks nearer than this are seen too large, farther ones too small.
  double min_distance_m = 0.5;
  double max_distance_m = 4.5;
  double turn_gain = 1.5;  // rad/s per rad of heading error
  double max_turn_radps = 0.8;
  double facing_tolerance_rad = 0.05;  // facing it, it stands still to look
};

// Turning needs two landmarks in reach, well apart: one cannot fix the pose.
//
// The landmarks the known colours let the detector see: beacons whose two
// bands are known, goals whose colour is.
// `out` is cleared first and reused: the walk asks each control cycle.
void knownLandmarks(const perception::LandmarkTable& table, std::span<const bool> known,
                    std::vector<localization::Landmark>& out);

class Relocaliser {
 public:
  explicit Relocaliser(const RelocaliseParams& params = {}) : params_(params) {}

  // Each control cycle of a walk: true while the walk gives way to turning
  // toward the nearest of `landmarks` (the command is in *turn).
  bool update(const localization::PoseEstimate& estimate,
              std::span<const localization::Landmark> landmarks, int64_t now_us,
              hal::WalkCommand* turn);
  bool active() const { return active_; }
  // Seconds spent turning since the last call: Time[Color] allows for them.
  double takeSpentS();

 private:
  RelocaliseParams params_;
  bool active_ = false;
  std::vector<localization::Landmark> targets_;  // to look at, in turn
  size_t target_ = 0;
  int64_t started_us_ = 0;
  int64_t facing_since_us_ = -1;  // facing targets_[target_] since; -1: not yet
  int64_t cooldown_until_us_ = 0;
  double spent_s_ = 0.0;
};

}  // namespace autochroma::perception
