// The tables of `experiment freespace-constancy` from its trials
// (freespace_constancy_trial.hpp): per setting, in the maze whose lamps
// change colour and in the control, the automatic choices' mean F ± sd over
// the seeds and the oracle's best mean F with its {n, Θ}; then each
// constancy against normalised RGB, per seed (the target: a
// constancy space beats nRGB by >= 0.05 F under the changing lamp colour).
// Apart from the runs so that a test checks the arithmetic on made-up trials.
#pragma once

#include <string>
#include <vector>

#include "app/sim/freespace_constancy_trial.hpp"

namespace autochroma::app {

// One setting in one world over the trials that ran.
struct ConstancySummary {
  int runs = 0;
  double auto_laser = 0.0, auto_laser_sd = 0.0;
  double auto_truth = 0.0, auto_truth_sd = 0.0;
  // The cell of highest mean F against the laser over the runs, and the
  // truth's mean F in that cell.
  double oracle_laser = -1.0, oracle_laser_sd = 0.0;
  double oracle_truth = 0.0;
  int oracle_n = 0;
  double oracle_theta = 0.0;
};

ConstancySummary summarise(const std::vector<const SettingResult*>& results);

struct ConstancyTables {
  std::string md;
  std::string csv;
};
ConstancyTables constancyTables(const std::vector<ConstancySetting>& settings,
                                const std::vector<ConstancyTrial>& trials);

}  // namespace autochroma::app
