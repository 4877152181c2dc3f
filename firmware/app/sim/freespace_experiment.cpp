#include "app/sim/freespace_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "app/sim/experiment_row_plan.hpp"
#include "app/sim/freespace_automatic.hpp"
#include "app/sim/freespace_automatic_tables.hpp"
#include "app/sim/freespace_plots.hpp"
#include "app/sim/freespace_shard.hpp"
#include "app/sim/freespace_sweep.hpp"
#include "app/sim/sim_freespace_run.hpp"
#include "base/atomic_file.hpp"
#include "freespace/laser_labeler.hpp"
#include "vision/image_io.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

// The two mazes in the paper's order: Map 1, Map 2.
constexpr const char* kMazes[] = {"maze-normal", "maze-colored"};

// The automatic choices' grids and options were tuned on seeds 1-6 of both
// mazes; the runs reported here start well clear of them.
constexpr uint64_t kFirstReportedSeed = 101;

using TrialResult = FreeSpaceTrialResult;

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char s[128];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}

TrialResult runTrial(const world::World& world, int maze, uint64_t seed) {
  TrialResult r;
  r.maze = maze;
  r.seed = seed;
  FreeSpaceRunOptions options;
  options.seed = seed;
  options.max_attempts = 1;  // the views are what counts here, not the default model
  auto run = runFreeSpace(world, options);
  if (!run) {
    r.error = run.error();
    return r;
  }
  const FreeSpaceRun& fr = run.value();
  r.wall_s = fr.wall_time_s;
  if (fr.test.empty() || fr.train.empty()) {
    r.error = "no views: " + fr.error;
    return r;
  }
  r.label_f = fr.label_quality.truth.f();
  // The paper trains on all 14 training images: the held-out ones join them.
  std::vector<freespace::LabelledView> train = fr.train;
  train.insert(train.end(), fr.held_out.begin(), fr.held_out.end());
  const freespace::LabelledPixels test = testPixels(fr.test, fr.valid);
  const std::vector<freespace::Rgb> free =
      freespace::pixelsLabelled(train, fr.valid, freespace::kFree, 100000);
  for (const SweepSetting& setting : sweepSettings()) {
    auto grid = sweep(setting, free, test, seed);
    if (!grid) {
      r.error = grid.error();
      return r;
    }
    r.grids.push_back(std::move(grid).value());
  }
  auto choices = automaticChoices(fr, r.grids, seed);
  if (!choices) {
    r.error = choices.error();
    return r;
  }
  r.choices = std::move(choices).value();
  r.ok = true;
  return r;
}

struct Best {
  double mean = 0.0, sd = 0.0;
  int n = 0;
  double theta = 0.0;
  size_t parameters = 0;
};

// Mean F over runs per (n, Θ) of setting `s` in maze `m`, and the best cell.
Best best(const std::vector<TrialResult>& trials, int m, size_t s, HeatMap* map) {
  std::vector<const SweepGrid*> grids;
  for (const TrialResult& t : trials)
    if (t.ok && t.maze == m) grids.push_back(&t.grids[s]);
  Best b;
  if (grids.empty()) return b;
  const SweepGrid& g0 = *grids[0];
  if (map != nullptr) {
    map->ns = g0.ns;
    map->thetas = g0.thetas;
    map->f.assign(g0.ns.size(), std::vector<double>(g0.thetas.size(), 0.0));
  }
  b.mean = -1;
  for (size_t i = 0; i < g0.ns.size(); ++i) {
    for (size_t j = 0; j < g0.thetas.size(); ++j) {
      double sum = 0, sum2 = 0;
      for (const SweepGrid* g : grids) {
        sum += g->f[i][j];
        sum2 += g->f[i][j] * g->f[i][j];
      }
      const double n = static_cast<double>(grids.size());
      const double mean = sum / n;
      if (map != nullptr) map->f[i][j] = mean;
      if (mean > b.mean) {
        b.mean = mean;
        b.sd = n > 1 ? std::sqrt(std::max(0.0, (sum2 - n * mean * mean) / (n - 1))) : 0.0;
        b.n = g0.ns[i];
        b.theta = g0.thetas[j];
        b.parameters = g0.parameters[i];
      }
    }
  }
  return b;
}

