#include "app/sim/freespace_drive_report.hpp"

#include <algorithm>
#include <cstdio>

#include "app/json_writer.hpp"
#include "app/sim/experiment_record.hpp"

namespace autochroma::app {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v.size() % 2 == 1 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

std::string percent(int part, int whole) {
  char s[32];
  std::snprintf(s, sizeof s, "%.0f %%", whole > 0 ? 100.0 * part / whole : 0.0);
  return s;
}

}  // namespace

std::string driveTrialJson(const DriveTrial& t, const std::string& model_source) {
  JsonWriter j;
  j.beginObject();
  j.field("world", t.world);
  j.field("sensing", std::string(freespace::drive::toString(t.sensing)));
  j.field("model_source", model_source);
  j.field("seed", static_cast<long long>(t.seed));
  j.field("route", t.route);
  j.field("waypoints", t.run.waypoints);
  j.field("reached", t.run.reached);
  j.field("given_up", t.run.given_up);
  j.field("reached_where_the_body_did_not_fit", t.run.reached_blocked);
  j.field("visited_truth", t.visited);
  j.field("completed", t.run.completed);
  j.field("collisions", static_cast<long long>(t.collisions));
  j.field("contact_s", t.contact_s);
  j.field("min_clearance_m", t.min_clearance_m);
  j.field("median_clearance_m", t.median_clearance_m);
  j.field("time_s", t.run.time_s);
  j.field("wall_time_s", t.run.wall_time_s);
  j.field("travelled_m", t.travelled_m);
  const auto& s = t.run.stats;
  j.field("views_fused", s.views_fused);
  j.field("scans_used", s.scans_used);
  j.field("cycles", s.cycles);
  j.field("cycles_turning_on_the_spot", s.cycles_turning);
  j.field("bumps_felt", s.bumps_felt);
  j.endObject();
  return j.str() + "\n";
}

std::string driveTrialSummary(const DriveTrial& t) {
  char line[300];
  std::snprintf(line, sizeof line,
                "%s route %d (%s, seed %llu): %s, %zu/%zu waypoints, %u collisions, clearance min "
                "%.2f m median %.2f m, %.1f s (%.1f s wall)",
                t.world.c_str(), t.route, freespace::drive::toString(t.sensing),
                static_cast<unsigned long long>(t.seed),
                t.run.completed ? "completed" : "not completed", t.run.reached, t.run.waypoints,
                t.collisions, t.min_clearance_m, t.median_clearance_m, t.run.time_s,
                t.run.wall_time_s);
  return line;
}

std::string driveTrialMarkdown(const DriveTrial& t, const std::string& model_source) {
  std::string md = "# Drive: " + t.world + ", route " + std::to_string(t.route) + ", " +
                   freespace::drive::toString(t.sensing) + "\n\n";
  if (!model_source.empty()) md += "Model: " + model_source + "\n\n";
  char row[400];
  md +=
      "| completed | waypoints | collisions | contact | clearance min | clearance median | time | "
      "driven |\n";
  md += "|---|---|---|---|---|---|---|---|\n";
  std::snprintf(
      row, sizeof row,
      "| %s | %zu/%zu (%zu given up) | %u | %.1f s | %.2f m | %.2f m | %.1f s | %.1f m |\n",
      t.run.completed ? "yes" : "no", t.run.reached, t.run.waypoints, t.run.given_up, t.collisions,
      t.contact_s, t.min_clearance_m, t.median_clearance_m, t.run.time_s, t.travelled_m);
  md += row;
  md +=
      "\nClearance is the body's edge to the nearest wall or crate, from the simulator's truth "
      "(the robot never sees it). drive.png: the true path (blue), the path the robot believed "
      "(orange), its map, the waypoints (green reached, red not) and collisions (red rings).\n";
  return md;
}

DriveSummary summarise(freespace::drive::Sensing sensing,
                       const std::vector<const DriveTrial*>& trials) {
  DriveSummary s;
  s.sensing = sensing;
  std::vector<double> mins, medians;
  double time = 0;
  s.min_clearance_m = trials.empty() ? 0.0 : 1e9;
  for (const DriveTrial* t : trials) {
    ++s.trials;
    if (t->run.completed) ++s.completed;
    if (t->run.completed && t->collisions == 0) ++s.completed_without_collision;
    s.waypoints += static_cast<int>(t->run.waypoints);
    s.reached += static_cast<int>(t->run.reached);
    s.reached_blocked += static_cast<int>(t->run.reached_blocked);
    s.visited += static_cast<int>(t->visited);
    if (t->visited == t->run.waypoints) ++s.routes_visited;
    s.collisions += static_cast<int>(t->collisions);
    if (t->collisions > 0) ++s.trials_with_collision;
    s.min_clearance_m = std::min(s.min_clearance_m, t->min_clearance_m);
    mins.push_back(t->min_clearance_m);
    medians.push_back(t->median_clearance_m);
    time += t->run.time_s;
  }
  s.median_min_clearance_m = median(mins);
  s.median_clearance_m = median(medians);
  if (s.trials > 0) {
    s.mean_time_s = time / s.trials;
  }
  return s;
}

