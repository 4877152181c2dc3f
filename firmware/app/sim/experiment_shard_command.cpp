// The row experiments (table1, table2, camera-ablation, generalisation) run
// whole or as one shard, and `experiment merge`: both end in rowOutputs, so
// a merged run's tables cannot drift from an unsharded run's.
#include <cstdio>
#include <string>
#include <vector>

#include "app/sim/experiment_row_plan.hpp"
#include "app/sim/experiment_row_record.hpp"
#include "app/sim/experiment_runs.hpp"
#include "app/sim/experiment_shard.hpp"
#include "app/sim/freespace_constancy.hpp"
#include "app/sim/freespace_drive_shard.hpp"
#include "app/sim/freespace_experiment.hpp"

namespace autochroma::app {
namespace {

bool writeOutputs(const ExperimentOutputs& outputs, const std::string& out) {
  std::vector<std::pair<std::string, std::string>> files;
  for (const auto& [name, text] : outputs.tables)
    files.emplace_back(out + "/" + name, text);
  files.emplace_back(out + "/" + outputs.timings.first, outputs.timings.second);
  if (!writeAll(files)) return false;
  std::fputs(outputs.markdown.c_str(), stdout);
  return true;
}

}  // namespace

int rowExperiment(const std::string& name, const ExperimentSetup& setup) {
  const auto plan = rowPlan(name, setup, setup.shard.has_value());
  if (!plan) {
    std::fprintf(stderr, "autochroma-lab experiment %s: %s\n", name.c_str(), plan.error().c_str());
    return 2;
  }
  const std::vector<ExperimentJob> all = rowJobs(plan.value(), setup.worlds);
  std::vector<size_t> chosen;
  std::vector<ExperimentJob> jobs;
  for (size_t i = 0; i < all.size(); ++i) {
    if (setup.shard && !inShard(i, *setup.shard)) continue;
    chosen.push_back(i);
    jobs.push_back(all[i]);
  }
  const std::vector<ExperimentRow> rows = runAll(jobs, setup.jobs);
  const size_t failed = reportFailures(rows);
  if (setup.shard) {
    // Failed trials are records too: the merged tables count them as the
    // unsharded run's do.
    std::vector<std::pair<size_t, std::string>> records;
    for (size_t k = 0; k < rows.size(); ++k)
      records.emplace_back(chosen[k], rowRecord(rows[k]));
    const std::string path = setup.out + "/" + shardFileName(name, *setup.shard);
    if (!writeAll({{path, shardFileText(name, rowPlanSettings(plan.value()), *setup.shard,
                                        all.size(), records)}}))
      return 1;
    std::printf("wrote %s: %zu of the plan's %zu trials (shard %d/%d)\n", path.c_str(), rows.size(),
                all.size(), setup.shard->index, setup.shard->count);
    return failed > 0 ? 1 : 0;
  }
  if (failed == rows.size()) return 1;
  if (!writeOutputs(rowOutputs(plan.value(), rows), setup.out)) return 1;
  return failed > 0 ? 1 : 0;
}

int mergeExperiment(const std::vector<std::string>& paths, const std::string& out) {
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "autochroma-lab experiment merge: %s\n", message.c_str());
    return 1;
  };
  const auto files = readShardFiles(paths);
  if (!files) return fail(files.error());
  const auto merged = mergeShards(files.value());
  if (!merged) return fail(merged.error());
  const MergedShards& m = merged.value();
  if (m.experiment == "illumination") return illuminationMerge(m, out);
  if (m.experiment == "freespace") return freeSpaceMerge(m, out);
  if (m.experiment == "freespace-constancy") return freeSpaceConstancyMerge(m, out);
  if (m.experiment == "freespace-drive") return freespaceDriveMerge(m, out);
  if (!isRowExperiment(m.experiment))
    return fail(files.value().front().path + ":2: experiment '" + m.experiment +
                "' has no shards in this build (table1, table2, camera-ablation, "
                "generalisation, illumination, freespace, freespace-constancy and "
                "freespace-drive do)");
  const auto plan = rowPlanFromSettings(m.experiment, m.settings);
  if (!plan) return fail(plan.error());
  // The paths are for messages only: the trials ran elsewhere.
  const std::vector<ExperimentJob> jobs = rowJobs(plan.value(), "worlds");
  if (jobs.size() != m.trials)
    return fail(files.value().front().path + ": the settings plan " + std::to_string(jobs.size()) +
                " trials, the header says " + std::to_string(m.trials));
  std::vector<ExperimentRow> rows;
  for (const ShardRecord& r : m.records) {
    const std::string where = r.path + ":" + std::to_string(r.line) + ": ";
    auto row = parseRowRecord(r.fields);
    if (!row) return fail(where + row.error());
    const ExperimentJob& job = jobs[r.trial];
    const ExperimentJob& got = row.value().job;
    if (got.label != job.label || got.policy != job.policy || got.variant != job.variant ||
        got.seed != job.seed)
      return fail(where + "trial " + std::to_string(r.trial) + " is " + job.label + " " +
                  std::string(learning::modelPolicyName(job.policy)) +
                  (job.variant.empty() ? "" : " " + job.variant) + " seed " +
                  std::to_string(job.seed) + " in the plan, but the record is " + got.label + " " +
                  std::string(learning::modelPolicyName(got.policy)) +
                  (got.variant.empty() ? "" : " " + got.variant) + " seed " +
                  std::to_string(got.seed));
    row.value().job = job;
    rows.push_back(std::move(row).value());
  }
  std::printf("merged %zu shards of %s: %zu trials\n", files.value().size(), m.experiment.c_str(),
              rows.size());
  const size_t failed = reportFailures(rows);
  if (failed == rows.size()) return 1;
  if (!writeOutputs(rowOutputs(plan.value(), rows), out)) return 1;
  return failed > 0 ? 1 : 0;
}

}  // namespace autochroma::app
