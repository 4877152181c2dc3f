// `autochroma-lab experiment freespace-constancy` (issue 28, item 3): colour
// constancy against the paper's colour spaces under a lamp colour that
// changes between the training half and the test half of the route
// (freespace_constancy_trial.hpp for one trial, freespace_constancy_tables.hpp
// for the tables). Seeds 101 .. 100 + N: seeds 1-3 were used while the
// constancy and the world were being made, so the figures come from others.
// Writes DIR/freespace-constancy.md, .csv and .png (one test view classified
// in nRGB, gray-world and white-patch). With --shard, the shard file and,
// from the shard with the first seed, the picture beside it.
#pragma once

#include <string>

#include "app/sim/experiment_runs.hpp"

namespace autochroma::app {

int freeSpaceConstancyExperiment(const ExperimentSetup& setup);
// The tables and the picture (a side file of the shard that ran the first
// seed, checked by size and CRC-32) from freespace-constancy's shards.
int freeSpaceConstancyMerge(const MergedShards& merged, const std::string& out);

}  // namespace autochroma::app
