// After learning, the paper's localisation test: the robot walks to each test
// point using Monte Carlo localisation on the objects it sees with the map it
// learnt, and the error is where it really stopped against the point.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hal/pose.hpp"
#include "vision/color_map.hpp"
#include "world.pb.h"

namespace autochroma::app {

struct PointError {
  hal::Pose2D target;
  hal::Pose2D reached;  // true pose where it stopped
  double x_cm = 0.0;    // absolute errors
  double y_cm = 0.0;
  double theta_deg = 0.0;
  bool arrived = false;  // believed it reached the point before the time ran out
};

struct LocalizationSummary {
  bool ran = false;
  std::vector<PointError> points;
  double x_cm = 0.0;  // means over the points
  double y_cm = 0.0;
  double theta_deg = 0.0;
  double observations_per_frame = 0.0;  // landmarks the detector reported
  // Why it did not run, when the world's camera or field cannot localise.
  std::string error;
};

// Starts at `start` (true pose) with the belief `believed`, and visits the
// world's test points in order.
LocalizationSummary localizationTest(const world::World& world, const vision::ColorMap& map,
                                     const hal::Pose2D& start, const hal::Pose2D& believed,
                                     uint64_t seed);

}  // namespace autochroma::app
