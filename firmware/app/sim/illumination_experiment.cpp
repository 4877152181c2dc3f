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
#include "app/sim/illumination_tables.hpp"
#include "app/sim/run_report.hpp"
#include "vision/image_io.hpp"

namespace autochroma::app {
namespace {

// worlds/*.textproto with a lighting schedule, and the worlds whose constant
// light the false alarms are counted under.
const std::vector<std::string> kChanging = {"lab-lamp-off", "lab-dusk", "lab-warm",
                                            "lab-dim-slight", "corridor1-lamp-off"};
const std::vector<std::string> kConstant = {"lab", "corridor1", "corridor2"};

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

}  // namespace

int illuminationExperiment(const ExperimentSetup& setup) {
  std::vector<std::string> constant_filter;
  for (const std::string& w : setup.only_worlds) {
    if (std::find(kConstant.begin(), kConstant.end(), w) != kConstant.end())
      constant_filter.push_back(w);
  }
  std::vector<std::string> changing_filter;
  for (const std::string& w : setup.only_worlds) {
    if (std::find(kChanging.begin(), kChanging.end(), w) != kChanging.end())
      changing_filter.push_back(w);
    else if (std::find(kConstant.begin(), kConstant.end(), w) == kConstant.end()) {
      std::fprintf(stderr,
                   "autochroma-lab experiment illumination: --only-worlds: '%s' is none "
                   "of the schedules or constant worlds\n",
                   w.c_str());
      return 2;
    }
  }
  if (!setup.variants.empty() || !setup.models.empty()) {
    std::fprintf(stderr,
                 "autochroma-lab experiment illumination: --variants and --models do "
                 "not apply (GaussHist learns)\n");
    return 2;
  }
  const bool filtered = !setup.only_worlds.empty();
  const std::vector<std::string> schedules = filtered ? changing_filter : kChanging;
  const std::vector<std::string> constants = filtered ? constant_filter : kConstant;
  std::vector<IlluminationJob> jobs;
  for (const std::string& w : schedules) {
    for (int s = 1; s <= setup.trials; ++s) {
      IlluminationJob j;
      j.world_path = setup.worlds + "/" + w + ".textproto";
      j.label = w;
      j.seed = static_cast<uint64_t>(s);
      j.max_learning_s = setup.max_sim_time_s;
      if (setup.watch_s > 0) j.watch_s = setup.watch_s;
      jobs.push_back(j);
    }
  }
  for (const std::string& w : constants) {
    for (int s = 1; s <= setup.trials; ++s) {
      IlluminationJob j;
      j.world_path = setup.worlds + "/" + w + ".textproto";
      j.label = w;
      j.seed = static_cast<uint64_t>(s);
      j.changing = false;
      j.max_learning_s = setup.max_sim_time_s;
      if (setup.constant_watch_s > 0) j.constant_watch_s = setup.constant_watch_s;
      jobs.push_back(j);
    }
  }
  std::vector<IlluminationTrial> trials(jobs.size());
  std::mutex print;
  parallelFor(jobs.size(), setup.jobs, [&](size_t i) {
    trials[i] = runIlluminationTrial(jobs[i]);
    const std::lock_guard<std::mutex> lock(print);
    std::printf("[%zu/%zu] %-20s seed %-3llu %s\n", i + 1, jobs.size(), jobs[i].label.c_str(),
                static_cast<unsigned long long>(jobs[i].seed), describe(trials[i]).c_str());
    std::fflush(stdout);
  });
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
  if (!writeAll({{setup.out + "/illumination.md", md}, {setup.out + "/illumination.csv", csv}}))
    return 1;
  if (!plotted.empty()) {
    if (const auto st =
            vision::writePng(drawAccuracyOverTime(plotted), setup.out + "/illumination.png");
        !st) {
      std::fprintf(stderr, "autochroma-lab experiment: %s\n", st.error().c_str());
      return 1;
    }
  }
  std::fputs(md.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

}  // namespace autochroma::app
