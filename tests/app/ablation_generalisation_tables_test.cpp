// The camera-ablation and generalisation tables' arithmetic on made-up runs,
// the test lights' changes to a world, and the experiments' name filters.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "app/sim/camera_ablation_tables.hpp"
#include "app/sim/experiment_filters.hpp"
#include "app/sim/generalisation_tables.hpp"
#include "app/sim/test_lighting.hpp"

namespace autochroma::app {
namespace {

bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

ExperimentRow ablationRun(const std::string& variant, double accuracy, double gt, int colors,
                          bool planned) {
  ExperimentRow r;
  r.job.label = "lab";
  r.job.variant = variant;
  r.ok = true;
  r.accuracy = accuracy;
  r.gt_accuracy = gt;
  r.colors_learnt = colors;
  r.colors_total = 9;
  r.planning_success = planned;
  return r;
}

TEST(CameraAblationTables, GivesEachVariantItsMeansAndItsDifferenceToAllOff) {
  ExperimentRow failed = ablationRun("noise", 0, 0, 0, true);
  failed.ok = false;
  failed.error = "boom";
  const std::vector<ExperimentRow> rows = {
      ablationRun("all_off", 0.98, 1.00, 8, true),
      ablationRun("all_off", 0.96, 1.00, 9, true),
      ablationRun("noise", 0.90, 0.95, 9, true),
      ablationRun("noise", 0.92, 0.97, 7, false),
      failed,
  };
  const ExperimentTables t = cameraAblationTables({"all_off", "noise"}, {"lab"}, rows, 3);
  EXPECT_TRUE(contains(t.markdown,
                       "| lab | all_off | 97.00 ± 1.41 | +0.00 | 100.00 ± 0.00 | +0.00 | 8.5/9 | "
                       "100 | 2/2 |"))
      << t.markdown;
  // The failed run: out of the means, a planning failure, and counted.
  EXPECT_TRUE(contains(t.markdown,
                       "| lab | noise | 91.00 ± 1.41 | -6.00 | 96.00 ± 1.41 | -4.00 | 8.0/9 | 33 | "
                       "2/3 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.csv, "lab,noise,3,2,91.000,1.414,-6.00,96.000,1.414,-4.00,8.00,9,33.3\n"))
      << t.csv;
  const std::string runs = cameraAblationRunsCsv(rows);
  EXPECT_EQ(std::count(runs.begin(), runs.end(), '\n'), 6) << runs;
  EXPECT_TRUE(contains(runs, "lab,noise,gausshist,1,0,0,1,0,9,0.00000,0.00000,0.0,\"boom\"\n"))
      << runs;
}

TEST(CameraAblationTables, WithoutAllOffHasNoDifferences) {
  const ExperimentTables t =
      cameraAblationTables({"blur"}, {"lab"}, {ablationRun("blur", 0.9, 0.9, 9, true)}, 1);
  EXPECT_TRUE(contains(t.markdown, "| lab | blur | 90.00 ± 0.00 | - | 90.00 ± 0.00 | - |"))
      << t.markdown;
}

ExperimentRow litRun(learning::ModelPolicy policy, double same, double dimmer, double gt_same,
                     double gt_dimmer) {
  ExperimentRow r;
  r.job.label = "lab";
  r.job.policy = policy;
  r.ok = true;
  r.accuracy = same;
  r.lit = {{TestLight::kSame, same, gt_same}, {TestLight::kDimmer, dimmer, gt_dimmer}};
  return r;
}

TEST(GeneralisationTables, GivesEachLightItsMeanAndItsDropFromTheLearningLight) {
  const auto hist = learning::ModelPolicy::kAllHist;
  const std::vector<ExperimentRow> rows = {litRun(hist, 0.96, 0.70, 0.99, 0.60),
                                           litRun(hist, 0.94, 0.74, 0.99, 0.62)};
  const ExperimentTables t =
      generalisationTables({"lab"}, {hist}, {TestLight::kSame, TestLight::kDimmer}, rows, 2);
  EXPECT_TRUE(contains(
      t.markdown, "| lab | allhist | same | 95.00 ± 1.41 | 0.00 | 99.00 ± 0.00 | 0.00 | 2/2 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.markdown,
                       "| lab | allhist | dimmer | 72.00 ± 2.83 | 23.00 | 61.00 ± 1.41 | 38.00 | "
                       "2/2 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.csv, "lab,allhist,dimmer,2,2,72.000,2.828,23.00,61.000,1.414,38.00\n"))
      << t.csv;
  const std::string runs = generalisationRunsCsv({TestLight::kSame, TestLight::kWarmer}, {rows[0]});
  EXPECT_TRUE(contains(runs, "accuracy_same,gt_accuracy_same,accuracy_warmer,gt_accuracy_warmer"))
      << runs;
  // No warmer score in the row: empty cells, not zeros.
  EXPECT_TRUE(contains(runs, ",0.96000,0.99000,,,0.0,\"\"\n")) << runs;
}

TEST(GeneralisationTables, AFailedRunIsCountedAndLeftOutOfTheMeans) {
  const auto gauss = learning::ModelPolicy::kAllGauss;
  ExperimentRow failed;
  failed.job.label = "lab";
  failed.job.policy = gauss;
  const ExperimentTables t = generalisationTables({"lab"}, {gauss}, {TestLight::kSame},
                                                  {litRun(gauss, 0.9, 0.9, 1, 1), failed}, 2);
  EXPECT_TRUE(contains(t.markdown, "| lab | allgauss | same | 90.00 ± 0.00 | 0.00 |"))
      << t.markdown;
  EXPECT_TRUE(contains(t.markdown, "| 1/2 |")) << t.markdown;
}

TEST(TestLighting, DimmerScalesEveryLampAndTheAmbientAndWarmerTheIlluminantGain) {
  world::World w;
  w.mutable_sim()->set_ambient(0.5);
  w.mutable_sim()->add_lights()->set_intensity(2.0);
  w.mutable_sim()->add_lights()->set_intensity(1.0);
  w.mutable_sim()->mutable_illuminant_gain()->set_b(2.0);

  EXPECT_EQ(underTestLight(w, TestLight::kSame).SerializeAsString(), w.SerializeAsString());
  const world::World dim = underTestLight(w, TestLight::kDimmer);
  EXPECT_DOUBLE_EQ(dim.sim().ambient(), 0.5 * kDimmerFactor);
  EXPECT_DOUBLE_EQ(dim.sim().lights(0).intensity(), 2.0 * kDimmerFactor);
  EXPECT_DOUBLE_EQ(dim.sim().lights(1).intensity(), 1.0 * kDimmerFactor);
  EXPECT_DOUBLE_EQ(dim.sim().illuminant_gain().b(), 2.0);
  EXPECT_FALSE(dim.sim().illuminant_gain().has_r());

  const world::World both = underTestLight(w, TestLight::kDimmerWarmer);
  EXPECT_DOUBLE_EQ(both.sim().lights(0).intensity(), 2.0 * kDimmerFactor);
  // An absent factor is 1; a present one is multiplied.
  EXPECT_DOUBLE_EQ(both.sim().illuminant_gain().r(), kWarmerGain[0]);
  EXPECT_DOUBLE_EQ(both.sim().illuminant_gain().g(), kWarmerGain[1]);
  EXPECT_DOUBLE_EQ(both.sim().illuminant_gain().b(), 2.0 * kWarmerGain[2]);
  // Warmer keeps the luminance (Rec. 709 weights) and is warm.
  EXPECT_NEAR(0.2126 * kWarmerGain[0] + 0.7152 * kWarmerGain[1] + 0.0722 * kWarmerGain[2], 1.0,
              2e-3);
  EXPECT_GT(kWarmerGain[0], kWarmerGain[1]);
  EXPECT_GT(kWarmerGain[1], kWarmerGain[2]);
}

TEST(ExperimentFilters, KeepsTheKnownNamesInTheirOrderAndRefusesAnUnknownOne) {
  const std::vector<std::string> known = {"lab", "corridor1", "corridor2"};
  EXPECT_EQ(keep(known, {}, "only-worlds").value(), known);
  EXPECT_EQ(keep(known, {"corridor2", "lab"}, "only-worlds").value(),
            (std::vector<std::string>{"lab", "corridor2"}));
  const auto bad = keep(known, {"lab", "kitchen"}, "only-worlds");
  ASSERT_FALSE(bad);
  EXPECT_TRUE(contains(bad.error(), "--only-worlds: 'kitchen'")) << bad.error();
}

}  // namespace
}  // namespace autochroma::app
