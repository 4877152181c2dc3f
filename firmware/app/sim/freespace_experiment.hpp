// `autochroma experiment freespace`: seed 001's study (section 3). Both mazes
// x trials; each trial drives its maze with its own seed and keeps 14 training
// and 14 test views; on them every setting is swept (freespace_sweep.hpp).
// Writes the paper's Table 1 (GMM) and Table 2 (histogram), the best mean F
// over the runs with its sd and {n, Θ}, heat maps of mean F over log Θ and
// log n, and the automatic choices (K by BIC, Θ on held-out views, the
// obstacle model) beside them.
#pragma once

#include <optional>
#include <string>

#include "app/sim/experiment_shard.hpp"

namespace autochroma::app {

// `shard`: run only that shard's trials and write its shard file instead of
// the tables (experiment_shard.hpp).
int freeSpaceExperiment(const std::string& worlds_dir, const std::string& out, int trials, int jobs,
                        const std::optional<ShardSpec>& shard = std::nullopt);
// The tables and heat maps from freespace's shards.
int freeSpaceMerge(const MergedShards& merged, const std::string& out);

}  // namespace autochroma::app
