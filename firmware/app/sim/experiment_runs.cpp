#include "app/sim/experiment_runs.hpp"

#include <algorithm>
#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "app/run_output.hpp"
#include "app/sim/evaluation.hpp"
#include "app/sim/run_report.hpp"
#include "app/sim/sim_learning_run.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

int colorsLearnt(const SimRunResult& run) {
  return static_cast<int>(std::count_if(run.colors.begin(), run.colors.end(),
                                        [](const ColorOutcome& c) { return c.valid; }));
}

std::string describe(const ExperimentRow& r) {
  if (!r.ok) return "error: " + r.error;
  std::string what = fmt("accuracy %.2f %% (ground truth %.2f %%), %.0f B, ", 100 * r.accuracy,
                         100 * r.gt_accuracy, static_cast<double>(r.storage)) +
                     std::to_string(r.colors_learnt) + "/" + std::to_string(r.colors_total) +
                     fmt(" colours, %.0f s robot, %.1f s wall", r.sim_time_s, r.wall_time_s);
  what += r.planning_success ? ", planning success" : ", planning failure";
  if (r.loc.ran)
    what += fmt(", localisation %.1f/%.1f cm %.1f deg", r.loc.x_cm, r.loc.y_cm, r.loc.theta_deg);
  for (const LitAccuracy& l : r.lit)
    what += ", " + std::string(testLightName(l.light)) + fmt(" %.2f %%", 100 * l.accuracy);
  return what;
}

}  // namespace

ExperimentRow runJob(const ExperimentJob& job) {
  ExperimentRow row;
  row.job = job;
  const auto loaded = planning::loadWorldOrConfig(job.world_path);
  if (!loaded) {
    row.error = loaded.error();
    return row;
  }
  const world::World world = job.adapt_world ? job.adapt_world(loaded.value()) : loaded.value();
  RunOptions options;
  options.policy = job.policy;
  options.seed = job.seed;
  options.max_sim_time_s = job.max_sim_time_s;
  auto ran = runLearningInSim(world, options);
  if (!ran) {
    row.error = ran.error();
    return row;
  }
  const SimRunResult& run = ran.value();
  const auto scene = sim::buildScene(world);
  if (!scene) {
    row.error = scene.error();
    return row;
  }
  sim::Renderer renderer(scene.value(), planning::cameraIntrinsics(world));
  const std::vector<hal::Pose2D> views = testViews(world);
  const double lens = planning::cameraHeight(world);
  row.accuracy = segmentationAccuracy(*run.map, renderer, views, lens, job.seed + 1000).accuracy;
  // As `autochroma run` does: the same seeds, so learnt and ground truth
  // differ by the map alone.
  const auto baseline = groundTruthMap(world, renderer, job.seed + 2000);
  row.gt_accuracy =
      segmentationAccuracy(*baseline, renderer, views, lens, job.seed + 1000).accuracy;
  for (TestLight light : job.test_lights) {
    const world::World lit = underTestLight(world, light);
    const auto learnt = testViewAccuracy(*run.map, lit, job.seed + 1000);
    const auto truth = testViewAccuracy(*baseline, lit, job.seed + 1000);
    if (!learnt || !truth) {
      row.error =
          std::string(testLightName(light)) + ": " + (learnt ? truth.error() : learnt.error());
      return row;
    }
    row.lit.push_back({light, learnt.value().accuracy, truth.value().accuracy});
  }
  row.storage = totalStorage(run);
  row.finished = run.finished;
  row.planning_success = planningSuccess(world, run);
  row.colors_learnt = colorsLearnt(run);
  row.colors_total = static_cast<int>(run.colors.size());
  if (job.localize) {
    row.loc = localizationTest(world, *run.map, run.true_pose, run.believed_pose, job.seed + 3000);
    row.baseline_loc =
        localizationTest(world, *baseline, run.true_pose, run.believed_pose, job.seed + 3000);
  }
  row.sim_time_s = run.sim_time_s;
  row.wall_time_s = run.wall_time_s;
  row.ok = true;
  return row;
}

void parallelFor(size_t count, int threads, const std::function<void(size_t)>& work) {
  std::atomic<size_t> next{0};
  const auto worker = [&] {
    for (size_t i = next++; i < count; i = next++)
      work(i);
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, threads); ++t)
    pool.emplace_back(worker);
  for (std::thread& t : pool)
    t.join();
}

std::vector<ExperimentRow> runAll(const std::vector<ExperimentJob>& jobs, int threads) {
  std::vector<ExperimentRow> rows(jobs.size());
  std::mutex print;
  parallelFor(jobs.size(), threads, [&](size_t i) {
    rows[i] = runJob(jobs[i]);
    const std::lock_guard<std::mutex> lock(print);
    const ExperimentRow& r = rows[i];
    const std::string label =
        r.job.variant.empty() ? r.job.label : r.job.label + " " + r.job.variant;
    std::printf("[%zu/%zu] %-14s %-9s seed %-3llu %s\n", i + 1, jobs.size(), label.c_str(),
                std::string(learning::modelPolicyName(r.job.policy)).c_str(),
                static_cast<unsigned long long>(r.job.seed), describe(r).c_str());
    std::fflush(stdout);
  });
  return rows;
}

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

bool writeAll(const std::vector<std::pair<std::string, std::string>>& files) {
  for (const auto& [path, text] : files) {
    if (const auto st = writeText(path, text); !st) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", st.error().c_str());
      return false;
    }
  }
  return true;
}

}  // namespace autochroma::app
