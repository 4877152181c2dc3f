#include "app/sim/freespace_automatic_tables.hpp"

#include <algorithm>
#include <cstdio>
#include <map>

#include "app/sim/experiment_tables.hpp"

namespace autochroma::app {
namespace {

std::string fmt(const char* f, double a, double b = 0, double c = 0, double d = 0) {
  char s[160];
  std::snprintf(s, sizeof s, f, a, b, c, d);
  return s;
}

std::string nText(freespace::ClassifierKind kind, freespace::FeatureSpace space, int n) {
  if (kind != freespace::ClassifierKind::kHistogram) return std::to_string(n);
  return std::to_string(n) + (freespace::histogramDims(space) == 3 ? "³" : "²");
}

// The chosen settings over the runs: each n with how many runs chose it, and
// the median Θ.
std::string chosenText(const std::vector<ChosenSetting>& chosen) {
  std::map<int, int> counts;
  std::vector<double> thetas;
  for (const ChosenSetting& c : chosen) {
    ++counts[c.n];
    thetas.push_back(c.theta);
  }
  if (chosen.empty()) return "n/a";
  std::sort(thetas.begin(), thetas.end());
  std::string out = "{";
  bool first = true;
  for (const auto& [n, count] : counts) {
    out += (first ? "" : ", ") + nText(chosen.front().kind, chosen.front().space, n) +
           (counts.size() > 1 ? " ×" + std::to_string(count) : "");
    first = false;
  }
  return out + fmt(", %.2g}", thetas[thetas.size() / 2]);
}

std::string oracleText(const OracleCell& o, const SweepSetting& setting) {
  if (o.mean < 0) return "n/a";
  return fmt("%.3f ± %.3f {", o.mean, o.sd) + nText(setting.kind, setting.space, o.n) +
         fmt(", %.2g}", o.theta);
}

// The mode of the overall choice, e.g. "hist hs ×5, gmm nrgb ×1".
std::string overallText(const std::vector<ChosenSetting>& chosen) {
  std::map<std::string, int> counts;
  std::vector<std::string> order;
  for (const ChosenSetting& c : chosen) {
    const std::string what =
        std::string(freespace::name(c.kind)) + " " + std::string(freespace::name(c.space));
    if (counts[what]++ == 0) order.push_back(what);
  }
  std::string out;
  for (const std::string& what : order)
    out += (out.empty() ? "" : ", ") + what + " ×" + std::to_string(counts[what]);
  return out;
}

}  // namespace

AutomaticTables automaticTables(const std::vector<AutomaticRun>& runs,
                                const std::vector<std::vector<OracleCell>>& oracle,
                                const std::vector<std::string>& maze_names, bool with_cpu) {
  const std::vector<SweepSetting> settings = sweepSettings();
  AutomaticTables t;
  std::string& md = t.markdown;
  t.csv =
      "maze,classifier,space,auto_mean_f,auto_sd,auto_n,auto_theta_median,oracle_mean_f,oracle_sd,"
      "oracle_n,oracle_theta,gap,auto_lut_mean_f,auto_lut_sd" +
      std::string(with_cpu ? ",selection_cpu_s\n" : "\n");
  md += "## Automatic choices beside the best setting on the test views\n\n";
  md +=
      "Each run chooses n and Θ by 7-fold cross-validation over its 14 training views, the "
      "folds stretches of the route, and never looks at its test views (`autochroma freespace` "
      "by default). F on the test views is measured as the sweep measures it, so the automatic "
      "and the best columns compare like with like. Automatic: mean ± sd over the runs, the n "
      "chosen (×runs) and the median Θ. Best: the one (n, Θ) of highest mean F on the test "
      "views, which no robot can know. Gap: automatic − best.\n\n";
  md +=
      "| maze | classifier | space | automatic F {n, Θ} | best on the test views F {n, Θ} | "
      "gap |\n|---|---|---|---|---|---|\n";
  for (size_t m = 0; m < maze_names.size(); ++m) {
    for (size_t s = 0; s < settings.size(); ++s) {
      std::vector<double> f;
      std::vector<ChosenSetting> chosen;
      for (const AutomaticRun& r : runs) {
        if (r.maze != static_cast<int>(m)) continue;
        chosen.push_back(r.choices->per_setting[s]);
        f.push_back(r.choices->per_setting[s].f);
      }
      const Stat a = stat(f);
      const OracleCell& o = oracle[m][s];
      const double gap = a.mean - o.mean;
      const std::string kind = freespace::name(settings[s].kind);
      const std::string space(freespace::name(settings[s].space));
      md += "| " + maze_names[m] + " | " + kind + " | " + space + " | " +
            fmt("%.3f ± %.3f ", a.mean, a.sd) + chosenText(chosen) + " | " +
            oracleText(o, settings[s]) + " | " + fmt("%+.3f", gap) + " |\n";
      std::vector<int> ns;
      for (const ChosenSetting& c : chosen)
        ns.push_back(c.n);
      std::sort(ns.begin(), ns.end());
      std::vector<double> thetas;
      for (const ChosenSetting& c : chosen)
        thetas.push_back(c.theta);
      std::sort(thetas.begin(), thetas.end());
      t.csv += maze_names[m] + "," + kind + "," + space + "," + fmt("%.4f,%.4f,", a.mean, a.sd) +
               (ns.empty() ? "" : std::to_string(ns[ns.size() / 2])) + "," +
               (thetas.empty() ? "" : fmt("%.3g", thetas[thetas.size() / 2])) + "," +
               fmt("%.4f,%.4f,", o.mean, o.sd) + std::to_string(o.n) + "," +
               fmt("%.3g,%.4f,,", o.theta, gap) + (with_cpu ? ",\n" : "\n");
    }
  }
  md += "\n## Everything chosen (what `autochroma freespace` does by default)\n\n";
  md +=
      "The classifier and colour space are chosen too, by the same cross-validation: the "
      "setting of highest mean F over the folds. F is measured as above, and also through the "
      "robot's lookup table (7 bits a channel; the trainer's own score). Best: the highest "
      "mean F of any fixed setting on the test views." +
      std::string(with_cpu ? " CPU: the selection's own, per run.\n\n" : "\n\n");
  md +=
      "| maze | chosen (×runs) | F | F through the lookup table | best on the test views | "
      "gap |" +
      std::string(with_cpu ? " selection CPU s |\n|---|---|---|---|---|---|---|\n"
                           : "\n|---|---|---|---|---|---|\n");
  for (size_t m = 0; m < maze_names.size(); ++m) {
    std::vector<ChosenSetting> chosen;
    std::vector<double> f, lut, cpu;
    for (const AutomaticRun& r : runs) {
      if (r.maze != static_cast<int>(m)) continue;
      chosen.push_back(r.choices->overall);
      f.push_back(r.choices->overall.f);
      lut.push_back(r.choices->overall_trained.f);
      cpu.push_back(r.choices->selection_cpu_s);
    }
    size_t best = 0;
    for (size_t s = 1; s < settings.size(); ++s)
      if (oracle[m][s].mean > oracle[m][best].mean) best = s;
    const Stat a = stat(f);
    const Stat l = stat(lut);
    const Stat c = stat(cpu);
    const OracleCell& o = oracle[m][best];
    md += "| " + maze_names[m] + " | " + overallText(chosen) + " | " +
          fmt("%.3f ± %.3f | %.3f ± %.3f | ", a.mean, a.sd, l.mean, l.sd) +
          std::string(freespace::name(settings[best].kind)) + " " +
          std::string(freespace::name(settings[best].space)) + " " + oracleText(o, settings[best]) +
          " | " + fmt("%+.3f |", a.mean - o.mean) +
          (with_cpu ? fmt(" %.1f |\n", c.mean) : std::string("\n"));
    t.csv += maze_names[m] + ",auto,auto," + fmt("%.4f,%.4f,,,", a.mean, a.sd) +
             fmt("%.4f,%.4f,", o.mean, o.sd) + std::to_string(o.n) + "," +
             fmt("%.3g,%.4f,", o.theta, a.mean - o.mean) + fmt("%.4f,%.4f", l.mean, l.sd) +
             (with_cpu ? fmt(",%.2f\n", c.mean) : "\n");
  }
  md += "\n## Before and after cross-validation\n\n";
  md +=
      "Through the trainer and its lookup table, against the laser's labels. Before: Θ of best "
      "F on 4 held-out training views interleaved with the other 10 (five steps a decade), K "
      "by BIC up to 8, bins as given (12 for nRGB, 16 for RGB). After: n and Θ by "
      "cross-validation over route stretches (K = 3 kept where it was given).\n\n";
  md += "| setting | Map 1 before | Map 1 after | Map 2 before | Map 2 after |\n";
  md += "|---|---|---|---|---|\n";
  if (!runs.empty()) {
    const size_t rows = runs.front().choices->before.size();
    for (size_t i = 0; i < rows; ++i) {
      md += "| " + runs.front().choices->before[i].what + " |";
      for (size_t m = 0; m < maze_names.size(); ++m) {
        std::vector<double> before, after;
        for (const AutomaticRun& r : runs) {
          if (r.maze != static_cast<int>(m)) continue;
          before.push_back(r.choices->before[i].f);
          after.push_back(r.choices->after[i].f);
        }
        const Stat b = stat(before);
        const Stat a = stat(after);
        md += fmt(" %.3f ± %.3f | %.3f ± %.3f |", b.mean, b.sd, a.mean, a.sd);
      }
      md += "\n";
    }
  }
  md += "\n";
  return t;
}

}  // namespace autochroma::app
