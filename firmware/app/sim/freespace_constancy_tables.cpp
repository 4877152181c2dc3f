#include "app/sim/freespace_constancy_tables.hpp"

#include <algorithm>
#include <cstdio>

#include "app/sim/experiment_tables.hpp"

namespace autochroma::app {
namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0) {
  char s[128];
  std::snprintf(s, sizeof s, f, a, b, c);
  return s;
}

bool usable(const ConstancyTrial& t) {
  return t.changed.ok && t.control.ok;
}

// The results of setting `s` in the changed world (or the control) over the usable trials.
std::vector<const SettingResult*> resultsOf(const std::vector<ConstancyTrial>& trials, size_t s,
                                            bool changed) {
  std::vector<const SettingResult*> out;
  for (const ConstancyTrial& t : trials) {
    if (!usable(t)) continue;
    const WorldResult& w = changed ? t.changed : t.control;
    if (s < w.settings.size() && w.settings[s].ok) out.push_back(&w.settings[s]);
  }
  return out;
}

std::string oracleCell(const ConstancySummary& s, bool histogram) {
  if (s.oracle_laser < 0) return "n/a";
  return fmt(histogram ? "**%.3f** ± %.3f {%.0f³," : "**%.3f** ± %.3f {%.0f,", s.oracle_laser,
             s.oracle_laser_sd, s.oracle_n) +
         fmt(" %.2g}", s.oracle_theta);
}

}  // namespace

ConstancySummary summarise(const std::vector<const SettingResult*>& results) {
  ConstancySummary s;
  s.runs = static_cast<int>(results.size());
  if (results.empty()) return s;
  std::vector<double> laser, truth;
  for (const SettingResult* r : results) {
    laser.push_back(r->auto_f_laser);
    truth.push_back(r->auto_f_truth);
  }
  const Stat l = stat(laser), t = stat(truth);
  s.auto_laser = l.mean, s.auto_laser_sd = l.sd;
  s.auto_truth = t.mean, s.auto_truth_sd = t.sd;
  const SettingResult& first = *results.front();
  for (size_t i = 0; i < first.ns.size(); ++i) {
    for (size_t j = 0; j < first.thetas.size(); ++j) {
      std::vector<double> fl, ft;
      for (const SettingResult* r : results) {
        fl.push_back(r->f_laser[i][j]);
        ft.push_back(r->f_truth[i][j]);
      }
      const Stat cell = stat(fl);
      if (cell.mean > s.oracle_laser) {  // the first (smallest n, Θ) on ties
        s.oracle_laser = cell.mean;
        s.oracle_laser_sd = cell.sd;
        s.oracle_truth = stat(ft).mean;
        s.oracle_n = first.ns[i];
        s.oracle_theta = first.thetas[j];
      }
    }
  }
  return s;
}

