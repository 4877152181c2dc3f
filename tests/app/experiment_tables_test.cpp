// The experiment tables' arithmetic on made-up runs: success rates, means and
// standard deviations, worst and best, and the ground-truth baseline.
#include "app/sim/experiment_tables.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace autochroma::app {
namespace {

LocalizationSummary error(double x_cm, double y_cm, double theta_deg) {
  LocalizationSummary s;
  s.ran = true;
  s.x_cm = x_cm;
  s.y_cm = y_cm;
  s.theta_deg = theta_deg;
  return s;
}

ExperimentRow trial(const std::string& config, uint64_t seed, bool success,
                    LocalizationSummary learnt, LocalizationSummary truth) {
  ExperimentRow r;
  r.job = {"worlds/configs/" + config + ".textproto", config, learning::ModelPolicy::kGaussHist,
           seed, true};
  r.ok = true;
  r.finished = true;
  r.planning_success = success;
  r.accuracy = 0.95;
  r.loc = learnt;
  r.baseline_loc = truth;
  return r;
}

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

TEST(ExperimentTables, StatIsTheMeanAndTheSampleStandardDeviation) {
  const Stat s = stat({2, 4, 4, 4, 5, 5, 7, 9});
  EXPECT_DOUBLE_EQ(s.mean, 5.0);
  EXPECT_NEAR(s.sd, 2.138, 1e-3);  // n - 1 in the denominator
  EXPECT_DOUBLE_EQ(s.min, 2.0);
  EXPECT_DOUBLE_EQ(s.max, 9.0);
  EXPECT_DOUBLE_EQ(stat({3}).sd, 0.0);
  EXPECT_DOUBLE_EQ(stat({}).mean, 0.0);
}

TEST(ExperimentTables, Table2AveragesPerConfigurationAndComparesWithTheGroundTruthMap) {
  const std::vector<ExperimentRow> rows = {
      trial("easy", 1, true, error(4, 6, 8), error(4, 6, 8)),
      trial("easy", 2, true, error(6, 6, 8), error(4, 6, 8)),
      trial("hard", 1, false, error(40, 20, 10), error(8, 4, 12)),
      trial("hard", 2, true, error(10, 8, 6), error(8, 4, 12)),
  };
  const ExperimentTables t = table2Tables({"easy", "hard"}, rows, 2);
  // Per configuration: success and the two maps' mean errors.
  EXPECT_TRUE(contains(t.markdown, "| easy | 100 | 5.0 | 6.0 | 8.0 | 4.0 | 6.0 | 8.0 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.markdown, "| hard | 50 | 25.0 | 14.0 | 8.0 | 8.0 | 4.0 | 12.0 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.markdown, "| worst (hard) | 50 |"));
  EXPECT_TRUE(contains(t.markdown, "| best (easy) | 100 |"));
  // The average over configurations: success 75 ± 35.4, X 15.0 against 6.0.
  EXPECT_TRUE(contains(t.markdown, "| avg | 75.0 ± 35.4 | 15.0 ± 14.1 | 10.0 ± 5.7 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.markdown, "| avg, ground-truth map | | 6.0 ± 2.8 | 5.0 ± 1.4 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.markdown, "2.50x in X, 2.00x in Y, 0.80x in θ")) << t.markdown;
  EXPECT_TRUE(contains(t.csv, "hard,50.0,25.00,14.00,8.00,8.00,4.00,12.00\n")) << t.csv;
}

TEST(ExperimentTables, Table2CountsARunThatFailedAsAPlanningFailure) {
  ExperimentRow broken = trial("only", 2, true, {}, {});
  broken.ok = false;
  broken.error = "worlds/configs/only.textproto:3:1: syntax error";
  const ExperimentTables t =
      table2Tables({"only"}, {trial("only", 1, true, error(5, 5, 5), error(5, 5, 5)), broken}, 2);
  EXPECT_TRUE(contains(t.markdown, "| only | 50 | 5.0 | 5.0 | 5.0 | 5.0 | 5.0 | 5.0 |"))
      << t.markdown;
}

TEST(ExperimentTables, RunsCsvHasOneLineAPerRunWithBothMapsErrors) {
  const std::string csv = runsCsv({trial("easy", 1, true, error(4, 6, 8), error(3, 5, 7))});
  EXPECT_TRUE(contains(csv, "loc_theta_deg,gt_loc_x_cm,gt_loc_y_cm,gt_loc_theta_deg,error\n"));
  EXPECT_TRUE(contains(csv,
                       "easy,gausshist,1,1,1,1,0.95000,0,0.0,4.00,6.00,8.00,3.00,5.00,"
                       "7.00,\"\"\n"))
      << csv;
  ExperimentRow no_test = trial("easy", 2, false, {}, {});
  EXPECT_TRUE(contains(runsCsv({no_test}), ",0,0.0,,,,,,,\"\"\n")) << runsCsv({no_test});
  // The wall-clock time is no column: it goes to the timings file.
  EXPECT_FALSE(contains(csv, "wall"));
}

TEST(ExperimentTables, Table1GivesMeanAndSpreadPerWorldAndModel) {
  std::vector<ExperimentRow> rows;
  for (const double accuracy : {0.90, 0.94}) {
    ExperimentRow r;
    r.job.label = "lab";
    r.job.policy = learning::ModelPolicy::kAllGauss;
    r.ok = true;
    r.finished = accuracy > 0.92;
    r.accuracy = accuracy;
    r.storage = 504;
    rows.push_back(r);
  }
  const ExperimentTables t = table1Tables({"lab"}, {learning::ModelPolicy::kAllGauss}, rows, 2);
  EXPECT_TRUE(contains(t.markdown, "| lab | allgauss | 92.00 ± 2.83 | 504 | 1/2 |")) << t.markdown;
  EXPECT_TRUE(contains(t.csv, "lab,allgauss,2,92.000,2.828,504\n")) << t.csv;
}

}  // namespace
}  // namespace autochroma::app
