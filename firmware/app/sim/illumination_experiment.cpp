// `autochroma-lab experiment illumination` (issue 27): schedules x seeds.
// Each changing-light world (a base world with a lighting schedule) is
// learnt under its own light, the schedule started after learning, and the
// robot's detection, relearning and localisation judged (illumination_tables.hpp).
// The base worlds under constant light measure false alarms.
#include <algorithm>
#include <cstdio>
#include <mutex>
#include <string>
#include <vector>

#include "app/sim/experiment_runs.hpp"
#include "app/sim/illumination_plot.hpp"
#include "app/sim/illumination_shard.hpp"
#include "app/sim/illumination_tables.hpp"
#include "app/sim/run_report.hpp"
#include "vision/image_io.hpp"

namespace autochroma::app {
namespace {

std::string describe(const IlluminationTrial& t) {
  if (!t.ok) return "error: " + t.error;
  std::string s = fmt("learnt by %.0f s, ", t.learning_done_s);
  if (t.job.changing) {
    const ChangeFigures f = changeFigures(t);
    s += fmt("drop %.1f pts, ", f.drop_points) + (f.triggered ? "triggered" : "not triggered");
    if (f.detection_s >= 0) s += fmt(", detected in %.1f s", f.detection_s);
    s += fmt(", recovered %.1f %% of GT %.1f %%", 100 * f.recovered, 100 * f.gt_after);
    s += f.recover_s >= 0 ? fmt(" after %.0f s", f.recover_s) : std::string(", never stayed");
  } else {
    const ConstantFigures f = constantFigures(t);
    s += fmt("%.1f min operating, ", f.operating_s / 60) + std::to_string(f.alarms) + " alarms, " +
         std::to_string(f.relearnings) + " relearnings";
  }
  return s + fmt(" (%.0f s wall)", t.wall_s);
}

// The tables and the picture from every trial of the plan, in order: the
// unsharded run and the merge both end here.
int illuminationOutputs(const std::vector<IlluminationTrial>& trials, const std::string& out) {
  std::vector<std::string> schedules;
  for (const IlluminationTrial& t : trials)
    if (t.job.changing &&
        std::find(schedules.begin(), schedules.end(), t.job.label) == schedules.end())
      schedules.push_back(t.job.label);
  std::vector<IlluminationTrial> changed, constant;
  std::vector<const IlluminationTrial*> plotted;
  size_t failed = 0;
  for (const IlluminationTrial& t : trials) {
    failed += t.ok ? 0 : 1;
    (t.job.changing ? changed : constant).push_back(t);
  }
  for (const std::string& w : schedules) {
    for (const IlluminationTrial& t : changed) {
      if (t.job.label == w && t.ok) {
        plotted.push_back(&t);
        break;
      }
    }
  }
  if (failed > 0) {
    for (const IlluminationTrial& t : trials) {
      if (t.ok) continue;
      std::fprintf(stderr,
                   "autochroma-lab experiment: %zu of %zu trials failed; the first: %s: %s\n",
                   failed, trials.size(), t.job.world_path.c_str(), t.error.c_str());
      break;
    }
    if (failed == trials.size()) return 1;
  }
  const auto [md, csv] = illuminationTables(changed, constant);
  if (!writeAll({{out + "/illumination.md", md},
                 {out + "/illumination.csv", csv},
                 {out + "/illumination-timings.csv", illuminationTimingsCsv(trials)}}))
    return 1;
  if (!plotted.empty()) {
    if (const auto st = vision::writePng(drawAccuracyOverTime(plotted), out + "/illumination.png");
        !st) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", st.error().c_str());
      return 1;
    }
  }
  std::fputs(md.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

}  // namespace

int illuminationExperiment(const ExperimentSetup& setup) {
  const auto plan = illuminationPlan(setup, setup.shard.has_value());
  if (!plan) {
    std::fprintf(stderr, "autochroma-lab experiment illumination: %s\n", plan.error().c_str());
    return 2;
  }
  const std::vector<IlluminationJob> all = illuminationJobs(plan.value(), setup.worlds);
  std::vector<size_t> chosen;
  for (size_t i = 0; i < all.size(); ++i)
    if (!setup.shard || inShard(i, *setup.shard)) chosen.push_back(i);
  std::vector<IlluminationTrial> trials(chosen.size());
  std::mutex print;
  parallelFor(chosen.size(), setup.jobs, [&](size_t k) {
    const IlluminationJob& job = all[chosen[k]];
    trials[k] = runIlluminationTrial(job);
    const std::lock_guard<std::mutex> lock(print);
    std::printf("[%zu/%zu] %-20s seed %-3llu %s\n", k + 1, chosen.size(), job.label.c_str(),
                static_cast<unsigned long long>(job.seed), describe(trials[k]).c_str());
    std::fflush(stdout);
  });
  if (setup.shard) {
    std::vector<std::pair<size_t, std::string>> records;
    size_t failed = 0;
    for (size_t k = 0; k < trials.size(); ++k) {
      records.emplace_back(chosen[k], illuminationRecord(trials[k]));
      failed += trials[k].ok ? 0 : 1;
    }
    const std::string path = setup.out + "/" + shardFileName("illumination", *setup.shard);
    if (!writeAll({{path, shardFileText("illumination", illuminationSettings(plan.value()),
                                        *setup.shard, all.size(), records)}}))
      return 1;
    std::printf("wrote %s: %zu of the plan's %zu trials (shard %d/%d)\n", path.c_str(),
                trials.size(), all.size(), setup.shard->index, setup.shard->count);
    if (failed > 0)
      std::fprintf(stderr, "autochroma-lab experiment: %zu of %zu trials failed\n", failed,
                   trials.size());
    return failed > 0 ? 1 : 0;
  }
  return illuminationOutputs(trials, setup.out);
}

int illuminationMerge(const MergedShards& merged, const std::string& out) {
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "autochroma-lab experiment merge: %s\n", message.c_str());
    return 1;
  };
  const auto plan = illuminationPlanFromSettings(merged.settings);
  if (!plan) return fail(plan.error());
  const std::vector<IlluminationJob> jobs = illuminationJobs(plan.value(), "worlds");
  if (jobs.size() != merged.trials)
    return fail("the settings plan " + std::to_string(jobs.size()) +
                " trials, the shards' header says " + std::to_string(merged.trials));
  std::vector<IlluminationTrial> trials;
  for (const ShardRecord& r : merged.records) {
    const std::string where = r.path + ":" + std::to_string(r.line) + ": ";
    auto trial = parseIlluminationRecord(r.fields);
    if (!trial) return fail(where + trial.error());
    const IlluminationJob& job = jobs[r.trial];
    const IlluminationJob& got = trial.value().job;
    if (got.label != job.label || got.seed != job.seed || got.changing != job.changing)
      return fail(where + "trial " + std::to_string(r.trial) + " is " + job.label + " seed " +
                  std::to_string(job.seed) + " in the plan, but the record is " + got.label +
                  " seed " + std::to_string(got.seed));
    trial.value().job = job;
    trials.push_back(std::move(trial).value());
  }
  std::printf("merged the shards of illumination: %zu trials\n", trials.size());
  return illuminationOutputs(trials, out);
}

}  // namespace autochroma::app
