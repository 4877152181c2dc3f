// Issue 27 end to end in the simulator: the robot learns the lab, works on
// (patrols), a lamp goes off 10 s after learning, and the map-health monitor
// must notice, the broken colours be relearnt from where the robot stands and
// the map come back near what a ground-truth map scores under the new light,
// with no alarm before the change. One trial of `experiment illumination`,
// shortened.
#include <gtest/gtest.h>

#include <string>

#include "app/sim/illumination_tables.hpp"
#include "app/sim/illumination_trial.hpp"

namespace autochroma::app {
namespace {

IlluminationJob lampOff() {
  IlluminationJob job;
  job.world_path = std::string(AUTOCHROMA_WORLDS_DIR) + "/lab-lamp-off.textproto";
  job.label = "lab-lamp-off";
  job.seed = 1;
  job.change_after_s = 10;
  job.watch_s = 120;
  job.sample_period_s = 2;
  return job;
}

TEST(ChangingLight, ALampOffIsDetectedAndWhatItBrokeRelearnt) {
  const IlluminationTrial t = runIlluminationTrial(lampOff());
  ASSERT_TRUE(t.ok) << t.error;
  const ChangeFigures f = changeFigures(t);
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.false_alarms_before, 0);
  // The change matters (else this test proves nothing) and is noticed.
  EXPECT_GT(f.drop_points, 2.0) << "the lamp going off cost too little to test detection";
  EXPECT_TRUE(f.triggered);
  if (f.below90_s >= 0) {
    ASSERT_GE(f.detection_s, 0.0) << "accuracy fell below 90 % and nothing failed";
    EXPECT_LE(f.detection_s, 5.0);
  }
  EXPECT_FALSE(f.relearnt.empty());
  // Recovered near the new light's ground truth, and localised throughout.
  EXPECT_GE(f.recovered, 0.97 * f.gt_after) << "recovered " << f.recovered << " gt "
                                             << f.gt_after;
  EXPECT_LE(f.loc_ratio, 1.5);
}

}  // namespace
}  // namespace autochroma::app
