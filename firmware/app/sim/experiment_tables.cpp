#include "app/sim/experiment_tables.hpp"

#include <algorithm>
#include <cmath>

#include "app/sim/run_report.hpp"

namespace autochroma::app {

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

std::string runsCsv(const std::vector<ExperimentRow>& rows) {
  std::string csv =
      "world,model,seed,ok,finished,planning_success,accuracy,storage_bytes,sim_time_s,"
      "loc_x_cm,loc_y_cm,loc_theta_deg,gt_loc_x_cm,gt_loc_y_cm,gt_loc_theta_deg,"
      "error\n";
  for (const ExperimentRow& r : rows) {
    csv += r.job.label + "," + std::string(learning::modelPolicyName(r.job.policy)) + "," +
           std::to_string(r.job.seed) + "," + (r.ok ? "1" : "0") + "," + (r.finished ? "1" : "0") +
           "," + (r.planning_success ? "1" : "0") + "," +
           fmt("%.5f,%.0f,%.1f", r.accuracy, static_cast<double>(r.storage), r.sim_time_s) + "," +
           (r.loc.ran ? fmt("%.2f,%.2f,%.2f", r.loc.x_cm, r.loc.y_cm, r.loc.theta_deg) : ",,") +
           "," +
           (r.baseline_loc.ran ? fmt("%.2f,%.2f,%.2f", r.baseline_loc.x_cm, r.baseline_loc.y_cm,
                                     r.baseline_loc.theta_deg)
                               : ",,") +
           ",\"" + r.error + "\"\n";
  }
  return csv;
}

ExperimentTables table1Tables(const std::vector<std::string>& worlds,
                              const std::vector<learning::ModelPolicy>& policies,
                              const std::vector<ExperimentRow>& rows, int trials) {
  std::string md =
      "# Table 1: accuracy and storage by representation\n\n"
      "Seed 000's Table 1 (and the lab figures in its text), in the simulator. Accuracy: share "
      "of test-view pixels of labelled objects below the horizon classified right, mean ± sd "
      "over " +
      std::to_string(trials) +
      " seeds. Storage: bytes of the colour models (Gaussians 56 B; histograms sparse).\n\n"
      "| world | model | accuracy (%) | storage (B) | runs finished |\n|---|---|---|---|---|\n";
  std::string csv = "world,model,trials,accuracy_mean,accuracy_sd,storage_mean_bytes\n";
  for (const std::string& w : worlds) {
    for (learning::ModelPolicy p : policies) {
      std::vector<double> acc, storage;
      int finished = 0, n = 0;
      for (const ExperimentRow& r : rows) {
        if (r.job.label != w || r.job.policy != p || !r.ok) continue;
        acc.push_back(100 * r.accuracy);
        storage.push_back(static_cast<double>(r.storage));
        finished += r.finished ? 1 : 0;
        ++n;
      }
      const Stat a = stat(acc);
      const Stat st = stat(storage);
      const std::string name(learning::modelPolicyName(p));
      md += "| " + w + " | " + name + " | " + fmt("%.2f ± %.2f", a.mean, a.sd) + " | " +
            fmt("%.0f", st.mean) + " | " + std::to_string(finished) + "/" + std::to_string(n) +
            " |\n";
      csv += w + "," + name + "," + std::to_string(n) + "," +
             fmt("%.3f,%.3f,%.0f", a.mean, a.sd, st.mean) + "\n";
    }
  }
  md +=
      "\nPaper: lab AllHist 96.7 ± 0.85, AllGauss 97.1 ± 1.01; corridor 1 AllHist 89.53 ± 4.19, "
      "GaussHist 97.13 ± 1.99; corridor 2 AllHist 91.29 ± 3.83, GaussHist 96.57 ± 2.47.\n";
  return {md, csv};
}

ExperimentTables table2Tables(const std::vector<std::string>& configs,
                              const std::vector<ExperimentRow>& rows, int trials) {
  struct PerConfig {
    std::string name;
    double success = 0;
    Stat x, y, th;
    Stat gx, gy, gth;  // with the ground-truth map
  };
  std::vector<PerConfig> per;
  for (const std::string& c : configs) {
    PerConfig pc;
    pc.name = c;
    std::vector<double> x, y, th, gx, gy, gth;
    int n = 0, ok = 0;
    for (const ExperimentRow& r : rows) {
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
  // Worse: less success, or as much with a larger position error.
  const auto worse = [](const PerConfig& a, const PerConfig& b) {
    return a.success < b.success ||
           (a.success == b.success && a.x.mean + a.y.mean > b.x.mean + b.y.mean);
  };
  const auto worst = std::min_element(per.begin(), per.end(), worse);
  const auto best = std::max_element(per.begin(), per.end(), worse);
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
  return {md, csv};
}

}  // namespace autochroma::app
