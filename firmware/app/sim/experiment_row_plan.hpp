// The plan of the experiments whose trials are learning runs judged into an
// ExperimentRow: table1, table2, camera-ablation and generalisation. A plan
// is what the command line chose (worlds or configurations, models, camera
// variants, test lights, trials, the learning time limit); its trials come
// from it in a fixed order, world by world, model by model, variant by
// variant, seed 1..N. A shard file's settings are the plan, so that merge
// gets the same plan back, and the tables, whether from one run or from
// merged shards, come out of one function, rowOutputs.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/sim/experiment_setup.hpp"
#include "app/sim/experiment_shard.hpp"
#include "app/sim/experiment_tables.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

struct RowPlan {
  std::string experiment;
  std::vector<std::string> worlds;  // world or configuration names, in the tables' order
  std::vector<learning::ModelPolicy> policies;
  std::vector<std::string> variants;  // camera-ablation's cameras; empty for the others
  std::vector<TestLight> lights;      // generalisation's; empty for the others
  int trials = 1;
  double max_sim_time_s = 900.0;
  // Per world: "crc32 XXXXXXXX" of the world as loaded (a configuration with
  // its base), so that shards run on trees whose worlds differ do not merge.
  // Filled for sharded runs only.
  std::vector<std::string> world_digests;
};

bool isRowExperiment(const std::string& experiment);

// "crc32 XXXXXXXX" of the world or configuration at `path` as loaded (a
// configuration with its base), or "unloadable".
std::string worldDigest(const std::string& path);

// The plan the command line asks for; an error names the bad option.
// `digests`: also read every world for its digest.
base::Expected<RowPlan> rowPlan(const std::string& experiment, const ExperimentSetup& setup,
                                bool digests);

// Every trial of the plan, in order: trial i is jobs[i].
std::vector<ExperimentJob> rowJobs(const RowPlan& plan, const std::string& worlds_dir);

// The plan as shard settings, and back (errors name the file and line).
std::vector<std::pair<std::string, std::string>> rowPlanSettings(const RowPlan& plan);
base::Expected<RowPlan> rowPlanFromSettings(const std::string& experiment,
                                            const std::vector<ShardSetting>& settings);

struct ExperimentOutputs {
  std::vector<std::pair<std::string, std::string>> tables;  // (file name, text)
  std::string markdown;                                     // printed at the end
  // Wall-clock time per trial: differs between any two runs, so it is kept
  // out of the tables, which are byte for byte the same for the same plan.
  std::pair<std::string, std::string> timings;
};

// The tables of `rows`, one per trial of the plan in order.
ExperimentOutputs rowOutputs(const RowPlan& plan, const std::vector<ExperimentRow>& rows);

}  // namespace autochroma::app
