#include "app/sim/camera_ablation_tables.hpp"

#include <optional>

#include "app/sim/run_report.hpp"

namespace autochroma::app {
namespace {

struct Cell {
  int runs = 0, ok = 0, planned = 0;
  Stat accuracy, gt_accuracy, colors;  // percent, percent, count
  int colors_total = 0;
};

Cell cell(const std::vector<ExperimentRow>& rows, const std::string& world,
          const std::string& variant) {
  Cell c;
  std::vector<double> acc, gt, colors;
  for (const ExperimentRow& r : rows) {
    if (r.job.label != world || r.job.variant != variant) continue;
    ++c.runs;
    if (!r.ok) continue;
    ++c.ok;
    c.planned += r.planning_success ? 1 : 0;
    acc.push_back(100 * r.accuracy);
    gt.push_back(100 * r.gt_accuracy);
    colors.push_back(r.colors_learnt);
    c.colors_total = r.colors_total;
  }
  c.accuracy = stat(acc);
  c.gt_accuracy = stat(gt);
  c.colors = stat(colors);
  return c;
}

// `value` minus all_off's, or "-" when either has no run that ran.
std::string difference(bool have, const std::optional<Cell>& base, double value,
                       double base_value) {
  if (!have || !base || base->ok == 0) return "-";
  return fmt("%+.2f", value - base_value);
}

}  // namespace

ExperimentTables cameraAblationTables(const std::vector<std::string>& variants,
                                      const std::vector<std::string>& worlds,
                                      const std::vector<ExperimentRow>& rows, int trials) {
  std::string md =
      "# Camera ablation: what each camera defect costs\n\n"
      "GaussHist, " +
      std::to_string(trials) +
      " trials (seeds 1..N) per variant and world. all_off: an ideal camera, a pinhole lens, "
      "exposure 1 under white light; a named effect: that one alone on all_off; all_on: the "
      "world as shipped. Accuracy: the learnt map on the test views (mean ± sd, %); "
      "ground-truth map: a histogram of 32 ground-truth-labelled views under the same camera, "
      "on the same test views, so a drop in both is lost separability and a drop in the learnt "
      "map alone is lost learning. Δ: against all_off, percentage points. Planning success "
      "counts a failed run as a failure.\n\n"
      "| world | camera | accuracy (%) | Δ | ground-truth map (%) | Δ | colours learnt | "
      "planning success (%) | runs ok |\n|---|---|---|---|---|---|---|---|---|\n";
  std::string csv =
      "world,variant,runs,runs_ok,accuracy_mean,accuracy_sd,accuracy_diff,gt_accuracy_mean,"
      "gt_accuracy_sd,gt_accuracy_diff,colors_learnt_mean,colors_total,planning_success_pct\n";
  for (const std::string& w : worlds) {
    std::optional<Cell> base;
    for (const std::string& v : variants) {
      if (v == kAllOffVariant) base = cell(rows, w, v);
    }
    for (const std::string& v : variants) {
      const Cell c = cell(rows, w, v);
      const bool have = c.ok > 0;
      const std::string d_acc =
          difference(have, base, c.accuracy.mean, base ? base->accuracy.mean : 0);
      const std::string d_gt =
          difference(have, base, c.gt_accuracy.mean, base ? base->gt_accuracy.mean : 0);
      const double success = c.runs > 0 ? 100.0 * c.planned / c.runs : 0.0;
      const std::string acc = have ? fmt("%.2f ± %.2f", c.accuracy.mean, c.accuracy.sd) : "-";
      const std::string gt = have ? fmt("%.2f ± %.2f", c.gt_accuracy.mean, c.gt_accuracy.sd) : "-";
      const std::string colors =
          have ? fmt("%.1f", c.colors.mean) + "/" + std::to_string(c.colors_total) : "-";
      md += "| " + w + " | " + v + " | " + acc + " | " + d_acc + " | " + gt + " | " + d_gt + " | " +
            colors + " | " + fmt("%.0f", success) + " | " + std::to_string(c.ok) + "/" +
            std::to_string(c.runs) + " |\n";
      csv += w + "," + v + "," + std::to_string(c.runs) + "," + std::to_string(c.ok) + "," +
             fmt("%.3f,%.3f,", c.accuracy.mean, c.accuracy.sd) + (d_acc == "-" ? "" : d_acc) + "," +
             fmt("%.3f,%.3f,", c.gt_accuracy.mean, c.gt_accuracy.sd) + (d_gt == "-" ? "" : d_gt) +
             "," + fmt("%.2f", c.colors.mean) + "," + std::to_string(c.colors_total) + "," +
             fmt("%.1f", success) + "\n";
    }
  }
  return {md, csv};
}

std::string cameraAblationRunsCsv(const std::vector<ExperimentRow>& rows) {
  std::string csv =
      "world,variant,model,seed,ok,finished,planning_success,colors_learnt,colors_total,"
      "accuracy,gt_accuracy,sim_time_s,error\n";
  for (const ExperimentRow& r : rows) {
    csv += r.job.label + "," + r.job.variant + "," +
           std::string(learning::modelPolicyName(r.job.policy)) + "," + std::to_string(r.job.seed) +
           "," + (r.ok ? "1" : "0") + "," + (r.finished ? "1" : "0") + "," +
           (r.planning_success ? "1" : "0") + "," + std::to_string(r.colors_learnt) + "," +
           std::to_string(r.colors_total) + "," +
           fmt("%.5f,%.5f,%.1f", r.accuracy, r.gt_accuracy, r.sim_time_s) + ",\"" + r.error +
           "\"\n";
  }
  return csv;
}

}  // namespace autochroma::app
