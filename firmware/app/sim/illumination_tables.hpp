// The figures `autochroma-lab experiment illumination` reports, from its
// trials' time series (illumination_trial.hpp); apart from running them so
// that the arithmetic is tested on trials made up for it.
//
// Per changing-light trial:
//   drop           accuracy before the change minus the frozen map's after it
//                  (points): what the change costs a robot that does not watch
//   triggered      a colour failed or a relearning began after the change
//   detection      the first alarm (a colour failed, or a global change)
//                  after the frozen map's accuracy fell below 90 % (the
//                  change's start for a step), in seconds
//   recovered      the current map's accuracy over the run's last 30 s, and
//                  its ratio to the ground-truth map built under the new light
//   time to recover  from the change's end until the current map stays at
//                  or above 97 % of that ground truth
//   relearnt / needed  colours relearnt after the change, against those
//                  whose recall with the frozen map fell by over 10 points
//   localisation   mean position error after the change over before it
// Per constant-light trial: alarms (colours entering Failed, global changes)
// and relearnings
// over the operating time.
#pragma once

#include <string>
#include <vector>

#include "app/sim/experiment_tables.hpp"
#include "app/sim/illumination_trial.hpp"

namespace autochroma::app {

struct ChangeFigures {
  bool ok = false;
  double before = 0, just_after = 0, recovered = 0, gt_after = 0;  // fractions
  double drop_points = 0;
  bool triggered = false;
  double below90_s = -1;    // when the frozen map fell below 90 %; -1 never
  double detection_s = -1;  // delay from below90_s to the first failure; -1 none
  double recover_s = -1;    // from the change's end; -1 never
  std::vector<int> relearnt, needed;
  double loc_before_m = 0, loc_after_m = 0, loc_ratio = 0;
  int false_alarms_before = 0;  // failures between learning and the change
};

ChangeFigures changeFigures(const IlluminationTrial& trial);

struct ConstantFigures {
  bool ok = false;
  double operating_s = 0;
  int alarms = 0;
  int relearnings = 0;
};

ConstantFigures constantFigures(const IlluminationTrial& trial);

// Markdown and CSV of every trial: changing ones grouped by schedule (label),
// constant ones by world, in the order given.
ExperimentTables illuminationTables(const std::vector<IlluminationTrial>& changing,
                                    const std::vector<IlluminationTrial>& constant);

}  // namespace autochroma::app
