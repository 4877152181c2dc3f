// The arithmetic of `experiment freespace-constancy`'s tables on made-up
// trials whose figures are known: means and sds over the runs, the oracle's
// best cell of the mean grid and the truth there, the per-seed differences
// against nRGB, and a failed run left out.
#include "app/sim/freespace_constancy_tables.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

namespace autochroma::app {
namespace {

using freespace::ClassifierKind;
using freespace::ColourConstancy;
using freespace::FeatureSpace;
using ::testing::HasSubstr;

// A setting's result on one run: automatic F, and a 2 x 3 grid.
SettingResult result(double auto_laser, double auto_truth,
                     const std::vector<std::vector<double>>& grid) {
  SettingResult r;
  r.ok = true;
  r.auto_f_laser = auto_laser;
  r.auto_f_truth = auto_truth;
  r.ns = {1, 2};
  r.thetas = {0.001, 0.01, 0.1};
  r.f_laser = grid;
  r.f_truth = grid;
  for (auto& row : r.f_truth)
    for (double& f : row)
      f += 0.05;  // the truth a little higher everywhere
  return r;
}

const std::vector<ConstancySetting> kSettings = {
    {ClassifierKind::kGmm, {ColourConstancy::kNone, FeatureSpace::kNormalizedRgb}},
    {ClassifierKind::kGmm, {ColourConstancy::kGrayWorld, FeatureSpace::kNormalizedRgb}},
};

ConstancyTrial trial(uint64_t seed, double nrgb, double grayworld) {
  ConstancyTrial t;
  t.seed = seed;
  t.train_same = t.train_total = 14;
  t.test_changed = t.test_total = 14;
  for (WorldResult* w : {&t.changed, &t.control}) {
    w->ok = true;
    w->label_f = 0.95;
    w->settings = {result(nrgb, nrgb + 0.01, {{0.1, nrgb, 0.2}, {0.0, 0.1, 0.1}}),
                   result(grayworld, grayworld + 0.01, {{0.2, 0.3, 0.2}, {0.4, grayworld, 0.1}})};
  }
  return t;
}

TEST(FreeSpaceConstancyTables, MeansBestCellsAndDifferencesAreTheRunsArithmetic) {
  std::vector<ConstancyTrial> trials = {trial(101, 0.2, 0.8), trial(102, 0.4, 0.7)};
  ConstancyTrial failed = trial(103, 0.9, 0.9);
  failed.control.ok = false;  // left out everywhere, though its changed run is fine
  trials.push_back(failed);

  const ConstancySummary nrgb =
      summarise({&trials[0].changed.settings[0], &trials[1].changed.settings[0]});
  EXPECT_EQ(nrgb.runs, 2);
  EXPECT_NEAR(nrgb.auto_laser, 0.3, 1e-12);
  EXPECT_NEAR(nrgb.auto_laser_sd, 0.1414213562, 1e-9);  // sd of {0.2, 0.4}
  EXPECT_NEAR(nrgb.auto_truth, 0.31, 1e-12);
  // Mean grid: row 1 = {0.1, 0.3, 0.2}: the best is n = 1, Θ = 0.01.
  EXPECT_NEAR(nrgb.oracle_laser, 0.3, 1e-12);
  EXPECT_EQ(nrgb.oracle_n, 1);
  EXPECT_DOUBLE_EQ(nrgb.oracle_theta, 0.01);
  EXPECT_NEAR(nrgb.oracle_truth, 0.35, 1e-12);
  // Gray world: row 2 = {0.4, 0.75, 0.1}: n = 2, Θ = 0.01.
  const ConstancySummary gw =
      summarise({&trials[0].changed.settings[1], &trials[1].changed.settings[1]});
  EXPECT_NEAR(gw.oracle_laser, 0.75, 1e-12);
  EXPECT_EQ(gw.oracle_n, 2);

  const ConstancyTables tables = constancyTables(kSettings, trials);
  EXPECT_THAT(tables.md, HasSubstr("2 runs, seeds 101, 102."));
  EXPECT_THAT(tables.md, HasSubstr("| gmm | nrgb | 0.300 ± 0.141 | 0.310 ± 0.141 | "
                                   "**0.300** ± 0.141 {1, 0.01} | 0.350 |"));
  // Per seed: 0.8 - 0.2 = 0.6 and 0.7 - 0.4 = 0.3: mean 0.45, sd 0.212;
  // the oracles' best means differ by 0.75 - 0.3.
  EXPECT_THAT(tables.md, HasSubstr("| gmm | grayworld-nrgb | +0.450 ± 0.212 | +0.450 ± 0.212 | "
                                   "+0.450 | +0.450 | yes |"));
  EXPECT_THAT(tables.md, HasSubstr("28 of 28 training views are bit for bit the control's"));
  EXPECT_THAT(tables.md, HasSubstr("1 run(s) failed and are left out."));
  // A header and a row per setting and world.
  EXPECT_EQ(std::count(tables.csv.begin(), tables.csv.end(), '\n'), 1 + 2 * 2);
  EXPECT_THAT(tables.csv, HasSubstr("maze-normal-lamp-colour,gmm,nrgb,2,0.3000,0.1414,0.3100"));
}

}  // namespace
}  // namespace autochroma::app
