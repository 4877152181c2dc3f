// Front-ends own the checks on what devices report and accept, once, for every
// backend (as ArduPilot's sensor front-ends do). Backends only fill data.
#pragma once

#include <algorithm>
#include <cmath>
#include <string>

#include "hal/joints.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::hal {

// Head angles moved inside the joint limits; `clamped` says whether they had to be.
inline HeadAngles clampHead(const HeadAngles& wanted, const HeadLimits& limits, bool* clamped) {
  const HeadAngles out{std::clamp(wanted.pan_rad, limits.pan_min_rad, limits.pan_max_rad),
                       std::clamp(wanted.tilt_rad, limits.tilt_min_rad, limits.tilt_max_rad)};
  if (clamped != nullptr)
    *clamped = out.pan_rad != wanted.pan_rad || out.tilt_rad != wanted.tilt_rad;
  return out;
}

// Checks a scan as a consumer needs it: a positive increment and maximum range,
// at least one beam, and every range finite and within [0, max_range]. Marks
// the scan valid or not, and says what is wrong (empty when nothing is).
inline std::string validateScan(RangeScan& scan) {
  std::string problem;
  if (scan.ranges_m.empty())
    problem = "no beams";
  else if (!(scan.increment_rad > 0.0) || !std::isfinite(scan.increment_rad))
    problem = "increment must be > 0";
  else if (!(scan.max_range_m > 0.0) || !std::isfinite(scan.max_range_m))
    problem = "max range must be > 0";
  else {
    for (size_t i = 0; i < scan.ranges_m.size(); ++i) {
      const float r = scan.ranges_m[i];
      if (!std::isfinite(r) || r < 0.0F || r > scan.max_range_m * 1.0001) {
        problem = "beam " + std::to_string(i) + " range " + std::to_string(r) + " outside [0, " +
                  std::to_string(scan.max_range_m) + "]";
        break;
      }
    }
  }
  scan.valid = problem.empty();
  return problem;
}

}  // namespace autochroma::hal
