// `autochroma experiment table1|table2`: the paper's two tables, reproduced in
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
#include "app/evaluation.hpp"
#include "app/freespace_experiment.hpp"
#include "app/learning_run.hpp"
#include "app/localization_test.hpp"
#include "app/run_report.hpp"
#include "planning/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma experiment table1|table2|freespace [--out DIR] [--trials N]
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

struct Stat {
  double mean = 0, sd = 0, min = 0, max = 0;
};

Stat stat(const std::vector<double>& v) {
  Stat s;
  if (v.empty()) return s;
  s.min = *std::min_element(v.begin(), v.end());
  s.max = *std::max_element(v.begin(), v.end());
  for (double x : v)
    s.mean += x;
  s.mean /= static_cast<double>(v.size());
  for (double x : v)
    s.sd += (x - s.mean) * (x - s.mean);
  s.sd = v.size() > 1 ? std::sqrt(s.sd / static_cast<double>(v.size() - 1)) : 0.0;
  return s;
}

struct Job {
  std::string world_path;
  std::string label;  // world or config name
  learning::ModelPolicy policy = learning::ModelPolicy::kGaussHist;
  uint64_t seed = 1;
  bool localize = false;
};

struct Row {
  Job job;
  bool ok = false;
  std::string error;
  bool finished = false;
  bool planning_success = false;
  double accuracy = 0;
  size_t storage = 0;
  double sim_time_s = 0, wall_time_s = 0;
  LocalizationSummary loc;
  // The same test with the ground-truth map (the paper's hand-labelled one):
  // the baseline the learnt map's error is judged against.
  LocalizationSummary baseline_loc;
};

