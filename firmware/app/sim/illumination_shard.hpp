// `experiment illumination` in shards (experiment_shard.hpp): its plan
// (schedules then constant-light worlds, seeds 1..N each, and the trial
// settings), the plan as shard settings and back, and a trial as a record:
// every time series the tables and illumination.png are drawn from.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/sim/experiment_setup.hpp"
#include "app/sim/experiment_shard.hpp"
#include "app/sim/illumination_trial.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

struct IlluminationPlan {
  std::vector<std::string> schedules;  // changing-light worlds
  std::vector<std::string> constants;  // constant-light worlds
  int trials = 1;
  IlluminationJob job;                     // the settings every trial shares
  std::vector<std::string> world_digests;  // schedules then constants; sharded runs only
};

// The plan the command line asks for; an error names the bad option.
base::Expected<IlluminationPlan> illuminationPlan(const ExperimentSetup& setup, bool digests);
// Trial i is jobs[i].
std::vector<IlluminationJob> illuminationJobs(const IlluminationPlan& plan,
                                              const std::string& worlds_dir);

std::vector<std::pair<std::string, std::string>> illuminationSettings(const IlluminationPlan& plan);
base::Expected<IlluminationPlan> illuminationPlanFromSettings(
    const std::vector<ShardSetting>& settings);

std::string illuminationRecord(const IlluminationTrial& trial);
// The job's label, seed and kind come from the record; the rest of the job
// from the plan.
base::Expected<IlluminationTrial> parseIlluminationRecord(const std::string& fields);

// One line a trial: its wall-clock time.
std::string illuminationTimingsCsv(const std::vector<IlluminationTrial>& trials);

}  // namespace autochroma::app
