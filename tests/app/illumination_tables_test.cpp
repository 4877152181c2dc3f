// The illumination experiment's figures on trials made up for them: a lamp
// going off that the robot detects and recovers from, one it never
// recovers from, a small change that triggers nothing, and constant light.
#include "app/sim/illumination_tables.hpp"

#include <gtest/gtest.h>

namespace autochroma::app {
namespace {

// Learnt at 100 s, the light changes at 130 s (a step), the run ends at 400 s.
IlluminationTrial stepTrial() {
  IlluminationTrial t;
  t.ok = true;
  t.job.label = "lab-lamp-off";
  t.job.seed = 1;
  t.colors = {"pink", "yellow", "green"};
  t.learning_done_s = 100;
  t.change_s = 130;
  t.change_end_s = 130;
  t.end_s = 400;
  t.gt_after = 0.90;
  for (double s = 100; s <= 400; s += 2) {
    AccuracySample a{s, 0.95, 0.95};
    if (s >= 130) {
      a.frozen = 0.70;
      a.current = s < 200 ? 0.70 : 0.89;  // relearnt by 200 s
    }
    t.accuracy.push_back(a);
  }
  t.recall_before = {0.95, 0.96, 0.97};
  t.recall_after = {0.94, 0.50, 0.80};          // yellow and green lost over 10 points
  t.failures = {{110, 0}, {133, 1}, {136, 2}};  // the first is a false alarm
  t.relearnings = {{134, {1}, false}, {137, {2}, false}};
  for (double s = 100; s <= 400; s += 1)
    t.pose_error.push_back({s, s < 130 ? 0.04 : 0.05});
  return t;
}

TEST(IlluminationFigures, AStepChangeDetectedAndRecovered) {
  const ChangeFigures f = changeFigures(stepTrial());
  ASSERT_TRUE(f.ok);
  EXPECT_NEAR(f.before, 0.95, 1e-12);
  EXPECT_NEAR(f.just_after, 0.70, 1e-12);
  EXPECT_NEAR(f.drop_points, 25.0, 1e-9);
  EXPECT_TRUE(f.triggered);
  EXPECT_DOUBLE_EQ(f.below90_s, 130);
  EXPECT_DOUBLE_EQ(f.detection_s, 3);  // failure at 133 s
  EXPECT_NEAR(f.recovered, 0.89, 1e-12);
  // 0.89 >= 0.97 * 0.90 = 0.873 from 200 s on: 70 s after the step.
  EXPECT_DOUBLE_EQ(f.recover_s, 70);
  EXPECT_EQ(f.relearnt, (std::vector<int>{1, 2}));
  EXPECT_EQ(f.needed, (std::vector<int>{1, 2}));
  EXPECT_NEAR(f.loc_ratio, 1.25, 1e-9);
  EXPECT_EQ(f.false_alarms_before, 1);
}

TEST(IlluminationFigures, RecoveryMustHoldToTheEnd) {
  IlluminationTrial t = stepTrial();
  t.accuracy.back().current = 0.80;  // fell back at the very end
  EXPECT_EQ(changeFigures(t).recover_s, -1);
}

TEST(IlluminationFigures, ASmallChangeTriggersNothing) {
  IlluminationTrial t = stepTrial();
  for (AccuracySample& a : t.accuracy) {
    if (a.t_s >= 130) a.frozen = a.current = 0.94;
  }
  t.failures = {};
  t.relearnings = {};
  t.recall_after = t.recall_before;
  const ChangeFigures f = changeFigures(t);
  EXPECT_FALSE(f.triggered);
  EXPECT_EQ(f.below90_s, -1);
  EXPECT_EQ(f.detection_s, -1);
  EXPECT_NEAR(f.drop_points, 1.0, 1e-9);
  EXPECT_TRUE(f.needed.empty());
}

TEST(IlluminationFigures, ConstantLightCountsEveryAlarm) {
  IlluminationTrial t;
  t.ok = true;
  t.job.changing = false;
  t.learning_done_s = 200;
  t.end_s = 800;
  t.failures = {{300, 0}, {500, 1}};
  t.relearnings = {{301, {0}, false}};
  const ConstantFigures f = constantFigures(t);
  EXPECT_DOUBLE_EQ(f.operating_s, 600);
  EXPECT_EQ(f.alarms, 2);
  EXPECT_EQ(f.relearnings, 1);
}

TEST(IlluminationTables, RowsPerScheduleAndWorld) {
  IlluminationTrial c;
  c.ok = true;
  c.job.changing = false;
  c.job.label = "lab";
  c.learning_done_s = 200;
  c.end_s = 2000;  // 30 min
  c.failures = {{300, 0}};
  const ExperimentTables t = illuminationTables({stepTrial()}, {c, c});
  EXPECT_NE(t.markdown.find("| lab-lamp-off | 1/1 | 25.0 | 1/1 | 3.0 / 3.0 |"), std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| 2 / 2 (2 both) |"), std::string::npos) << t.markdown;
  // Two trials of 30 minutes, one alarm each: 2 in an hour.
  EXPECT_NE(t.markdown.find("| lab | 2 | 60.0 | 2 | 0 | 2.00 |"), std::string::npos) << t.markdown;
  EXPECT_NE(t.csv.find("changing,lab-lamp-off,1,1,"), std::string::npos);
  EXPECT_NE(t.csv.find("constant,lab,1,1,"), std::string::npos) << t.csv;
}

}  // namespace
}  // namespace autochroma::app
