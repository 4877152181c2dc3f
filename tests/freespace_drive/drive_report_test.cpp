// The drive experiment's CSVs: every row has the columns its header names,
// so a reader that goes by the header reads the right numbers.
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

}  // namespace
}  // namespace autochroma::app
