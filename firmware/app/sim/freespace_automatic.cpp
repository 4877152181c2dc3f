#include "app/sim/freespace_automatic.hpp"

#include <cmath>

#include "freespace/classifier/gmm_classifier.hpp"
#include "freespace/classifier/threshold_choice.hpp"
#include "freespace/classifier/threshold_sweep.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/model_selection.hpp"

namespace autochroma::app {
namespace {

using freespace::ClassifierKind;
using freespace::FeatureSpace;
using freespace::LabelledView;
using freespace::TrainerSettings;

std::vector<LabelledView> allTraining(const FreeSpaceRun& run) {
  std::vector<LabelledView> all = run.train;
  all.insert(all.end(), run.held_out.begin(), run.held_out.end());
  return all;
}

TrainerSettings explicitSettings(ClassifierKind kind, FeatureSpace space, int n, double theta,
                                 uint64_t seed) {
  TrainerSettings s;
  s.kind = kind;
  s.space = space;
  s.bins = n;
  s.components = n;
  s.theta = theta;
  s.seed = seed;
  return s;
}

// Trains on the 14 training views with `s` and scores the test views through
// the lookup table, as the robot does.
base::Expected<TrainedScore> trainAndScore(const FreeSpaceRun& run, const TrainerSettings& s,
                                           const std::string& what) {
  freespace::FreeSpaceClassifier c;
  if (auto ok = c.train(allTraining(run), {}, run.valid, s); !ok)
    return base::Error{what + ": " + ok.error()};
  const freespace::Scores scores = c.score(run.test, run.valid);
  const TrainerSettings& used = c.settings();
  return TrainedScore{what, scores.laser.f(), scores.truth.f(), c.theta(),
                      used.kind == ClassifierKind::kHistogram ? used.bins : c.components()};
}

// Before cross-validation: the model fitted on the 10 training views, Θ of
// best F on the 4 held-out ones (five steps a decade), then refitted on all
// 14; with n = 0 the GMM's K by BIC up to 8, on the 10 and again on the 14.
base::Expected<TrainedScore> before(const FreeSpaceRun& run, ClassifierKind kind,
                                    FeatureSpace space, int n, bool obstacle, uint64_t seed,
                                    const std::string& what) {
  TrainerSettings s = explicitSettings(kind, space, n, 0.0, seed);
  auto first = freespace::fitClassifier(
      s, freespace::pixelsLabelled(run.train, run.valid, freespace::kFree, s.max_samples));
  if (!first) return base::Error{what + ": " + first.error()};
  freespace::LabelledPixels probe;
  for (uint8_t label : {freespace::kFree, freespace::kObstacle}) {
    for (const freespace::Rgb& p :
         freespace::pixelsLabelled(run.held_out, run.valid, label, s.max_samples)) {
      probe.pixels.push_back(p);
      probe.free.push_back(label == freespace::kFree ? 1 : 0);
    }
  }
  const std::vector<double> thetas = freespace::logSpace(1e-8, 1.0, 41).value();
  auto chosen = freespace::chooseThreshold(first.value(), probe, thetas);
  if (!chosen) return base::Error{what + ": " + chosen.error()};
  s.theta = chosen.value().theta;
  if (kind == ClassifierKind::kGmm && n == 0) {
    freespace::EmOptions em;
    em.restarts = s.restarts;
    em.seed = seed;
    const std::vector<LabelledView> all = allTraining(run);
    auto bic = freespace::GmmClassifier::trainByBic(
        space, freespace::pixelsLabelled(all, run.valid, freespace::kFree, s.max_samples),
        s.max_components, em);
    if (!bic) return base::Error{what + ": " + bic.error()};
    s.components = bic.value().mixture().components();
  }
  s.obstacle_model = obstacle;
  return trainAndScore(run, s, what);
}

// The grid's F at (n, Θ); the sweep and selection share their Θ grid.
double gridF(const SweepGrid& grid, int n, double theta) {
  for (size_t i = 0; i < grid.ns.size(); ++i) {
    if (grid.ns[i] != n) continue;
    for (size_t j = 0; j < grid.thetas.size(); ++j)
      if (std::abs(grid.thetas[j] - theta) <= 1e-9 * theta) return grid.f[i][j];
  }
  return std::nan("");
}

}  // namespace

base::Expected<AutomaticChoices> automaticChoices(const FreeSpaceRun& run,
                                                  const std::vector<SweepGrid>& grids,
                                                  uint64_t seed) {
  AutomaticChoices out;
  // What `autochroma freespace` does by default: everything chosen.
  auto selection =
      freespace::selectModel(allTraining(run), run.valid, freespace::everythingChosen(seed));
  if (!selection) return base::Error{"cross-validation: " + selection.error()};
  const freespace::ModelSelection& sel = selection.value();
  out.selection_cpu_s = sel.cpu_s;
  out.fits = sel.fits;
  const std::vector<SweepSetting> settings = sweepSettings();
  for (size_t s = 0; s < settings.size(); ++s) {
    const freespace::SelectionRow* best = nullptr;
    for (const freespace::SelectionRow& r : sel.rows)
      if (r.kind == settings[s].kind && r.space == settings[s].space &&
          (best == nullptr || r.f_mean > best->f_mean))
        best = &r;
    if (best == nullptr) return base::Error{"cross-validation left a setting out"};
    ChosenSetting c{best->kind, best->space, best->n, best->theta, best->f_mean, 0.0};
    c.f = gridF(grids[s], c.n, c.theta);
    out.per_setting.push_back(c);
    if (best->kind == sel.chosen.kind && best->space == sel.chosen.space) out.overall = c;
  }
  const ChosenSetting& o = out.overall;
  auto trained = trainAndScore(run, explicitSettings(o.kind, o.space, o.n, o.theta, seed),
                               "everything chosen");
  if (!trained) return base::Error{trained.error()};
  out.overall_trained = trained.value();

  struct Row {
    const char* what;
    ClassifierKind kind;
    FeatureSpace space;
    int n_before;  // 0: K by BIC
    bool obstacle;
  };
  const Row rows[] = {
      {"gmm-nrgb", ClassifierKind::kGmm, FeatureSpace::kNormalizedRgb, 0, false},
      {"gmm-rgb", ClassifierKind::kGmm, FeatureSpace::kRgb, 0, false},
      {"hist-nrgb", ClassifierKind::kHistogram, FeatureSpace::kNormalizedRgb, 12, false},
      {"hist-rgb", ClassifierKind::kHistogram, FeatureSpace::kRgb, 16, false},
      {"hist-rgb-obstacle", ClassifierKind::kHistogram, FeatureSpace::kRgb, 16, true},
      {"gmm-rgb-3-obstacle", ClassifierKind::kGmm, FeatureSpace::kRgb, 3, true},
  };
  for (const Row& r : rows) {
    auto b = before(run, r.kind, r.space, r.n_before, r.obstacle, seed, r.what);
    if (!b) return base::Error{b.error()};
    out.before.push_back(b.value());
    // After: the same classifier and space with n and Θ cross-validated (K
    // stays 3 where it was given).
    TrainerSettings s = explicitSettings(r.kind, r.space, 0, 0.0, seed);
    s.obstacle_model = r.obstacle;
    if (r.obstacle && r.kind == ClassifierKind::kGmm) s.components = r.n_before;
    if (!r.obstacle) {
      for (size_t k = 0; k < settings.size(); ++k)
        if (settings[k].kind == r.kind && settings[k].space == r.space) {
          s.bins = s.components = out.per_setting[k].n;
          s.theta = out.per_setting[k].theta;
        }
    }
    auto a = trainAndScore(run, s, r.what);
    if (!a) return base::Error{a.error()};
    out.after.push_back(a.value());
  }
  return out;
}

}  // namespace autochroma::app