std::string cell(const Best& b, bool histogram) {
  if (b.mean < 0) return "n/a";
  char s[96];
  if (histogram)
    std::snprintf(s, sizeof s, "**%.3f** ± %.2e {%d³, %.2g}", b.mean, b.sd, b.n, b.theta);
  else
    std::snprintf(s, sizeof s, "**%.3f** ± %.2e {%d, %.2g}", b.mean, b.sd, b.n, b.theta);
  return s;
}

base::Status writeText(const std::string& path, const std::string& text) {
  return base::writeFileAtomically(
      path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

// The tables and heat maps from every trial of the plan, in order: the
// unsharded run and the merge both end here.
int freeSpaceOutputs(const std::vector<TrialResult>& results, int trials, const std::string& out);

}  // namespace

int freeSpaceExperiment(const std::string& worlds_dir, const std::string& out, int trials, int jobs,
                        const std::optional<ShardSpec>& shard) {
  std::vector<world::World> worlds;
  for (const char* maze : kMazes) {
    auto w = planning::loadWorld(worlds_dir + "/" + maze + ".textproto");
    if (!w) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", w.error().c_str());
      return 1;
    }
    worlds.push_back(std::move(w).value());
  }
  struct Job {
    int maze;
    uint64_t seed;
  };
  std::vector<Job> list;
  for (int m = 0; m < 2; ++m)
    for (int t = 0; t < trials; ++t)
      list.push_back({m, kFirstReportedSeed + static_cast<uint64_t>(t)});
  // A shard runs the plan's trials of its index modulo N.
  const size_t planned = list.size();
  std::vector<size_t> chosen;
  for (size_t i = 0; i < planned; ++i)
    if (!shard || inShard(i, *shard)) chosen.push_back(i);
  std::vector<Job> subset;
  for (size_t i : chosen)
    subset.push_back(list[i]);
  list = subset;
  std::vector<TrialResult> results(list.size());
  std::atomic<size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (size_t i = next++; i < list.size(); i = next++) {
      results[i] = runTrial(worlds[static_cast<size_t>(list[i].maze)], list[i].maze, list[i].seed);
      const std::lock_guard<std::mutex> lock(print);
      const TrialResult& r = results[i];
      std::printf(
          "[%zu/%zu] %-12s seed %-3llu %s\n", i + 1, list.size(), kMazes[r.maze],
          static_cast<unsigned long long>(r.seed),
          r.ok
              ? fmt("swept, laser labels F %.3f vs truth, %.1f s wall", r.label_f, r.wall_s).c_str()
              : ("error: " + r.error).c_str());
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, jobs); ++t)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();

  if (shard) {
    std::vector<std::pair<size_t, std::string>> records;
    size_t failed = 0;
    for (size_t k = 0; k < results.size(); ++k) {
      records.emplace_back(chosen[k], freeSpaceRecord(results[k]));
      failed += results[k].ok ? 0 : 1;
    }
    std::vector<std::string> names, digests;
    for (const char* maze : kMazes) {
      names.emplace_back(maze);
      digests.push_back(worldDigest(worlds_dir + "/" + maze + ".textproto"));
    }
    const std::string path = out + "/" + shardFileName("freespace", *shard);
    const std::string text =
        shardFileText("freespace", freeSpaceSettings(trials, kFirstReportedSeed, names, digests),
                      *shard, planned, records);
    if (auto st = writeText(path, text); !st) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", st.error().c_str());
      return 1;
    }
    std::printf("wrote %s: %zu of the plan's %zu trials (shard %d/%d)\n", path.c_str(),
                results.size(), planned, shard->index, shard->count);
    return failed > 0 ? 1 : 0;
  }
  return freeSpaceOutputs(results, trials, out);
}

