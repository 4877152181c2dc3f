// `autochroma-lab experiment table1|table2`: the paper's two tables, reproduced in
// the simulator (seed 000, Experimental Setup and Results).
//   table1: accuracy (mean ± sd over seeds) and storage of AllGauss, AllHist
//           and GaussHist in the lab and the two corridors.
//   table2: planning success and localisation error with the learnt map over
//           every planning configuration (worlds/configs) x trials: worst,
//           best and average rows.
// Runs are independent, so --jobs runs them on that many threads; each writes
// its own row, and the tables are put together at the end in a fixed order.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/data_path.hpp"
#include "app/sim/evaluation.hpp"
#include "app/sim/experiment_tables.hpp"
#include "app/sim/freespace_experiment.hpp"
#include "app/sim/localization_test.hpp"
#include "app/sim/run_report.hpp"
#include "app/sim/sim_learning_run.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma-lab experiment table1|table2|freespace [--out DIR] [--trials N]
                                 [--jobs N] [--worlds DIR]

table1  AllGauss, AllHist and GaussHist in lab, corridor1 and corridor2:
        accuracy as mean ± sd over N seeds (default 5), and storage.
table2  GaussHist over every planning configuration in DIR/configs (default
        worlds/configs) x N trials (default 10): planning success and
        localisation error with the learnt map; worst, best and average.
freespace  seed 001 in maze-normal and maze-colored x N runs (default 20),
        each with 14 training and 14 test views: both classifiers in RGB,
        normalised RGB and hue-saturation, swept over bins or components and
        log Θ; the paper's Tables 1 and 2 and heat maps of F.
Writes DIR (default out/experiments)/table1.{md,csv}, table2.{md,csv} or
freespace.{md,csv} and freespace-*.png, and runs.csv with one row per run.
)";

ExperimentRow runJob(const ExperimentJob& job) {
  ExperimentRow row;
  row.job = job;
  const auto world = planning::loadWorldOrConfig(job.world_path);
  if (!world) {
    row.error = world.error();
    return row;
  }
  RunOptions options;
  options.policy = job.policy;
  options.seed = job.seed;
  auto ran = runLearningInSim(world.value(), options);
  if (!ran) {
    row.error = ran.error();
    return row;
  }
  const SimRunResult& run = ran.value();
  const auto scene = sim::buildScene(world.value());
  if (!scene) {
    row.error = scene.error();
    return row;
  }
  sim::Renderer renderer(scene.value(), planning::cameraIntrinsics(world.value()));
  row.accuracy = segmentationAccuracy(*run.map, renderer, testViews(world.value()),
                                      planning::cameraHeight(world.value()), job.seed + 1000)
                     .accuracy;
  row.storage = totalStorage(run);
  row.finished = run.finished;
  row.planning_success = planningSuccess(world.value(), run);
  if (job.localize) {
    row.loc = localizationTest(world.value(), *run.map, run.true_pose, run.believed_pose,
                               job.seed + 3000);
    // As `autochroma run` does: the same seeds, so the two differ by the map alone.
    const auto baseline = groundTruthMap(world.value(), renderer, job.seed + 2000);
    row.baseline_loc = localizationTest(world.value(), *baseline, run.true_pose, run.believed_pose,
                                        job.seed + 3000);
  }
  row.sim_time_s = run.sim_time_s;
  row.wall_time_s = run.wall_time_s;
  row.ok = true;
  return row;
}