ConstancyTables constancyTables(const std::vector<ConstancySetting>& settings,
                                const std::vector<ConstancyTrial>& trials) {
  ConstancyTables out;
  std::vector<uint64_t> seeds;
  int train_same = 0, train_total = 0, test_changed = 0, test_total = 0;
  std::vector<double> label_changed, label_control;
  for (const ConstancyTrial& t : trials) {
    if (!usable(t)) continue;
    seeds.push_back(t.seed);
    train_same += t.train_same, train_total += t.train_total;
    test_changed += t.test_changed, test_total += t.test_total;
    label_changed.push_back(t.changed.label_f);
    label_control.push_back(t.control.label_f);
  }
  std::string seed_list;
  for (size_t i = 0; i < seeds.size(); ++i)
    seed_list += (i == 0 ? "" : ", ") + std::to_string(seeds[i]);
  std::string& md = out.md;
  md = "# Free space under a changing lamp colour (issue 28, item 3)\n\n";
  md +=
      "Trained on the first half of the route (14 views, the old light), scored on the second "
      "(14 views, after the lamps turned warmer: r, g, b × 1.2, 0.97, 0.7) in "
      "`maze-normal-lamp-colour`; `maze-normal` with the same seeds is the control. " +
      std::to_string(seeds.size()) + " runs, seeds " + seed_list + ".\n\n";
  md +=
      "- **automatic**: the trainer as the robot runs it (`autochroma freespace`'s defaults: the "
      "bins or K and Θ cross-validated over the 14 training views in stretches of the route; the "
      "classifier and space the row's), mean F ± sd over the runs;\n";
  md +=
      "- **oracle**: the best mean F over n and Θ picked on the test views themselves, "
      "± sd {n, Θ}; its truth column is the truth's mean F in that cell.\n\n";
  md +=
      "| classifier | space | automatic F (laser) | automatic F (truth) | oracle F (laser) "
      "{n, Θ} | oracle F (truth) | control: automatic (laser) | control: oracle (laser) |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  out.csv =
      "world,classifier,space,runs,auto_f_laser,auto_f_laser_sd,auto_f_truth,auto_f_truth_sd,"
      "oracle_f_laser,oracle_f_laser_sd,oracle_f_truth,oracle_n,oracle_theta\n";
  std::vector<ConstancySummary> changed(settings.size()), control(settings.size());
  for (size_t s = 0; s < settings.size(); ++s) {
    changed[s] = summarise(resultsOf(trials, s, true));
    control[s] = summarise(resultsOf(trials, s, false));
    const bool histogram = settings[s].kind == freespace::ClassifierKind::kHistogram;
    const ConstancySummary& c = changed[s];
    md += "| " + std::string(freespace::name(settings[s].kind)) + " | " +
          freespace::spaceChoiceName(settings[s].choice) + " | " +
          fmt("%.3f ± %.3f | ", c.auto_laser, c.auto_laser_sd) +
          fmt("%.3f ± %.3f | ", c.auto_truth, c.auto_truth_sd) + oracleCell(c, histogram) +
          fmt(" | %.3f | %.3f | %.3f |\n", c.oracle_truth, control[s].auto_laser,
              control[s].oracle_laser);
    for (int w = 0; w < 2; ++w) {
      const ConstancySummary& x = w == 0 ? changed[s] : control[s];
      out.csv += std::string(w == 0 ? "maze-normal-lamp-colour" : "maze-normal") + "," +
                 freespace::name(settings[s].kind) + "," +
                 freespace::spaceChoiceName(settings[s].choice) + "," + std::to_string(x.runs) +
                 fmt(",%.4f,%.4f", x.auto_laser, x.auto_laser_sd) +
                 fmt(",%.4f,%.4f", x.auto_truth, x.auto_truth_sd) +
                 fmt(",%.4f,%.4f,%.4f", x.oracle_laser, x.oracle_laser_sd, x.oracle_truth) + "," +
                 std::to_string(x.oracle_n) + fmt(",%.3g\n", x.oracle_theta);
    }
  }
  // Each constancy against nRGB with the same classifier, seed by seed.
  md += "\n## Against normalised RGB, under the changing colour\n\n";
  md +=
      "ΔF = F(space) − F(nrgb), same classifier: the automatic choices' mean ± sd of the "
      "per-seed differences, and the difference of the oracles' best means. Target: "
      "ΔF ≥ 0.05.\n\n";
  md +=
      "| classifier | space | ΔF automatic (laser) | ΔF automatic (truth) | ΔF oracle (laser) "
      "| ΔF oracle (truth) | ≥ 0.05 (automatic, laser) |\n|---|---|---|---|---|---|---|\n";
  for (size_t s = 0; s < settings.size(); ++s) {
    if (settings[s].choice.constancy == freespace::ColourConstancy::kNone) continue;
    size_t base = s;
    for (size_t k = 0; k < settings.size(); ++k) {
      if (settings[k].kind == settings[s].kind &&
          settings[k].choice.constancy == freespace::ColourConstancy::kNone &&
          settings[k].choice.space == freespace::FeatureSpace::kNormalizedRgb)
        base = k;
    }
    if (base == s) continue;
    std::vector<double> dl, dt;
    for (const ConstancyTrial& t : trials) {
      if (!usable(t) || !t.changed.settings[s].ok || !t.changed.settings[base].ok) continue;
      dl.push_back(t.changed.settings[s].auto_f_laser - t.changed.settings[base].auto_f_laser);
      dt.push_back(t.changed.settings[s].auto_f_truth - t.changed.settings[base].auto_f_truth);
    }
    const Stat l = stat(dl), t = stat(dt);
    md += "| " + std::string(freespace::name(settings[s].kind)) + " | " +
          freespace::spaceChoiceName(settings[s].choice) + " | " +
          fmt("%+.3f ± %.3f | ", l.mean, l.sd) + fmt("%+.3f ± %.3f | ", t.mean, t.sd) +
          fmt("%+.3f | %+.3f | ", changed[s].oracle_laser - changed[base].oracle_laser,
              changed[s].oracle_truth - changed[base].oracle_truth) +
          (dl.empty()       ? "n/a"
           : l.mean >= 0.05 ? "yes"
                            : "no") +
          " |\n";
  }
  const Stat lc = stat(label_changed), ln = stat(label_control);
  md += "\nThe change splits the views as the world file says: " + std::to_string(train_same) +
        " of " + std::to_string(train_total) +
        " training views are bit for bit the control's (the same seed under the same light), " +
        std::to_string(test_changed) + " of " + std::to_string(test_total) +
        " test views are not. The laser's labels against the truth: F " +
        fmt("%.3f ± %.3f (changing colour), ", lc.mean, lc.sd) +
        fmt("%.3f ± %.3f (control).\n", ln.mean, ln.sd);
  const int failed = static_cast<int>(std::count_if(
      trials.begin(), trials.end(), [](const ConstancyTrial& t) { return !usable(t); }));
  if (failed > 0) md += std::to_string(failed) + " run(s) failed and are left out.\n";
  return out;
}

}  // namespace autochroma::app