int freeSpaceMerge(const MergedShards& merged, const std::string& out) {
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "autochroma-lab experiment merge: %s\n", message.c_str());
    return 1;
  };
  const std::vector<std::string> names(std::begin(kMazes), std::end(kMazes));
  const auto trials = freeSpaceTrialsFromSettings(merged.settings, kFirstReportedSeed, names);
  if (!trials) return fail(trials.error());
  if (merged.trials != 2 * static_cast<size_t>(trials.value()))
    return fail("the settings plan " + std::to_string(2 * trials.value()) +
                " trials, the shards' header says " + std::to_string(merged.trials));
  std::vector<TrialResult> results;
  for (const ShardRecord& r : merged.records) {
    const std::string where = r.path + ":" + std::to_string(r.line) + ": ";
    auto trial = parseFreeSpaceRecord(r.fields);
    if (!trial) return fail(where + trial.error());
    const int maze = static_cast<int>(r.trial / static_cast<size_t>(trials.value()));
    const uint64_t seed = kFirstReportedSeed + r.trial % static_cast<size_t>(trials.value());
    if (trial.value().maze != maze || trial.value().seed != seed)
      return fail(where + "trial " + std::to_string(r.trial) + " is " + kMazes[maze] + " seed " +
                  std::to_string(seed) + " in the plan, but the record is maze " +
                  std::to_string(trial.value().maze) + " seed " +
                  std::to_string(trial.value().seed));
    if (trial.value().ok && trial.value().grids.size() != sweepSettings().size())
      return fail(where + std::to_string(trial.value().grids.size()) + " grids, not " +
                  std::to_string(sweepSettings().size()));
    results.push_back(std::move(trial).value());
  }
  std::printf("merged the shards of freespace: %zu trials\n", results.size());
  return freeSpaceOutputs(results, trials.value(), out);
}

