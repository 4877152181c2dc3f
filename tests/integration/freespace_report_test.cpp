// What `autochroma freespace` and `experiment freespace` write about the
// automatic choices: the report says what was chosen and how it
// cross-validated, and the experiment's tables put each choice beside the
// best setting on the test views with the gap. On synthetic views and
// choices, no drive.
#include "app/sim/freespace_report.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app/sim/freespace_automatic_tables.hpp"
#include "freespace/colour_constancy.hpp"
#include "freespace/model_selection.hpp"
#include "support/two_region_views.hpp"

namespace autochroma::app {
namespace {

std::vector<freespace::LabelledView> views(int count) {
  std::vector<freespace::LabelledView> out;
  for (int i = 0; i < count; ++i) {
    out.push_back(testing::twoRegionView(8 + (i * 5) % 17, 100 + static_cast<uint64_t>(i)));
    out.back().route_m = 1.5 * i;
  }
  return out;
}

// A histogram in `space`; each test sets what else it needs.
FreeSpaceRunOptions histogramIn(freespace::FeatureSpace space) {
  FreeSpaceRunOptions options;
  options.trainer.kind = freespace::ClassifierKind::kHistogram;
  options.trainer.space = space;
  return options;
}

// `count` synthetic training views, every pixel valid.
FreeSpaceRun syntheticRun(int count) {
  FreeSpaceRun run;
  run.world = "synthetic";
  run.train = views(count);
  run.valid = testing::allValid();
  return run;
}

TEST(FreeSpaceReport, SaysWhatWasChosenAndHowItCrossValidated) {
  FreeSpaceRunOptions options = histogramIn(freespace::FeatureSpace::kRgb);
  options.trainer.bins = 0;  // chosen, with Θ; the classifier and space given
  options.trainer.theta = 0.0;
  options.trainer.folds = 3;
  options.trainer.max_samples = 4000;
  FreeSpaceRun run = syntheticRun(6);
  ASSERT_TRUE(run.classifier.train(run.train, {}, run.valid, options.trainer).ok());
  ASSERT_NE(run.classifier.selection(), nullptr);
  const int bins = run.classifier.settings().bins;

  const std::string json = freeSpaceReportJson(run, options, false);
  EXPECT_NE(json.find("\"bins_per_channel\":" + std::to_string(bins)), std::string::npos) << json;
  EXPECT_NE(json.find("\"selection\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"folds\":3"), std::string::npos) << json;
  EXPECT_NE(json.find("\"cv_f_mean\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"chosen\":{\"classifier\":false,\"space\":false,\"bins_per_channel\":true"),
            std::string::npos)
      << json;
  const std::string md = freeSpaceReportMarkdown(run, options, false);
  EXPECT_NE(md.find("Chosen by 3-fold cross-validation"), std::string::npos) << md;
  EXPECT_NE(md.find("(bins and theta)"), std::string::npos) << md;
  EXPECT_NE(md.find("| **hist** | rgb | " + std::to_string(bins) + "³ |"), std::string::npos) << md;

  // Nothing chosen: nothing about a selection.
  options.trainer.bins = 12;
  options.trainer.theta = 0.01;
  ASSERT_TRUE(run.classifier.train(run.train, {}, run.valid, options.trainer).ok());
  EXPECT_EQ(freeSpaceReportJson(run, options, false).find("\"selection\""), std::string::npos);
  EXPECT_EQ(freeSpaceReportMarkdown(run, options, false).find("cross-validation"),
            std::string::npos);
}

// A model with a colour constancy is named by its whole space: a report
// that said "nrgb" for gray-world nRGB would send a user to the wrong flag.
TEST(FreeSpaceReport, NamesTheConstancyWithTheSpace) {
  FreeSpaceRunOptions options = histogramIn(freespace::FeatureSpace::kNormalizedRgb);
  options.trainer.constancy = freespace::ColourConstancy::kGrayWorld;
  options.trainer.bins = 12;
  options.trainer.theta = 0.01;
  FreeSpaceRun run = syntheticRun(4);
  ASSERT_TRUE(run.classifier.train(run.train, {}, run.valid, options.trainer).ok());

  const std::string json = freeSpaceReportJson(run, options, false);
  EXPECT_NE(json.find("\"space\":\"grayworld-nrgb\""), std::string::npos) << json;
  const std::string md = freeSpaceReportMarkdown(run, options, false);
  EXPECT_NE(md.find("Model: hist in grayworld-nrgb,"), std::string::npos) << md;
}

TEST(AutomaticTables, PutEachChoiceBesideTheBestWithTheGap) {
  const std::vector<SweepSetting> settings = sweepSettings();
  // Two runs of the normal maze; the histogram in hue-saturation chooses 12
  // bins in one and 16 in the other.
  std::vector<AutomaticChoices> choices(2);
  for (size_t r = 0; r < 2; ++r) {
    for (const SweepSetting& s : settings)
      choices[r].per_setting.push_back({s.kind, s.space, 3, 0.01, 0.8, 0.80});
    choices[r].per_setting[5] = {freespace::ClassifierKind::kHistogram,
                                 freespace::FeatureSpace::kHueSaturation,
                                 r == 0 ? 12 : 16,
                                 0.032,
                                 0.9,
                                 r == 0 ? 0.90 : 0.88};
    choices[r].overall = choices[r].per_setting[5];
    choices[r].overall_trained.f = 0.885;
    choices[r].selection_cpu_s = 3.0;
  }
  std::vector<std::vector<OracleCell>> oracle(1, std::vector<OracleCell>(settings.size()));
  for (OracleCell& o : oracle[0])
    o = {0.81, 0.01, 3, 0.01};
  oracle[0][5] = {0.905, 0.01, 12, 0.04};
  const AutomaticTables t =
      automaticTables({{0, &choices[0]}, {0, &choices[1]}}, oracle, {"Map 1 normal"});
  EXPECT_EQ(settings[5].kind, freespace::ClassifierKind::kHistogram);
  EXPECT_NE(t.markdown.find("| Map 1 normal | hist | hs | 0.890 ± 0.014 {12² ×1, 16² ×1, 0.032} "
                            "| 0.905 ± 0.010 {12², 0.04} | -0.015 |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.markdown.find("| Map 1 normal | hist hs ×2 | 0.890 ± 0.014 | 0.885 ± 0.000 | hist "
                            "hs 0.905 ± 0.010 {12², 0.04} | -0.015 | 3.0 |"),
            std::string::npos)
      << t.markdown;
  EXPECT_NE(t.csv.find("Map 1 normal,hist,hs,0.8900,0.0141,16,0.032,0.9050,0.0100,12,0.04,-0.0150"),
            std::string::npos)
      << t.csv;
  EXPECT_NE(t.csv.find("Map 1 normal,auto,auto,0.8900,"), std::string::npos) << t.csv;
}

}  // namespace
}  // namespace autochroma::app
