// One trial of `experiment freespace-constancy` (issue 28, item 3): one seed
// driven through the maze whose lamps change colour half way round
// (worlds/maze-normal-lamp-colour) and through maze-normal as the control.
// In each, the robot's own split of its views (freespace_run.hpp): it trains
// on the first half of the route, before the change, and is scored on the
// second, after it. Every colour space and constancy (RGB, nRGB, HS,
// gray-world and white-patch, each of those then in RGB or nRGB) with both
// classifiers is scored twice:
//   - automatic: the trainer as a robot runs it (FreeSpaceClassifier::train
//     as `autochroma freespace` calls it by default: the bins or K and Θ
//     cross-validated over the training views in stretches of the route,
//     model_selection.hpp), the classifier and space the row's, on the test
//     views;
//   - oracle: fitted on all 14 training views at every n and scored on the
//     test views at every Θ (as `experiment freespace` sweeps), so the best
//     cell can be picked on the test views themselves.
// F against the laser's labels (the paper's measure) and against the
// simulator's truth.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "freespace/colour_constancy.hpp"
#include "freespace/trainer.hpp"
#include "vision/visualize.hpp"
#include "world.pb.h"

namespace autochroma::app {

struct ConstancySetting {
  freespace::ClassifierKind kind = freespace::ClassifierKind::kGmm;
  freespace::SpaceChoice choice;
  std::string name() const;  // "gmm grayworld-nrgb"
};
// Both classifiers x rgb, nrgb, hs, grayworld, whitepatch, grayworld-nrgb,
// whitepatch-nrgb: the order of every table.
std::vector<ConstancySetting> constancySettings();

// One setting on one run's views.
struct SettingResult {
  bool ok = false;
  std::string error;
  double auto_f_laser = 0.0;
  double auto_f_truth = 0.0;
  double auto_theta = 0.0;
  // The oracle's grid: F at n = ns[i], Θ = thetas[j].
  std::vector<int> ns;
  std::vector<double> thetas;
  std::vector<std::vector<double>> f_laser, f_truth;
};

// One world driven with one seed.
struct WorldResult {
  bool ok = false;
  std::string error;
  std::vector<SettingResult> settings;  // in constancySettings()' order
  double label_f = 0.0;                 // the laser's labels against the truth
};

struct ConstancyTrial {
  uint64_t seed = 0;
  WorldResult changed;  // the lamps change colour
  WorldResult control;  // maze-normal
  // The change splits the views as the world file says: the changed run's
  // training views are bit for bit the control's (same seed, same light
  // until then), and its test views are not.
  int train_same = 0, train_total = 0;
  int test_changed = 0, test_total = 0;
  // One test view of the changed run, classified in nRGB, gray-world and
  // white-patch (when asked for).
  std::optional<vision::RgbImage> picture;
};

ConstancyTrial runConstancyTrial(const world::World& changed, const world::World& control,
                                 uint64_t seed, bool picture);

}  // namespace autochroma::app
