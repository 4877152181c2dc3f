// One trial of `autochroma-lab experiment illumination` (issue 27): the robot
// learns under the world's own light, works on (Operating), and the world's
// lighting schedule is started a fixed time after learning ended, whenever
// that was. What the trial records is a time series, judged afterwards
// (illumination_tables.hpp):
//   - every sample_period_s of robot time after learning, the accuracy on the
//     world's test views under the light in force then, of the robot's
//     current map and of the map it had when the light began to change
//     (frozen): what relearning bought;
//   - the ground-truth map's accuracy under the old and the final light;
//   - each colour's recall with the frozen map under both, to say which
//     colours the change broke;
//   - the monitor's failures, the relearnings, and the localisation error
//     (true pose against belief) once a second.
// A constant-light trial is the same with no schedule: its failures and
// relearnings are false alarms.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "learning/map_health.hpp"

namespace autochroma::app {

struct IlluminationJob {
  std::string world_path;
  std::string label;  // the world's name
  uint64_t seed = 1;
  bool changing = true;             // false: the schedule is ignored (constant light)
  double change_after_s = 30.0;     // the schedule's first event this long after learning
  double watch_s = 180.0;           // operating after the change has ended
  double constant_watch_s = 600.0;  // a constant-light trial's operating time
  double sample_period_s = 2.0;
  double max_learning_s = 900.0;  // learning not done by then: the trial fails
};

struct AccuracySample {
  double t_s = 0.0;  // robot time since the run began
  double current = 0.0;
  double frozen = 0.0;
};

struct HealthFailure {
  double t_s = 0.0;
  int color = -1;
};

struct RelearnRecord {
  double t_s = 0.0;
  std::vector<int> colors;
  bool global = false;
  bool retry = false;  // colours not learnt tried again: no alarm
};

struct PoseErrorSample {
  double t_s = 0.0;
  double error_m = 0.0;
};

struct IlluminationTrial {
  IlluminationJob job;
  bool ok = false;
  std::string error;
  std::vector<std::string> colors;
  double learning_done_s = -1.0;
  // The schedule as started: its first event, and when its last event
  // (ramp included) is over. -1 for constant light.
  double change_s = -1.0;
  double change_end_s = -1.0;
  double end_s = 0.0;
  std::vector<AccuracySample> accuracy;
  double gt_before = 0.0;               // the ground-truth map under the old light
  double gt_after = 0.0;                // one built and scored under the final light
  std::vector<double> recall_before;    // per colour, frozen map, old light
  std::vector<double> recall_after;     // per colour, frozen map, final light
  std::vector<HealthFailure> failures;  // entries into kFailed
  std::vector<double> global_changes;   // when the monitor began to see a global change
  std::vector<RelearnRecord> relearnings;
  std::vector<PoseErrorSample> pose_error;
  double wall_s = 0.0;
};

IlluminationTrial runIlluminationTrial(const IlluminationJob& job);

}  // namespace autochroma::app
