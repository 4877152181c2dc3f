// The automatic choices of `experiment freespace` on one run: what the robot
// chooses without the test views, beside what the sweep found best on them.
//
// - Cross-validation (model_selection.hpp) over the run's 14 training views,
//   with every classifier and colour space tried, exactly as
//   `autochroma freespace` does by default. Each (classifier, space)'s own
//   best (n, Θ) is read off the run's sweep grid, so it is measured exactly
//   as the best setting on the test views is (directly, every other pixel).
//   The overall winner is also refitted by the trainer and scored through
//   the robot's lookup table.
// - The choices before cross-validation, for comparison: Θ by the best F on
//   4 held-out training views, K by BIC, bins fixed.
#pragma once

#include <string>
#include <vector>

#include "app/freespace_run.hpp"
#include "app/sim/freespace_sweep.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

// One (classifier, space) chosen by cross-validation on one run.
struct ChosenSetting {
  freespace::ClassifierKind kind = freespace::ClassifierKind::kGmm;
  freespace::FeatureSpace space = freespace::FeatureSpace::kNormalizedRgb;
  int n = 0;
  double theta = 0.0;
  double cv_f = 0.0;  // mean F over the folds
  double f = 0.0;     // on the test views, from the sweep grid
};

// A trained model's F on the test views, through the lookup table.
struct TrainedScore {
  std::string what;
  double f = 0.0;  // against the laser's labels
  double f_truth = 0.0;
  double theta = 0.0;
  int n = 0;
};

struct AutomaticChoices {
  std::vector<ChosenSetting> per_setting;  // in sweepSettings() order
  ChosenSetting overall;                   // the winner of all of them
  TrainedScore overall_trained;            // the winner refitted by the trainer
  double selection_cpu_s = 0.0;
  size_t fits = 0;
  std::vector<TrainedScore> before;  // the choices before cross-validation
  std::vector<TrainedScore> after;   // the same settings with bins, K and Θ cross-validated
};

// `grids` is the run's sweep, one per sweepSettings() entry, fitted on all
// 14 training views with `seed`.
base::Expected<AutomaticChoices> automaticChoices(const FreeSpaceRun& run,
                                                  const std::vector<SweepGrid>& grids,
                                                  uint64_t seed);

}  // namespace autochroma::app
