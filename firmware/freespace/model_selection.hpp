// Choosing the free-space classifier's settings without the test views, the
// paper's further work ("automatic discovery of the best parameter
// settings"): the classifier, its colour space, the histogram's bins or the
// mixture's components, and Θ, by cross-validation over the training views.
//
// The folds are stretches of the route (model_selection_folds.hpp). Each
// fold's model is fitted on the other folds' free pixels and scored on the
// fold's labelled pixels at every Θ of a log grid in one sweep
// (threshold_sweep.hpp), so a whole Θ axis costs one fit. The setting of
// highest mean F over the folds wins. Θ is carried over to the model refitted
// on every view as it is: eq. 4's probability is a fraction of the training
// pixels and the GMM's is a mass of fixed cells, so neither scales with how
// many pixels were fitted (the pixels are capped at the same count anyway).
#pragma once

#include <cstddef>
#include <opencv2/core.hpp>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/em_fit.hpp"
#include "freespace/classifier/threshold_choice.hpp"
#include "freespace/labelled_view.hpp"
#include "freespace/trainer.hpp"

namespace autochroma::freespace {

// One view's pixels as selection uses them, extracted once.
struct ViewSample {
  double route_m = 0.0;
  std::vector<Rgb> free;      // every free pixel inside the valid mask: the training pixels
  std::vector<Rgb> obstacle;  // every obstacle pixel, only for the obstacle model
  LabelledPixels scored;      // every `score_stride`-th row and column of the labelled pixels
};

std::vector<ViewSample> sampleViews(const std::vector<LabelledView>& views, const cv::Mat& valid,
                                    int score_stride, bool with_obstacle);

// What is tried. A list of one value is a setting given by hand.
struct SelectionGrid {
  std::vector<ClassifierKind> kinds;
  std::vector<FeatureSpace> spaces;
  std::vector<int> bins;        // histogram, per channel
  std::vector<int> components;  // GMM
  std::vector<double> thetas;
};

// How the winner is picked among the (kind, space, n) rows.
enum class SelectionRule : uint8_t {
  kBestMean,          // the highest mean F over the folds
  kOneStandardError,  // within the winning kind and space, the fewest parameters whose mean F
                      // is within one standard error of the best (paired over the folds)
};

struct SelectionOptions {
  int folds = 7;
  int gap_views = 0;  // model_selection_folds.hpp
  // Free pixels a fold's model is fitted on, spread evenly over its views.
  // EM's cost is linear in them, so the mixtures get fewer.
  size_t histogram_samples = 100000;
  size_t gmm_samples = 10000;
  // EM per fold fit: one restart, and a looser stop than a final fit's
  // (1e-7), since the fold fits only rank settings.
  int restarts = 1;
  double em_tolerance = 1e-5;
  int em_max_iterations = 200;
  uint64_t seed = 1;
  bool obstacle_model = false;  // score the (free, obstacle, unknown) classes
  SelectionRule rule = SelectionRule::kBestMean;
};

// One setting's best Θ and how well it cross-validated.
struct SelectionRow {
  ClassifierKind kind = ClassifierKind::kGmm;
  FeatureSpace space = FeatureSpace::kNormalizedRgb;
  int n = 0;  // bins per channel or components
  double theta = 0.0;
  double f_mean = 0.0;  // over the folds, at theta
  double f_se = 0.0;    // the standard error of that mean
  size_t parameters = 0;
};

struct ModelSelection {
  SelectionRow chosen;
  std::vector<SelectionRow> rows;  // every (kind, space, n) tried, in the grid's order
  int folds = 0;
  size_t fits = 0;     // classifier fits made
  double cpu_s = 0.0;  // the calling thread's CPU time it took (a cost, not simulated time)
};

// The defaults the trainer tries for whatever `settings` leaves at 0 (bins,
// components, theta) or marks as chosen (kind, space).
SelectionGrid selectionGrid(const TrainerSettings& settings);
// The trainer's options for `settings` on `view_count` views: its folds (one
// view a fold when there are fewer views), seed, pixel caps, obstacle model
// and rule.
SelectionOptions selectionOptions(const TrainerSettings& settings, size_t view_count);

// Selection scores every other row and column of a held-out view: F barely
// moves and scoring costs a quarter.
inline constexpr int kSelectionScoreStride = 2;

// Errors name what is wrong: an empty list in the grid, bins or components
// out of range, a Θ outside (0, 1], fewer views than folds, a fold with no
// free pixel to train on or no labelled pixel to score, and whatever a fit
// refuses (with the setting that failed).
base::Expected<ModelSelection> selectModel(std::span<const ViewSample> views,
                                           const SelectionGrid& grid,
                                           const SelectionOptions& options);
// What FreeSpaceClassifier::train chooses for `settings` on these views: the
// grid and options above, on sampleViews at kSelectionScoreStride. Errors as
// above, and fewer than 2 views.
base::Expected<ModelSelection> selectModel(const std::vector<LabelledView>& views,
                                           const cv::Mat& valid, const TrainerSettings& settings);

}  // namespace autochroma::freespace