std::vector<ExperimentRow> runAll(const std::vector<ExperimentJob>& jobs, int threads) {
  std::vector<ExperimentRow> rows(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      rows[i] = runJob(jobs[i]);
      const std::lock_guard<std::mutex> lock(print);
      const ExperimentRow& r = rows[i];
      std::string what = "error: " + r.error;
      if (r.ok) {
        what = fmt("accuracy %.2f %%, %.0f B, %.0f s robot, %.1f s wall", 100 * r.accuracy,
                   static_cast<double>(r.storage), r.sim_time_s, r.wall_time_s);
        what += r.planning_success ? ", planning success" : ", planning failure";
        if (r.loc.ran)
          what +=
              fmt(", localisation %.1f/%.1f cm %.1f deg", r.loc.x_cm, r.loc.y_cm, r.loc.theta_deg);
      }
      std::printf("[%zu/%zu] %-14s %-9s seed %-3llu %s\n", i + 1, jobs.size(), r.job.label.c_str(),
                  std::string(learning::modelPolicyName(r.job.policy)).c_str(),
                  static_cast<unsigned long long>(r.job.seed), what.c_str());
      std::fflush(stdout);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();
  return rows;
}

// A trial that failed (a world that does not load, a scene that does not
// build) is no result: the tables are written only when some trial ran, and
// any failure makes the command fail. Prints how many failed and the first
// one's reason; returns how many.
size_t reportFailures(const std::vector<ExperimentRow>& rows) {
  size_t failed = 0;
  const ExperimentRow* first = nullptr;
  for (const ExperimentRow& r : rows) {
    if (r.ok) continue;
    ++failed;
    if (first == nullptr) first = &r;
  }
  if (failed > 0)
    std::fprintf(stderr, "autochroma-lab experiment: %zu of %zu trials failed; the first: %s: %s\n",
                 failed, rows.size(), first->job.world_path.c_str(), first->error.c_str());
  return failed;
}

int table1(const std::string& worlds, const std::string& out, int trials, int jobs) {
  std::vector<ExperimentJob> list;
  const char* names[] = {"lab", "corridor1", "corridor2"};
  const learning::ModelPolicy policies[] = {learning::ModelPolicy::kAllGauss,
                                            learning::ModelPolicy::kAllHist,
                                            learning::ModelPolicy::kGaussHist};
  for (const char* w : names) {
    for (learning::ModelPolicy p : policies) {
      for (int s = 1; s <= trials; ++s)
        list.push_back({worlds + "/" + w + ".textproto", w, p, static_cast<uint64_t>(s), false});
    }
  }
  const std::vector<ExperimentRow> rows = runAll(list, jobs);
  const size_t failed = reportFailures(rows);
  if (failed == rows.size()) return 1;
  const auto [md, csv] = table1Tables({std::begin(names), std::end(names)},
                                      {std::begin(policies), std::end(policies)}, rows, trials);
  for (const auto& [path, text] :
       {std::pair{out + "/table1.md", md}, std::pair{out + "/table1.csv", csv},
        std::pair{out + "/table1-runs.csv", runsCsv(rows)}}) {
    if (const auto st = writeText(path, text); !st) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", st.error().c_str());
      return 1;
    }
  }
  std::fputs(md.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

int table2(const std::string& worlds, const std::string& out, int trials, int jobs) {
  std::vector<std::string> configs;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(worlds + "/configs", ec)) {
    if (e.path().extension() == ".textproto") configs.push_back(e.path().string());
  }
  if (ec || configs.empty()) {
    std::fprintf(stderr, "autochroma-lab experiment: %s/configs: no configurations found\n",
                 worlds.c_str());
    return 1;
  }
  std::sort(configs.begin(), configs.end());
  std::vector<ExperimentJob> list;
  for (const std::string& c : configs) {
    for (int s = 1; s <= trials; ++s) {
      list.push_back({c, std::filesystem::path(c).stem().string(),
                      learning::ModelPolicy::kGaussHist, static_cast<uint64_t>(s), true});
    }
  }
  const std::vector<ExperimentRow> rows = runAll(list, jobs);
  const size_t failed = reportFailures(rows);
  if (failed == rows.size()) return 1;
  std::vector<std::string> names;
  for (const std::string& c : configs)
    names.push_back(std::filesystem::path(c).stem().string());
  const auto [md, csv] = table2Tables(names, rows, trials);
  for (const auto& [path, text] :
       {std::pair{out + "/table2.md", md}, std::pair{out + "/table2.csv", csv},
        std::pair{out + "/table2-runs.csv", runsCsv(rows)}}) {
    if (const auto st = writeText(path, text); !st) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", st.error().c_str());
      return 1;
    }
  }
  std::fputs(md.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

}  // namespace

int experimentCommand(int argc, char** argv) {
  const CommandLine cli("autochroma-lab experiment", kHelp);
  int exit_code = 0;
  const auto parsed = cli.parse(argc, argv, {{"out", "trials", "jobs", "worlds"}, {}}, &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.positional.empty()) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  const std::string table = args.positional[0];
  if (table != "table1" && table != "table2" && table != "freespace") {
    std::fprintf(stderr, "autochroma-lab experiment: '%s' is not table1, table2 or freespace\n",
                 table.c_str());
    return 2;
  }
  const auto trials =
      args.getInt("trials", table == "table1" ? 5 : (table == "freespace" ? 20 : 10));
  const auto jobs = args.getInt("jobs", 1);
  if (!trials || !jobs || trials.value() < 1 || trials.value() > 1000 || jobs.value() < 1 ||
      jobs.value() > 64) {
    std::fprintf(stderr, "autochroma-lab experiment: --trials must be 1..1000 and --jobs 1..64\n");
    return 2;
  }
  const auto out_dir = cli.outDir(args, "out/experiments");
  if (!out_dir) return cli.fail(out_dir.error());
  const std::string& out = out_dir.value();
  const std::string worlds = findDataFile(args.get("worlds", "worlds"));
  const int n = static_cast<int>(trials.value());
  const int j = static_cast<int>(jobs.value());
  if (table == "freespace") return freeSpaceExperiment(worlds, out, n, j);
  return table == "table1" ? table1(worlds, out, n, j) : table2(worlds, out, n, j);
}

}  // namespace autochroma::app
