// `experiment freespace` in shards (experiment_shard.hpp): one trial's
// results (its sweep grids and automatic choices, everything the tables and
// the heat maps are made of) as a record, and the plan (both mazes x seeds
// from 101) as shard settings.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "app/sim/experiment_shard.hpp"
#include "app/sim/freespace_automatic.hpp"
#include "app/sim/freespace_sweep.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

struct FreeSpaceTrialResult {
  int maze = 0;
  uint64_t seed = 0;
  bool ok = false;
  std::string error;
  double wall_s = 0.0;
  std::vector<SweepGrid> grids;  // one per sweepSettings()
  AutomaticChoices choices;
  double label_f = 0.0;  // the laser's labels against ground truth
};

std::string freeSpaceRecord(const FreeSpaceTrialResult& trial);
base::Expected<FreeSpaceTrialResult> parseFreeSpaceRecord(const std::string& fields);

// The plan's settings: the trial count, the first seed and the mazes'
// digests (given in maze order; empty for an unsharded run).
std::vector<std::pair<std::string, std::string>> freeSpaceSettings(
    int trials, uint64_t first_seed, const std::vector<std::string>& maze_names,
    const std::vector<std::string>& digests);
// The trial count back; errors name the file and line.
base::Expected<int> freeSpaceTrialsFromSettings(const std::vector<ShardSetting>& settings,
                                                uint64_t first_seed,
                                                const std::vector<std::string>& maze_names);

// One line a trial: wall-clock time and the selection's CPU time.
std::string freeSpaceTimingsCsv(const std::vector<FreeSpaceTrialResult>& trials,
                                const std::vector<std::string>& maze_names);

}  // namespace autochroma::app
