// Running an experiment's trials: each job is one learning run in the
// simulator, judged against its ground truth; --jobs runs them on that many
// threads, each writing its own row, so the tables come out in a fixed order.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "app/sim/experiment_setup.hpp"
#include "app/sim/experiment_tables.hpp"

namespace autochroma::app {

ExperimentRow runJob(const ExperimentJob& job);
// work(0) .. work(count - 1) on that many threads, each index once.
void parallelFor(size_t count, int threads, const std::function<void(size_t)>& work);
std::vector<ExperimentRow> runAll(const std::vector<ExperimentJob>& jobs, int threads);

// A trial that failed (a world that does not load, a scene that does not
// build) is no result: prints how many failed and the first one's reason;
// returns how many.
size_t reportFailures(const std::vector<ExperimentRow>& rows);

// Writes each (path, text); prints the first error and returns false on one.
bool writeAll(const std::vector<std::pair<std::string, std::string>>& files);

// table1, table2, camera-ablation and generalisation, whole or one shard
// (experiment_shard_command.cpp); and `experiment merge PATH... --out DIR`.
int rowExperiment(const std::string& name, const ExperimentSetup& setup);
int mergeExperiment(const std::vector<std::string>& paths, const std::string& out);

int cameraAblationExperiment(const ExperimentSetup& setup);
int generalisationExperiment(const ExperimentSetup& setup);
int illuminationExperiment(const ExperimentSetup& setup);
// The tables and illumination.png from illumination's shards.
int illuminationMerge(const MergedShards& merged, const std::string& out);

}  // namespace autochroma::app
