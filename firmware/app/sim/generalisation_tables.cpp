#include "app/sim/generalisation_tables.hpp"

#include "app/sim/run_report.hpp"

namespace autochroma::app {
namespace {

const LitAccuracy* under(const ExperimentRow& r, TestLight light) {
  for (const LitAccuracy& l : r.lit) {
    if (l.light == light) return &l;
  }
  return nullptr;
}

struct Cell {
  int runs = 0, ok = 0;
  Stat accuracy, gt_accuracy;  // percent
};

Cell cell(const std::vector<ExperimentRow>& rows, const std::string& world,
          learning::ModelPolicy policy, TestLight light) {
  Cell c;
  std::vector<double> acc, gt;
  for (const ExperimentRow& r : rows) {
    if (r.job.label != world || r.job.policy != policy) continue;
    ++c.runs;
    const LitAccuracy* l = under(r, light);
    if (!r.ok || l == nullptr) continue;
    ++c.ok;
    acc.push_back(100 * l->accuracy);
    gt.push_back(100 * l->gt_accuracy);
  }
  c.accuracy = stat(acc);
  c.gt_accuracy = stat(gt);
  return c;
}

}  // namespace

ExperimentTables generalisationTables(const std::vector<std::string>& worlds,
                                      const std::vector<learning::ModelPolicy>& policies,
                                      const std::vector<TestLight>& lights,
                                      const std::vector<ExperimentRow>& rows, int trials) {
  std::string md =
      "# Generalisation to other light\n\n"
      "Seed 000 claims Gaussians generalise to minor illumination changes and histograms do "
      "not. Each model learns under the world's light (" +
      std::to_string(trials) +
      " trials, seeds 1..N); its map is scored on the test views rendered under: same, the "
      "learning light; dimmer, every lamp and the ambient x" +
      fmt("%.1f", kDimmerFactor) + "; warmer, illuminant gain r " +
      fmt("%.3f g %.3f b %.3f", kWarmerGain[0], kWarmerGain[1], kWarmerGain[2]) +
      " (4000 K against a white balance locked for ~5000 K, equal luminance); "
      "dimmer+warmer, both. Ground-truth map: a histogram of 32 ground-truth-labelled views "
      "under the learning light, the same for every model. Accuracy mean ± sd (%); drop: "
      "percentage points below the same light.\n\n"
      "| world | model | light | accuracy (%) | drop | ground-truth map (%) | drop | runs ok |\n"
      "|---|---|---|---|---|---|---|---|\n";
  std::string csv =
      "world,model,light,runs,runs_ok,accuracy_mean,accuracy_sd,accuracy_drop,gt_accuracy_mean,"
      "gt_accuracy_sd,gt_accuracy_drop\n";
  for (const std::string& w : worlds) {
    for (learning::ModelPolicy p : policies) {
      const std::string model(learning::modelPolicyName(p));
      const Cell same = cell(rows, w, p, TestLight::kSame);
      for (TestLight light : lights) {
        const Cell c = cell(rows, w, p, light);
        const bool have = c.ok > 0 && same.ok > 0;
        const std::string drop = have ? fmt("%.2f", same.accuracy.mean - c.accuracy.mean) : "-";
        const std::string gt_drop =
            have ? fmt("%.2f", same.gt_accuracy.mean - c.gt_accuracy.mean) : "-";
        const std::string name(testLightName(light));
        md += "| " + w + " | " + model + " | " + name + " | " +
              (c.ok > 0 ? fmt("%.2f ± %.2f", c.accuracy.mean, c.accuracy.sd) : "-") + " | " + drop +
              " | " + (c.ok > 0 ? fmt("%.2f ± %.2f", c.gt_accuracy.mean, c.gt_accuracy.sd) : "-") +
              " | " + gt_drop + " | " + std::to_string(c.ok) + "/" + std::to_string(c.runs) +
              " |\n";
        csv += w + "," + model + "," + name + "," + std::to_string(c.runs) + "," +
               std::to_string(c.ok) + "," + fmt("%.3f,%.3f,", c.accuracy.mean, c.accuracy.sd) +
               (drop == "-" ? "" : drop) + "," +
               fmt("%.3f,%.3f,", c.gt_accuracy.mean, c.gt_accuracy.sd) +
               (gt_drop == "-" ? "" : gt_drop) + "\n";
      }
    }
  }
  return {md, csv};
}

std::string generalisationRunsCsv(const std::vector<TestLight>& lights,
                                  const std::vector<ExperimentRow>& rows) {
  std::string csv = "world,model,seed,ok,finished,planning_success,colors_learnt,colors_total";
  for (TestLight light : lights) {
    const std::string name(testLightName(light));
    csv += ",accuracy_" + name + ",gt_accuracy_" + name;
  }
  csv += ",sim_time_s,error\n";
  for (const ExperimentRow& r : rows) {
    csv += r.job.label + "," + std::string(learning::modelPolicyName(r.job.policy)) + "," +
           std::to_string(r.job.seed) + "," + (r.ok ? "1" : "0") + "," + (r.finished ? "1" : "0") +
           "," + (r.planning_success ? "1" : "0") + "," + std::to_string(r.colors_learnt) + "," +
           std::to_string(r.colors_total);
    for (TestLight light : lights) {
      const LitAccuracy* l = under(r, light);
      csv += l != nullptr ? fmt(",%.5f,%.5f", l->accuracy, l->gt_accuracy) : ",,";
    }
    csv += fmt(",%.1f", r.sim_time_s) + ",\"" + r.error + "\"\n";
  }
  return csv;
}

}  // namespace autochroma::app