DriveTables driveTables(const std::vector<DriveSummary>& summaries,
                        const std::vector<DriveTrial>& trials, const std::string& notes) {
  DriveTables out;
  std::string& md = out.markdown;
  md += "# Free-space drive (issue 28, item 5)\n\n";
  md +=
      "| robot | routes | completed | completed, no collision | waypoints reached (of them, as "
      "near as its map allowed) | truth: waypoints visited (routes) | collisions (routes with "
      "any) | clearance min (median of routes' min) | clearance median | time per route |\n";
  md += "|---|---|---|---|---|---|---|---|---|---|\n";
  out.summary_csv =
      "robot,routes,completed,completed_without_collision,waypoints,reached,reached_blocked,"
      "visited,routes_visited,collisions,routes_with_collision,min_clearance_m,"
      "median_min_clearance_m,median_clearance_m,mean_time_s\n";
  for (const DriveSummary& s : summaries) {
    char row[700];
    std::snprintf(
        row, sizeof row,
        "| %s | %d | %s | %s | %s (%d) | %s (%s) | %d (%d) | %.2f m (%.2f m) | %.2f m | "
        "%.0f s |\n",
        freespace::drive::toString(s.sensing), s.trials, percent(s.completed, s.trials).c_str(),
        percent(s.completed_without_collision, s.trials).c_str(),
        percent(s.reached, s.waypoints).c_str(), s.reached_blocked,
        percent(s.visited, s.waypoints).c_str(), percent(s.routes_visited, s.trials).c_str(),
        s.collisions, s.trials_with_collision, s.min_clearance_m, s.median_min_clearance_m,
        s.median_clearance_m, s.mean_time_s);
    md += row;
    std::snprintf(row, sizeof row, "%s,%d,%d,%d,%d,%d,%d,%d,%d,%d,%d,%.4f,%.4f,%.4f,%.2f\n",
                  freespace::drive::toString(s.sensing), s.trials, s.completed,
                  s.completed_without_collision, s.waypoints, s.reached, s.reached_blocked,
                  s.visited, s.routes_visited, s.collisions, s.trials_with_collision,
                  s.min_clearance_m, s.median_min_clearance_m, s.median_clearance_m, s.mean_time_s);
    out.summary_csv += row;
  }
  md += "\n" + notes;
  out.trials_csv =
      "world,robot,seed,route,waypoints,reached,reached_blocked,visited,given_up,completed,"
      "collisions,"
      "contact_s,"
      "min_clearance_m,median_clearance_m,time_s,travelled_m,views_fused,cycles_turning\n";
  for (const DriveTrial& t : trials) {
    char row[400];
    std::snprintf(row, sizeof row,
                  "%s,%s,%llu,%d,%zu,%zu,%zu,%zu,%zu,%d,%u,%.2f,%.4f,%.4f,%.2f,%.2f,%d,%d\n",
                  t.world.c_str(), freespace::drive::toString(t.sensing),
                  static_cast<unsigned long long>(t.seed), t.route, t.run.waypoints, t.run.reached,
                  t.run.reached_blocked, t.visited, t.run.given_up, t.run.completed ? 1 : 0,
                  t.collisions, t.contact_s, t.min_clearance_m, t.median_clearance_m, t.run.time_s,
                  t.travelled_m, t.run.stats.views_fused, t.run.stats.cycles_turning);
    out.trials_csv += row;
  }
  return out;
}

std::string driveTimingsCsv(const std::vector<DriveTrial>& trials) {
  std::string csv = "world,robot,seed,route,wall_s\n";
  for (const DriveTrial& t : trials)
    csv += t.world + "," + freespace::drive::toString(t.sensing) + "," + std::to_string(t.seed) +
           "," + std::to_string(t.route) + "," + exactNumber(t.run.wall_time_s) + "\n";
  return csv;
}

}  // namespace autochroma::app