namespace {

int freeSpaceOutputs(const std::vector<TrialResult>& results, int trials, const std::string& out) {
  // No trial ran: there is no result to tabulate, only the reason.
  const auto first_failure =
      std::find_if(results.begin(), results.end(), [](const TrialResult& r) { return !r.ok; });
  if (std::none_of(results.begin(), results.end(), [](const TrialResult& r) { return r.ok; })) {
    std::fprintf(stderr, "autochroma-lab experiment: %zu of %zu trials failed; the first: %s\n",
                 results.size(), results.size(),
                 first_failure != results.end() ? first_failure->error.c_str() : "none ran");
    return 1;
  }
  const std::vector<SweepSetting> settings = sweepSettings();
  std::string md = "# Free space in a bird-eye view (seed 001), reproduced\n\n";
  md += "Best mean F (eq. 11) over " + std::to_string(trials) + " runs per maze (seeds " +
        std::to_string(kFirstReportedSeed) + "–" +
        std::to_string(kFirstReportedSeed + static_cast<uint64_t>(trials) - 1) +
        "; the automatic choices were tuned on seeds 1–6), each with 14 training and 14 test "
        "views, against the laser's labels; ± the sd over runs; {n, Θ} where the mean peaks. "
        "Paper in brackets.\n\n";
  const char* paper_gmm[2][2] = {{"0.867 {1, 0.025}", "0.896 {1, 0.03}"},
                                 {"0.445 {6, 0.008}", "0.291 {7, 0.00004}"}};
  const char* paper_hist[2][2] = {{"0.858 {12³, 0.003}", "0.890 {7³, 0.007}"},
                                  {"0.704 {22³, 0.001}", "0.323 {40³, 0.007}"}};
  std::string csv = "maze,classifier,space,best_mean_f,sd,n,theta,parameters\n";
  for (int table = 0; table < 2; ++table) {
    const bool histogram = table == 1;
    md += histogram ? "## Table 2: HIST\n\n" : "## Table 1: GMM\n\n";
    md += "| F ± σ {n, Θ} | Standard RGB | Normalized RGB | Hue-saturation (extra) |\n";
    md += "|---|---|---|---|\n";
    for (int m = 0; m < 2; ++m) {
      md += m == 0 ? "| Map 1 Normal Maze |" : "| Map 2 Colored Maze |";
      for (int space = 0; space < 3; ++space) {
        const size_t s = static_cast<size_t>(table * 3 + space);
        const Best b = best(results, m, s, nullptr);
        md += " " + cell(b, histogram);
        if (space < 2)
          md += std::string(" [") + (histogram ? paper_hist[m][space] : paper_gmm[m][space]) + "]";
        md += " |";
        csv += std::string(kMazes[m]) + "," + freespace::name(settings[s].kind) + "," +
               std::string(freespace::name(settings[s].space)) + "," +
               fmt("%.4f,%.4f", b.mean, b.sd) + "," + std::to_string(b.n) + "," +
               fmt("%.3g", b.theta) + "," + std::to_string(b.parameters) + "\n";
      }
      md += "\n";
    }
    md += "\n";
  }
  // The automatic choices beside the best settings.
  std::vector<std::vector<OracleCell>> oracle(2);
  for (int m = 0; m < 2; ++m) {
    for (size_t s = 0; s < settings.size(); ++s) {
      const Best b = best(results, m, s, nullptr);
      oracle[static_cast<size_t>(m)].push_back({b.mean, b.sd, b.n, b.theta});
    }
  }
  std::vector<AutomaticRun> automatic_runs;
  for (const TrialResult& r : results)
    if (r.ok) automatic_runs.push_back({r.maze, &r.choices});
  const AutomaticTables automatic =
      automaticTables(automatic_runs, oracle, {"Map 1 normal", "Map 2 coloured"}, false);
  md += automatic.markdown;
  double label_f[2] = {0, 0};
  int label_n[2] = {0, 0};
  int failed = 0;
  for (const TrialResult& r : results) {
    if (!r.ok) {
      ++failed;
      continue;
    }
    label_f[r.maze] += r.label_f;
    ++label_n[r.maze];
  }
  md += "\nThe laser's labels themselves against ground truth: F " +
        fmt("%.3f (Map 1), %.3f (Map 2).", label_f[0] / std::max(1, label_n[0]),
            label_f[1] / std::max(1, label_n[1])) +
        (failed > 0 ? " " + std::to_string(failed) + " run(s) failed." : "") + "\n\n";
  md +=
      "Plots: `freespace-<maze>-<classifier>.png`, mean F over log Θ (across) and n (up), one "
      "panel per colour space.\n";

  for (int m = 0; m < 2; ++m) {
    for (int table = 0; table < 2; ++table) {
      std::vector<vision::RgbImage> panels;
      for (int space = 0; space < 3; ++space) {
        const size_t s = static_cast<size_t>(table * 3 + space);
        HeatMap map;
        best(results, m, s, &map);
        if (map.ns.empty()) continue;
        map.title = std::string(kMazes[m]) + " " + freespace::name(settings[s].kind) + " " +
                    std::string(freespace::name(settings[s].space));
        map.n_label = table == 1 ? "bins" : "K";
        panels.push_back(drawHeatMap(map));
      }
      if (panels.empty()) continue;
      const std::string path =
          out + "/freespace-" + kMazes[m] + "-" + (table == 1 ? "hist" : "gmm") + ".png";
      if (auto s = vision::writePng(panelRow(panels), path); !s)
        std::fprintf(stderr, "autochroma-lab experiment: %s\n", s.error().c_str());
    }
  }
  for (const auto& [path, text] :
       {std::pair{out + "/freespace.md", md}, std::pair{out + "/freespace.csv", csv},
        std::pair{out + "/freespace-automatic.csv", automatic.csv},
        std::pair{out + "/freespace-timings.csv",
                  freeSpaceTimingsCsv(results, {std::begin(kMazes), std::end(kMazes)})}}) {
    if (auto s = writeText(path, text); !s) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", s.error().c_str());
      return 1;
    }
  }
  std::fputs(md.c_str(), stdout);
  std::printf("wrote %s/freespace.md, freespace.csv, freespace-automatic.csv and freespace-*.png\n",
              out.c_str());
  if (failed > 0)
    std::fprintf(stderr, "autochroma-lab experiment: %d of %zu trials failed; the first: %s\n",
                 failed, results.size(), first_failure->error.c_str());
  return failed == 0 ? 0 : 1;
}

}  // namespace

}  // namespace autochroma::app
