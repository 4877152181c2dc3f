// The parameter table: bound to the live structs, range-checked, persisted
// atomically, and a malformed file refused naming file:line.
#include "telemetry/param_table.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "app/robot_params.hpp"
#include "telemetry/param_file.hpp"

namespace autochroma::telemetry {
namespace {

using app::applyTunables;
using app::robotParamTable;
using app::RobotTunables;
using wire::kMaxParamNameLen;
using wire::ParamSpec;
using wire::ParamType;

std::string tempPath(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("autochroma_param_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void writeText(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

TEST(RobotParams, EveryEntryIsAValidMavlinkNameAndStartsAtTheStructDefault) {
  RobotTunables t;
  const ParamTable table = robotParamTable(t);
  EXPECT_GE(table.size(), 15U);
  for (size_t i = 0; i < table.size(); ++i) {
    const ParamSpec& s = table.spec(i);
    EXPECT_LE(s.name.size(), kMaxParamNameLen) << s.name;
    EXPECT_DOUBLE_EQ(table.value(i), s.default_value) << s.name;
  }
  for (const char* name :
       {"CL_TIME_COLOR", "CL_ANG_TH", "MAP_K_SIGMA", "FIT_TRIALS", "FIT_P_THRESH", "HIST_BINS_Y",
        "HIST_BINS_C", "PLAN_W_DIST", "PLAN_W_SIZE", "PLAN_W_UNIQUE", "FS_HIST_BINS", "FS_GMM_COMP",
        "FS_THETA"}) {
    EXPECT_TRUE(table.find(name).has_value()) << name;
  }
}

TEST(RobotParams, SetsReachTheLiveFieldsAndApplyToARun) {
  RobotTunables t;
  ParamTable table = robotParamTable(t);
  ASSERT_TRUE(table.set("CL_TIME_COLOR", 30).ok());
  ASSERT_TRUE(table.set("CL_ANG_TH", 3.0).ok());
  ASSERT_TRUE(table.set("MAP_K_SIGMA", 5).ok());
  ASSERT_TRUE(table.set("FIT_TRIALS", 50).ok());
  ASSERT_TRUE(table.set("FIT_P_THRESH", 0.1).ok());
  ASSERT_TRUE(table.set("HIST_BINS_Y", 24).ok());
  ASSERT_TRUE(table.set("HIST_BINS_C", 40).ok());
  ASSERT_TRUE(table.set("PLAN_W_UNIQUE", 3.5).ok());
  ASSERT_TRUE(table.set("CL_RECOVER", 1).ok());
  ASSERT_TRUE(table.set("CL_RECOVER_SPR", 0.8).ok());
  EXPECT_EQ(t.learning.time_per_color_s, 30);
  EXPECT_EQ(t.learning.rotation_limit_rad, 3.0);
  EXPECT_EQ(t.learning.map.sigma_gate, 5);
  EXPECT_EQ(t.learning.learner.fit.num_trials, 50);
  EXPECT_EQ(t.learning.learner.p_threshold, 0.1);
  EXPECT_EQ(t.learning.learner.histogram_bins, (std::array<uint16_t, 3>{24, 40, 40}));
  EXPECT_EQ(t.weights.unique, 3.5);

  color_learning::ColorLearningParams run;
  run.view.camera_height_m = 0.42;  // not a parameter: must survive
  planning::PlannerWeights weights;
  applyTunables(t, run, weights);
  EXPECT_EQ(run.time_per_color_s, 30);
  EXPECT_EQ(run.learner.fit.num_trials, 50);
  EXPECT_EQ(run.view.camera_height_m, 0.42);
  EXPECT_EQ(weights.unique, 3.5);
  // The recovery's switch and trigger reach the run (they once did not).
  EXPECT_TRUE(run.recovery.enabled);
  EXPECT_EQ(run.recovery.trigger_spread_m, 0.8);
}

TEST(ParamTable, RefusesOutOfRangeAndFractionalIntsNamingTheParameter) {
  RobotTunables t;
  ParamTable table = robotParamTable(t);
  auto r = table.set("CL_ANG_TH", 100.0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("CL_ANG_TH"), std::string::npos) << r.error();
  EXPECT_NE(r.error().find("outside"), std::string::npos) << r.error();
  EXPECT_EQ(t.learning.rotation_limit_rad, 6.283185307179586);  // unchanged
  auto f = table.set("FIT_TRIALS", 10.5);
  ASSERT_FALSE(f.ok());
  EXPECT_NE(f.error().find("whole"), std::string::npos) << f.error();
  EXPECT_FALSE(table.set("FIT_P_THRESH", std::nan("")).ok());
  auto u = table.set("NO_SUCH", 1);
  ASSERT_FALSE(u.ok());
  EXPECT_NE(u.error().find("NO_SUCH"), std::string::npos);
}

TEST(ParamTable, RefusesBadDefinitions) {
  ParamTable table;
  double x = 0;
  EXPECT_FALSE(
      table.add({"A_NAME_OF_17_CHAR", "", ParamType::kReal32, 0, 1, 0, ""}, bindField(x)).ok());
  EXPECT_TRUE(table.add({"X", "", ParamType::kReal32, 0, 1, 0, ""}, bindField(x)).ok());
  EXPECT_FALSE(table.add({"X", "", ParamType::kReal32, 0, 1, 0, ""}, bindField(x)).ok());
  EXPECT_FALSE(table.add({"Y", "", ParamType::kReal32, 1, 0, 0, ""}, bindField(x)).ok());
  EXPECT_FALSE(table.add({"Z", "", ParamType::kReal32, 0, 1, 2, ""}, bindField(x)).ok());
}

TEST(ParamFile, SavesAtomicallyAndReloads) {
  const std::string path = tempPath("params.txt");
  {
    RobotTunables t;
    ParamTable table = robotParamTable(t);
    ASSERT_TRUE(table.set("CL_TIME_COLOR", 12.5).ok());
    ASSERT_TRUE(table.set("FS_GMM_COMP", 5).ok());
    ASSERT_TRUE(saveParamFile(table, path).ok());
  }
  RobotTunables t;
  ParamTable table = robotParamTable(t);
  auto loaded = loadParamFile(table, path);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  EXPECT_EQ(t.learning.time_per_color_s, 12.5);
  EXPECT_EQ(table.value(*table.find("FS_GMM_COMP")), 5);
  // Every value survives the text form exactly.
  for (size_t i = 0; i < table.size(); ++i) {
    RobotTunables t2;
    ParamTable again = robotParamTable(t2);
    ASSERT_TRUE(loadParamFile(again, path).ok());
    EXPECT_EQ(again.value(i), table.value(i)) << table.spec(i).name;
  }
}

TEST(ParamFile, MalformedFilesNameFileAndLineAndChangeNothing) {
  struct Case {
    const char* text;
    const char* line;
    const char* what;
  };
  const Case cases[] = {
      {"# ok\nCL_TIME_COLOR=10\nthis line is bad\n", ":3:", "NAME=VALUE"},
      {"CL_TIME_COLOR=10\nNOPE=1\n", ":2:", "unknown parameter 'NOPE'"},
      {"\n\nCL_ANG_TH=abc\n", ":3:", "not a number"},
      {"CL_TIME_COLOR=10\nFIT_TRIALS=0\n", ":2:", "outside"},
      {"CL_TIME_COLOR=\n", ":1:", "not a number"},
  };
  const std::string path = tempPath("bad.txt");
  for (const Case& c : cases) {
    writeText(path, c.text);
    RobotTunables t;
    ParamTable table = robotParamTable(t);
    auto r = loadParamFile(table, path);
    ASSERT_FALSE(r.ok()) << c.text;
    EXPECT_NE(r.error().find(path + c.line), std::string::npos) << r.error();
    EXPECT_NE(r.error().find(c.what), std::string::npos) << r.error();
    EXPECT_EQ(t.learning.time_per_color_s, 20.0) << "a refused file changed a value";
  }
  RobotTunables t;
  ParamTable table = robotParamTable(t);
  auto missing = loadParamFile(table, tempPath("missing.txt"));
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.error().find("missing.txt"), std::string::npos);
}

}  // namespace
}  // namespace autochroma::telemetry