Row runJob(const Job& job) {
  Row row;
  row.job = job;
  const auto world = planning::loadWorldOrConfig(job.world_path);
  if (!world) {
    row.error = world.error();
    return row;
  }
  RunOptions options;
  options.policy = job.policy;
  options.seed = job.seed;
  const RunResult run = runLearning(world.value(), options);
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

std::vector<Row> runAll(const std::vector<Job>& jobs, int threads) {
  std::vector<Row> rows(jobs.size());
  std::atomic<size_t> next{0};
  std::mutex print;
  const auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      rows[i] = runJob(jobs[i]);
      const std::lock_guard<std::mutex> lock(print);
      const Row& r = rows[i];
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

std::string runsCsv(const std::vector<Row>& rows) {
  std::string csv =
      "world,model,seed,ok,finished,planning_success,accuracy,storage_bytes,sim_time_s,"
      "wall_time_s,loc_x_cm,loc_y_cm,loc_theta_deg,gt_loc_x_cm,gt_loc_y_cm,gt_loc_theta_deg,"
      "error\n";
  for (const Row& r : rows) {
    csv += r.job.label + "," + std::string(learning::modelPolicyName(r.job.policy)) + "," +
           std::to_string(r.job.seed) + "," + (r.ok ? "1" : "0") + "," + (r.finished ? "1" : "0") +
           "," + (r.planning_success ? "1" : "0") + "," +
           fmt("%.5f,%.0f,%.1f,%.1f", r.accuracy, static_cast<double>(r.storage), r.sim_time_s,
               r.wall_time_s) +
           "," +
           (r.loc.ran ? fmt("%.2f,%.2f,%.2f", r.loc.x_cm, r.loc.y_cm, r.loc.theta_deg) : ",,") +
           "," +
           (r.baseline_loc.ran ? fmt("%.2f,%.2f,%.2f", r.baseline_loc.x_cm, r.baseline_loc.y_cm,
                                     r.baseline_loc.theta_deg)
                               : ",,") +
           ",\"" + r.error + "\"\n";
  }
  return csv;
}

int table1(const std::string& worlds, const std::string& out, int trials, int jobs) {
  std::vector<Job> list;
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
  const std::vector<Row> rows = runAll(list, jobs);
  std::string md =
      "# Table 1: accuracy and storage by representation\n\n"
      "Seed 000's Table 1 (and the lab figures in its text), in the simulator. Accuracy: share "
      "of test-view pixels of labelled objects below the horizon classified right, mean ± sd "
      "over " +
      std::to_string(trials) +
      " seeds. Storage: bytes of the colour models (Gaussians 56 B; histograms sparse).\n\n"
      "| world | model | accuracy (%) | storage (B) | runs finished |\n|---|---|---|---|---|\n";
  std::string csv = "world,model,trials,accuracy_mean,accuracy_sd,storage_mean_bytes\n";
  for (const char* w : names) {
    for (learning::ModelPolicy p : policies) {
      std::vector<double> acc, storage;
      int finished = 0, n = 0;
      for (const Row& r : rows) {
        if (r.job.label != w || r.job.policy != p || !r.ok) continue;
        acc.push_back(100 * r.accuracy);
        storage.push_back(static_cast<double>(r.storage));
        finished += r.finished ? 1 : 0;
        ++n;
      }
      const Stat a = stat(acc);
      const Stat st = stat(storage);
      const std::string name(learning::modelPolicyName(p));
      md += std::string("| ") + w + " | " + name + " | " + fmt("%.2f ± %.2f", a.mean, a.sd) +
            " | " + fmt("%.0f", st.mean) + " | " + std::to_string(finished) + "/" +
            std::to_string(n) + " |\n";
      csv += std::string(w) + "," + name + "," + std::to_string(n) + "," +
             fmt("%.3f,%.3f,%.0f", a.mean, a.sd, st.mean) + "\n";
    }
  }
  md +=
      "\nPaper: lab AllHist 96.7 ± 0.85, AllGauss 97.1 ± 1.01; corridor 1 AllHist 89.53 ± 4.19, "
      "GaussHist 97.13 ± 1.99; corridor 2 AllHist 91.29 ± 3.83, GaussHist 96.57 ± 2.47.\n";
  for (const auto& [path, text] :
       {std::pair{out + "/table1.md", md}, std::pair{out + "/table1.csv", csv},
        std::pair{out + "/table1-runs.csv", runsCsv(rows)}}) {
    if (const auto st = writeText(path, text); !st) {
      std::fprintf(stderr, "autochroma experiment: %s\n", st.error().c_str());
      return 1;
    }
  }
  std::fputs(md.c_str(), stdout);
  return 0;
}

int table2(const std::string& worlds, const std::string& out, int trials, int jobs) {
  std::vector<std::string> configs;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(worlds + "/configs", ec)) {
    if (e.path().extension() == ".textproto") configs.push_back(e.path().string());
  }
  if (ec || configs.empty()) {
    std::fprintf(stderr, "autochroma experiment: %s/configs: no configurations found\n",
                 worlds.c_str());
    return 1;
  }
  std::sort(configs.begin(), configs.end());
  std::vector<Job> list;
  for (const std::string& c : configs) {
    for (int s = 1; s <= trials; ++s) {
      list.push_back({c, std::filesystem::path(c).stem().string(),
                      learning::ModelPolicy::kGaussHist, static_cast<uint64_t>(s), true});
    }
  }
  const std::vector<Row> rows = runAll(list, jobs);
  struct PerConfig {
    std::string name;
    double success = 0;
    Stat x, y, th;
    Stat gx, gy, gth;  // with the ground-truth map
  };
  std::vector<PerConfig> per;
  for (const std::string& c : configs) {
    PerConfig pc;
    pc.name = std::filesystem::path(c).stem().string();
    std::vector<double> x, y, th, gx, gy, gth;
    int n = 0, ok = 0;
    for (const Row& r : rows) {
      if (r.job.label != pc.name) continue;
      ++n;
      ok += r.ok && r.planning_success ? 1 : 0;
      if (r.loc.ran) {
        x.push_back(r.loc.x_cm);
        y.push_back(r.loc.y_cm);
        th.push_back(r.loc.theta_deg);
      }
      if (r.baseline_loc.ran) {
        gx.push_back(r.baseline_loc.x_cm);
        gy.push_back(r.baseline_loc.y_cm);
        gth.push_back(r.baseline_loc.theta_deg);
      }
    }
    pc.success = n > 0 ? 100.0 * ok / n : 0;
    pc.x = stat(x);
    pc.y = stat(y);
    pc.th = stat(th);
    pc.gx = stat(gx);
    pc.gy = stat(gy);
    pc.gth = stat(gth);
    per.push_back(pc);
  }
  std::string md =
      "# Table 2: planning success and localisation accuracy\n\n"
      "Seed 000's Table 2, in the simulator: GaussHist over " +
      std::to_string(configs.size()) + " configurations x " + std::to_string(trials) +
      " trials. A trial succeeds when every colour localisation needs is learnt. Localisation "
      "error: mean absolute error at the world's test points, walking there with the learnt "
      "map, and (GT) with the ground-truth map from the same pose and seed.\n\n"
      "| config | success (%) | X (cm) | Y (cm) | θ (deg) | GT X (cm) | GT Y (cm) | GT θ (deg) |\n"
      "|---|---|---|---|---|---|---|---|\n";
  std::string csv = "config,success_pct,x_cm,y_cm,theta_deg,gt_x_cm,gt_y_cm,gt_theta_deg\n";
  std::vector<double> success, xs, ys, ths, gxs, gys, gths;
  for (const PerConfig& pc : per) {
    md += "| " + pc.name + " | " +
          fmt("%.0f | %.1f | %.1f | %.1f", pc.success, pc.x.mean, pc.y.mean, pc.th.mean) +
          fmt(" | %.1f | %.1f | %.1f |\n", pc.gx.mean, pc.gy.mean, pc.gth.mean);
    csv += pc.name + "," +
           fmt("%.1f,%.2f,%.2f,%.2f", pc.success, pc.x.mean, pc.y.mean, pc.th.mean) +
           fmt(",%.2f,%.2f,%.2f\n", pc.gx.mean, pc.gy.mean, pc.gth.mean);
    success.push_back(pc.success);
    xs.push_back(pc.x.mean);
    ys.push_back(pc.y.mean);
    ths.push_back(pc.th.mean);
    gxs.push_back(pc.gx.mean);
    gys.push_back(pc.gy.mean);
    gths.push_back(pc.gth.mean);
  }
  const auto worst = std::min_element(per.begin(), per.end(), [](auto& a, auto& b) {
    return a.success < b.success ||
           (a.success == b.success && a.x.mean + a.y.mean > b.x.mean + b.y.mean);
  });
  const auto best = std::max_element(per.begin(), per.end(), [](auto& a, auto& b) {
    return a.success < b.success ||
           (a.success == b.success && a.x.mean + a.y.mean > b.x.mean + b.y.mean);
  });
  const Stat s = stat(success), x = stat(xs), y = stat(ys), th = stat(ths);
  md += "\n| | success (%) | X (cm) | Y (cm) | θ (deg) |\n|---|---|---|---|---|\n";
  md += "| worst (" + worst->name + ") | " +
        fmt("%.0f | %.1f | %.1f | %.1f", worst->success, worst->x.mean, worst->y.mean,
            worst->th.mean) +
        " |\n";
  md += "| best (" + best->name + ") | " +
        fmt("%.0f | %.1f | %.1f | %.1f", best->success, best->x.mean, best->y.mean, best->th.mean) +
        " |\n";
  md += "| avg | " + fmt("%.1f ± %.1f | ", s.mean, s.sd) + fmt("%.1f ± %.1f | ", x.mean, x.sd) +
        fmt("%.1f ± %.1f | ", y.mean, y.sd) + fmt("%.1f ± %.1f |\n", th.mean, th.sd);
  const Stat gx = stat(gxs), gy = stat(gys), gth = stat(gths);
  md += "| avg, ground-truth map | | " + fmt("%.1f ± %.1f | ", gx.mean, gx.sd) +
        fmt("%.1f ± %.1f | ", gy.mean, gy.sd) + fmt("%.1f ± %.1f |\n", gth.mean, gth.sd);
  const auto ratio = [](double a, double b) { return b > 0 ? a / b : 0.0; };
  md +=
      fmt("\nLearnt map against ground-truth map, averages: %.2fx in X, %.2fx in Y, %.2fx in θ "
          "(target: within 1.5x).\n",
          ratio(x.mean, gx.mean), ratio(y.mean, gy.mean), ratio(th.mean, gth.mean));
  md +=
      "\nPaper: worst 70 %, 17/20 cm, 20°; best 100 %, 3/5 cm, 0°; avg 90 ± 10.7 %, "
      "8.6 ± 3.7, 13.1 ± 5.3 cm, 9 ± 7.7°.\n";
  for (const auto& [path, text] :
       {std::pair{out + "/table2.md", md}, std::pair{out + "/table2.csv", csv},
        std::pair{out + "/table2-runs.csv", runsCsv(rows)}}) {
    if (const auto st = writeText(path, text); !st) {
      std::fprintf(stderr, "autochroma experiment: %s\n", st.error().c_str());
      return 1;
    }
  }
  std::fputs(md.c_str(), stdout);
  return 0;
}

}  // namespace

