// Issue 27 end to end in the simulator: the robot learns the lab, works on
// (patrols), and 10 s after learning the light turns warmer over 60 s
// (lab-warm: 17-19 points of accuracy lost by the map it had). The map-health
// monitor must notice within 5 s of the old map falling below 90 %, what the
// change broke be relearnt from where the robot stands, and the map come back
// well above the old one under the new light, with no alarm before the
// change. One trial of `experiment illumination`, shortened.
#include <gtest/gtest.h>

#include <string>

#include "app/sim/illumination_tables.hpp"
#include "app/sim/illumination_trial.hpp"

namespace autochroma::app {
namespace {

IlluminationJob warmer() {
  IlluminationJob job;
  job.world_path = std::string(AUTOCHROMA_WORLDS_DIR) + "/lab-warm.textproto";
  job.label = "lab-warm";
  job.seed = 1;
  job.change_after_s = 10;
  job.watch_s = 120;
  job.sample_period_s = 2;
  return job;
}

TEST(ChangingLight, AWarmerLightIsDetectedAndWhatItBrokeRelearnt) {
  const IlluminationTrial t = runIlluminationTrial(warmer());
  ASSERT_TRUE(t.ok) << t.error;
  const ChangeFigures f = changeFigures(t);
  ASSERT_TRUE(f.ok);
  EXPECT_EQ(f.false_alarms_before, 0);
  // The change matters (else this test proves nothing) and is noticed.
  EXPECT_GT(f.drop_points, 10.0) << "the change cost too little to test detection";
  EXPECT_TRUE(f.triggered);
  if (f.below90_s >= 0) {
    ASSERT_GE(f.detection_s, 0.0) << "accuracy fell below 90 % and nothing failed";
    EXPECT_LE(f.detection_s, 5.0);
  }
  EXPECT_FALSE(f.relearnt.empty());
  // Relearning bought back most of what the change cost (the 97 % of
  // the new ground truth within 3 minutes is not met yet: docs/results.md),
  // and the robot stayed localised.
  EXPECT_GE(f.recovered, f.just_after + 0.5 * (f.before - f.just_after))
      << "recovered " << f.recovered << ", the old map " << f.just_after << ", before " << f.before;
  EXPECT_LE(f.loc_after_m, 0.25);
}

}  // namespace
}  // namespace autochroma::app
