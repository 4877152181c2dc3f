// What a drive trial and the drive experiment report: one trial's
// report.json and report.md (`autochroma freespace-drive`), and the
// experiment's table per robot with a CSV row per trial, and apart from
// them the trials' wall-clock times.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "app/sim/sim_freespace_drive.hpp"
#include "base/expected.hpp"

namespace autochroma::app {

std::string driveTrialJson(const DriveTrial& trial, const std::string& model_source);
std::string driveTrialMarkdown(const DriveTrial& trial, const std::string& model_source);
// One line: what `freespace-drive` prints at the end.
std::string driveTrialSummary(const DriveTrial& trial);

// Per robot, over its trials.
struct DriveSummary {
  freespace::drive::Sensing sensing = freespace::drive::Sensing::kCamera;
  int trials = 0;
  int completed = 0;  // every waypoint reached
  int completed_without_collision = 0;
  int waypoints = 0;
  int reached = 0;
  int reached_blocked = 0;  // of reached: as near as the robot's map allowed
  int visited = 0;          // truth: waypoints the true path passed within 0.5 m
  int routes_visited = 0;   // routes with every waypoint visited
  int collisions = 0;
  int trials_with_collision = 0;
  double min_clearance_m = 0.0;         // the least over all trials
  double median_min_clearance_m = 0.0;  // the median of the trials' least
  double median_clearance_m = 0.0;      // the median of the trials' medians
  double mean_time_s = 0.0;             // robot time per route
};
DriveSummary summarise(freespace::drive::Sensing sensing,
                       const std::vector<const DriveTrial*>& trials);

// The experiment's Markdown table (with its notes) and CSVs: per robot, and
// one row per trial.
struct DriveTables {
  std::string markdown;
  std::string summary_csv;
  std::string trials_csv;
};
DriveTables driveTables(const std::vector<DriveSummary>& summaries,
                        const std::vector<DriveTrial>& trials, const std::string& notes);
// The trials' wall-clock times, one line a trial: kept out of the tables,
// which are then the same for the same seeds on any machine, sharded or not.
std::string driveTimingsCsv(const std::vector<DriveTrial>& trials);

}  // namespace autochroma::app