int experimentCommand(int argc, char** argv) {
  const auto parsed = parseArgs(argc, argv, 2, {{"out", "trials", "jobs", "worlds"}, {}});
  if (!parsed) {
    std::fprintf(stderr, "autochroma experiment: %s\n", parsed.error().c_str());
    return 2;
  }
  const Args& args = parsed.value();
  if (args.has("help") || args.positional.empty()) {
    std::fputs(kHelp, args.has("help") ? stdout : stderr);
    return args.has("help") ? 0 : 2;
  }
  const std::string table = args.positional[0];
  if (table != "table1" && table != "table2" && table != "freespace") {
    std::fprintf(stderr, "autochroma experiment: '%s' is not table1, table2 or freespace\n",
                 table.c_str());
    return 2;
  }
  const auto trials =
      args.getInt("trials", table == "table1" ? 5 : (table == "freespace" ? 20 : 10));
  const auto jobs = args.getInt("jobs", 1);
  if (!trials || !jobs || trials.value() < 1 || trials.value() > 1000 || jobs.value() < 1 ||
      jobs.value() > 64) {
    std::fprintf(stderr, "autochroma experiment: --trials must be 1..1000 and --jobs 1..64\n");
    return 2;
  }
  const std::string out = args.get("out", "out/experiments");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::fprintf(stderr, "autochroma experiment: %s: %s\n", out.c_str(), ec.message().c_str());
    return 1;
  }
  const std::string worlds = args.get("worlds", "worlds");
  const int n = static_cast<int>(trials.value());
  const int j = static_cast<int>(jobs.value());
  if (table == "freespace") return freeSpaceExperiment(worlds, out, n, j);
  return table == "table1" ? table1(worlds, out, n, j) : table2(worlds, out, n, j);
}

}  // namespace autochroma::app
