// The drive experiment's CSVs: every row has the columns its header names,
// so a reader that goes by the header reads the right numbers; and no
// wall-clock time is in the tables (it is in the timings CSV), so they are
// the same on any machine, sharded or not.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>
#include <string>
#include <vector>

#include "app/sim/freespace_drive_report.hpp"

namespace autochroma::app {
namespace {

size_t columns(const std::string& line) {
  return static_cast<size_t>(std::count(line.begin(), line.end(), ',')) + 1;
}

void expectRowsMatchTheHeader(const std::string& csv) {
  std::istringstream in(csv);
  std::string header, line;
  ASSERT_TRUE(std::getline(in, header));
  int rows = 0;
  while (std::getline(in, line)) {
    ++rows;
    EXPECT_EQ(columns(line), columns(header)) << header << "\n" << line;
  }
  EXPECT_GT(rows, 0) << csv;
}

TEST(DriveTables, EveryCsvRowHasTheHeadersColumns) {
  std::vector<DriveTrial> trials(1);  // a trial holds its driver: not copyable
  trials[0].world = "maze-normal";
  trials[0].run.waypoints = 7;
  trials[0].run.reached = 7;
  trials[0].visited = 6;
  const DriveTables tables =
      driveTables({summarise(freespace::drive::Sensing::kCamera, {&trials[0]})}, trials, "notes\n");
  expectRowsMatchTheHeader(tables.trials_csv);
  expectRowsMatchTheHeader(tables.summary_csv);
  // The truth's visited count sits under its own name.
  EXPECT_NE(tables.trials_csv.find("reached_blocked,visited,given_up"), std::string::npos);
  EXPECT_NE(tables.trials_csv.find("maze-normal,camera,1,0,7,7,0,6,"), std::string::npos)
      << tables.trials_csv;
}

TEST(DriveTables, WallClockTimeIsOnlyInTheTimings) {
  std::vector<DriveTrial> trials(2);
  for (size_t i = 0; i < trials.size(); ++i) {
    trials[i].world = "maze-normal";
    trials[i].route = static_cast<int>(i);
    trials[i].run.waypoints = 7;
    trials[i].run.time_s = 20.0;
  }
  trials[0].run.wall_time_s = 1.25;
  trials[1].run.wall_time_s = 0.1 + 0.2;
  const DriveTables a = driveTables(
      {summarise(freespace::drive::Sensing::kCamera, {&trials[0], &trials[1]})}, trials, "n\n");
  for (const std::string* text : {&a.markdown, &a.summary_csv, &a.trials_csv})
    EXPECT_EQ(text->find("wall"), std::string::npos) << *text;
  // Other wall-clock times: the same tables.
  trials[0].run.wall_time_s = 99.0;
  const DriveTables b = driveTables(
      {summarise(freespace::drive::Sensing::kCamera, {&trials[0], &trials[1]})}, trials, "n\n");
  EXPECT_EQ(a.markdown, b.markdown);
  EXPECT_EQ(a.summary_csv, b.summary_csv);
  EXPECT_EQ(a.trials_csv, b.trials_csv);
  const std::string timings = driveTimingsCsv(trials);
  expectRowsMatchTheHeader(timings);
  EXPECT_EQ(timings,
            "world,robot,seed,route,wall_s\nmaze-normal,camera,1,0,99\n"
            "maze-normal,camera,1,1,0.30000000000000004\n");
}

}  // namespace
}  // namespace autochroma::app
