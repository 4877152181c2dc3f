#include "app/sim/illumination_tables.hpp"

#include <algorithm>
#include <map>
#include <set>

#include "app/sim/run_report.hpp"

namespace autochroma::app {
namespace {

constexpr double kBelow = 0.90;           // "a change that drops accuracy below 90 %"
constexpr double kRecoveredShare = 0.97;  // "97 % of what a ground-truth map scores"
constexpr double kNeededDrop = 0.10;      // a colour's recall lost that calls for relearning
constexpr double kTailS = 30.0;           // "recovered": the run's last this many seconds

double meanOf(const std::vector<double>& v) {
  if (v.empty()) return 0.0;
  double s = 0;
  for (double x : v)
    s += x;
  return s / static_cast<double>(v.size());
}

double median(std::vector<double> v) {
  if (v.empty()) return -1.0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string names(const std::vector<int>& colors, const std::vector<std::string>& all) {
  std::string s;
  for (int c : colors)
    s += (s.empty() ? "" : " ") + all[static_cast<size_t>(c)];
  return s.empty() ? "-" : s;
}

std::string seconds(double s) {
  return s < 0 ? std::string("-") : fmt("%.1f", s);
}

}  // namespace

ChangeFigures changeFigures(const IlluminationTrial& t) {
  ChangeFigures f;
  if (!t.ok || t.change_s < 0) return f;
  f.ok = true;
  std::vector<double> before, after_frozen, tail;
  for (const AccuracySample& s : t.accuracy) {
    if (s.t_s < t.change_s) before.push_back(s.current);
    if (s.t_s >= t.change_end_s) after_frozen.push_back(s.frozen);
    if (s.t_s >= t.end_s - kTailS) tail.push_back(s.current);
    if (f.below90_s < 0 && s.t_s >= t.change_s && s.frozen < kBelow) f.below90_s = s.t_s;
  }
  f.before = meanOf(before);
  f.just_after = meanOf(after_frozen);
  f.recovered = meanOf(tail);
  f.gt_after = t.gt_after;
  f.drop_points = 100.0 * (f.before - f.just_after);
  // Detected: a colour failed, or the monitor saw a global change.
  std::vector<double> alarms;
  for (const HealthFailure& h : t.failures)
    alarms.push_back(h.t_s);
  alarms.insert(alarms.end(), t.global_changes.begin(), t.global_changes.end());
  // A relearning begins in the frame the change is seen, so it counts too.
  for (const RelearnRecord& r : t.relearnings) {
    if (!r.retry) alarms.push_back(r.t_s);
  }
  std::sort(alarms.begin(), alarms.end());
  double first_failure = -1;
  for (double a : alarms) {
    if (a < t.change_s) {
      ++f.false_alarms_before;
    } else if (first_failure < 0) {
      first_failure = a;
    }
  }
  std::set<int> relearnt;
  for (const RelearnRecord& r : t.relearnings) {
    if (r.t_s < t.change_s) continue;
    f.triggered = true;
    relearnt.insert(r.colors.begin(), r.colors.end());
  }
  f.triggered = f.triggered || first_failure >= 0;
  f.relearnt.assign(relearnt.begin(), relearnt.end());
  if (first_failure >= 0 && f.below90_s >= 0)
    f.detection_s = std::max(0.0, first_failure - f.below90_s);
  // Recovered: from the change's end, the first sample after which every
  // sample stays at or above the share of the new ground truth.
  const double bar = kRecoveredShare * t.gt_after;
  for (size_t i = t.accuracy.size(); i-- > 0;) {
    const AccuracySample& s = t.accuracy[i];
    if (s.t_s < t.change_s || s.current < bar) break;
    f.recover_s = std::max(0.0, s.t_s - t.change_end_s);
  }
  for (size_t c = 0; c < t.recall_before.size() && c < t.recall_after.size(); ++c) {
    if (t.recall_before[c] >= 0 && t.recall_before[c] - t.recall_after[c] > kNeededDrop)
      f.needed.push_back(static_cast<int>(c));
  }
  std::vector<double> loc_before, loc_after;
  for (const PoseErrorSample& p : t.pose_error)
    (p.t_s < t.change_s ? loc_before : loc_after).push_back(p.error_m);
  f.loc_before_m = meanOf(loc_before);
  f.loc_after_m = meanOf(loc_after);
  f.loc_ratio = f.loc_before_m > 0 ? f.loc_after_m / f.loc_before_m : 0.0;
  return f;
}

ConstantFigures constantFigures(const IlluminationTrial& t) {
  ConstantFigures f;
  if (!t.ok) return f;
  f.ok = true;
  f.operating_s = std::max(0.0, t.end_s - t.learning_done_s);
  f.alarms = static_cast<int>(t.failures.size() + t.global_changes.size());
  for (const RelearnRecord& r : t.relearnings)
    f.relearnings += r.retry ? 0 : 1;
  return f;
}

ExperimentTables illuminationTables(const std::vector<IlluminationTrial>& changing,
                                    const std::vector<IlluminationTrial>& constant) {
  std::string md =
      "# Changing light: detection and relearning\n\n"
      "Each trial learns under the world's own light, then works on (patrols the test points); "
      "the world's lighting schedule starts " +
      (changing.empty()
           ? std::string("after learning")
           : fmt("%.0f s", changing.front().job.change_after_s) + " after learning ended") +
      ". Accuracy on the test views under the light in force (mean over seeds, %): before the "
      "change; just after, the map the robot had (frozen) under the new light; recovered, the "
      "robot's map over the run's last 30 s; GT new, a ground-truth map built under the new "
      "light. Detection: seconds from the frozen map's accuracy falling below 90 % to the "
      "first alarm: a colour failing, a global change or a relearning (median / max over the "
      "trials where both happened). Recover: "
      "seconds from the change's end until the robot's map stays at or above 97 % of GT new "
      "(median / max; trials that never did in brackets). Needed: colours whose recall with "
      "the frozen map fell by over 10 points. Localisation: mean position error after the "
      "change over before it.\n\n"
      "| schedule | trials | drop (pts) | triggered | detection (s) | before | just after | "
      "recovered | GT new | recovered / GT | recover (s) | relearnt / needed | localisation "
      "ratio |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  std::string csv =
      "kind,label,seed,ok,learning_done_s,change_s,change_end_s,end_s,drop_points,triggered,"
      "below90_s,detection_s,before,just_after,recovered,gt_after,recover_s,relearnt,needed,"
      "loc_before_m,loc_after_m,loc_ratio,false_alarms_before,operating_s,alarms,relearnings\n";
  std::vector<std::string> labels;
  for (const IlluminationTrial& t : changing) {
    if (std::find(labels.begin(), labels.end(), t.job.label) == labels.end())
      labels.push_back(t.job.label);
  }
  for (const std::string& label : labels) {
    int n = 0, ok = 0, triggered = 0, never = 0;
    std::vector<double> drop, det, before, just, rec, gt, ratio, recover, loc;
    int relearnt = 0, needed = 0, relearnt_needed = 0;
    for (const IlluminationTrial& t : changing) {
      if (t.job.label != label) continue;
      ++n;
      const ChangeFigures f = changeFigures(t);
      csv += "changing," + label + "," + std::to_string(t.job.seed) + "," + (f.ok ? "1" : "0") +
             "," +
             fmt("%.1f,%.1f,%.1f,%.1f", t.learning_done_s, t.change_s, t.change_end_s, t.end_s) +
             "," + fmt("%.2f", f.drop_points) + "," + (f.triggered ? "1" : "0") + "," +
             fmt("%.1f,%.1f,%.4f,%.4f", f.below90_s, f.detection_s, f.before, f.just_after) + "," +
             fmt("%.4f,%.4f,%.1f", f.recovered, f.gt_after, f.recover_s) + "," +
             names(f.relearnt, t.colors) + "," + names(f.needed, t.colors) + "," +
             fmt("%.4f,%.4f,%.3f", f.loc_before_m, f.loc_after_m, f.loc_ratio) + "," +
             std::to_string(f.false_alarms_before) + ",,,\n";
      if (!f.ok) continue;
      ++ok;
      triggered += f.triggered ? 1 : 0;
      drop.push_back(f.drop_points);
      if (f.detection_s >= 0) det.push_back(f.detection_s);
      before.push_back(100 * f.before);
      just.push_back(100 * f.just_after);
      rec.push_back(100 * f.recovered);
      gt.push_back(100 * f.gt_after);
      ratio.push_back(f.gt_after > 0 ? f.recovered / f.gt_after : 0);
      if (f.recover_s >= 0) {
        recover.push_back(f.recover_s);
      } else {
        ++never;
      }
      loc.push_back(f.loc_ratio);
      relearnt += static_cast<int>(f.relearnt.size());
      needed += static_cast<int>(f.needed.size());
      for (int c : f.relearnt)
        relearnt_needed += std::count(f.needed.begin(), f.needed.end(), c) > 0 ? 1 : 0;
    }
    const auto maxOf = [](const std::vector<double>& v) {
      return v.empty() ? -1.0 : *std::max_element(v.begin(), v.end());
    };
    md += "| " + label + " | " + std::to_string(ok) + "/" + std::to_string(n) + " | " +
          fmt("%.1f", meanOf(drop)) + " | " + std::to_string(triggered) + "/" + std::to_string(ok) +
          " | " + seconds(median(det)) + " / " + seconds(maxOf(det)) + " | " +
          fmt("%.1f", meanOf(before)) + " | " + fmt("%.1f", meanOf(just)) + " | " +
          fmt("%.1f", meanOf(rec)) + " | " + fmt("%.1f", meanOf(gt)) + " | " +
          fmt("%.3f", meanOf(ratio)) + " | " + seconds(median(recover)) + " / " +
          seconds(maxOf(recover)) + (never > 0 ? " (" + std::to_string(never) + " never)" : "") +
          " | " + std::to_string(relearnt) + " / " + std::to_string(needed) + " (" +
          std::to_string(relearnt_needed) + " both) | " + fmt("%.2f", meanOf(loc)) + " |\n";
  }
  md +=
      "\n## Constant light: false alarms\n\n"
      "The same robots under constant light, operating after learning: alarms are global changes "
      "and colours the "
      "monitor declared Failed, relearnings what automatic relearning started.\n\n"
      "| world | trials | operating (min) | alarms | relearnings | alarms per hour |\n"
      "|---|---|---|---|---|---|\n";
  std::vector<std::string> worlds;
  for (const IlluminationTrial& t : constant) {
    if (std::find(worlds.begin(), worlds.end(), t.job.label) == worlds.end())
      worlds.push_back(t.job.label);
  }
  double all_s = 0;
  int all_alarms = 0, all_relearn = 0, all_n = 0;
  for (const std::string& w : worlds) {
    double s = 0;
    int n = 0, alarms = 0, relearnings = 0;
    for (const IlluminationTrial& t : constant) {
      if (t.job.label != w) continue;
      const ConstantFigures f = constantFigures(t);
      csv += "constant," + w + "," + std::to_string(t.job.seed) + "," + (f.ok ? "1" : "0") + "," +
             fmt("%.1f", t.learning_done_s) + ",,," + fmt("%.1f", t.end_s) + ",,,,,,,,,,,,,,,," +
             fmt("%.1f", f.operating_s) + "," + std::to_string(f.alarms) + "," +
             std::to_string(f.relearnings) + "\n";
      if (!f.ok) continue;
      ++n;
      s += f.operating_s;
      alarms += f.alarms;
      relearnings += f.relearnings;
    }
    all_s += s;
    all_alarms += alarms;
    all_relearn += relearnings;
    all_n += n;
    md += "| " + w + " | " + std::to_string(n) + " | " + fmt("%.1f", s / 60) + " | " +
          std::to_string(alarms) + " | " + std::to_string(relearnings) + " | " +
          fmt("%.2f", s > 0 ? alarms / (s / 3600) : 0.0) + " |\n";
  }
  if (!worlds.empty()) {
    md += "| all | " + std::to_string(all_n) + " | " + fmt("%.1f", all_s / 60) + " | " +
          std::to_string(all_alarms) + " | " + std::to_string(all_relearn) + " | " +
          fmt("%.2f", all_s > 0 ? all_alarms / (all_s / 3600) : 0.0) + " |\n";
  }
  return {md, csv};
}

}  // namespace autochroma::app
