#include "freespace/model_selection.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <limits>
#include <map>
#include <optional>
#include <string>

#include "freespace/classifier/gmm_classifier.hpp"
#include "freespace/classifier/histogram_classifier.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/classifier/threshold_sweep.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/model_selection_folds.hpp"

namespace autochroma::freespace {
namespace {

// At most `max` of the pixels of `views`' lists, every k-th in view order so
// that every view contributes (as pixelsLabelled spreads them).
std::vector<Rgb> spread(std::span<const ViewSample> views, std::span<const size_t> which,
                        std::vector<Rgb> ViewSample::*list, size_t max) {
  size_t total = 0;
  for (size_t i : which)
    total += (views[i].*list).size();
  const size_t stride = max == 0 ? 1 : std::max<size_t>(1, (total + max - 1) / max);
  std::vector<Rgb> out;
  out.reserve(total / stride + 1);
  size_t seen = 0;
  for (size_t i : which)
    for (const Rgb& p : views[i].*list)
      if (seen++ % stride == 0) out.push_back(p);
  return out;
}

std::string settingName(ClassifierKind kind, FeatureSpace space, int n) {
  return std::string(name(kind)) + " " + std::string(name(space)) +
         (kind == ClassifierKind::kHistogram ? " bins " : " K ") + std::to_string(n);
}

base::Status checkGrid(const SelectionGrid& g) {
  if (g.kinds.empty()) return base::Error{"grid.kinds: empty"};
  if (g.spaces.empty()) return base::Error{"grid.spaces: empty"};
  if (g.thetas.empty()) return base::Error{"grid.thetas: empty"};
  const bool histogram = std::count(g.kinds.begin(), g.kinds.end(), ClassifierKind::kHistogram);
  const bool gmm = std::count(g.kinds.begin(), g.kinds.end(), ClassifierKind::kGmm);
  if (histogram && g.bins.empty()) return base::Error{"grid.bins: empty"};
  if (gmm && g.components.empty()) return base::Error{"grid.components: empty"};
  for (size_t i = 0; i < g.bins.size(); ++i) {
    if (g.bins[i] < 1 || g.bins[i] > HistogramClassifier::kMaxBinsPerChannel)
      return base::Error{"grid.bins[" + std::to_string(i) + "]: " + std::to_string(g.bins[i]) +
                         " is outside 1..256"};
  }
  for (size_t i = 0; i < g.components.size(); ++i) {
    if (g.components[i] < 1 || g.components[i] > kMaxComponents)
      return base::Error{"grid.components[" + std::to_string(i) +
                         "]: " + std::to_string(g.components[i]) + " is outside 1..16"};
  }
  for (size_t i = 0; i < g.thetas.size(); ++i) {
    if (!(g.thetas[i] > 0.0 && g.thetas[i] <= 1.0))
      return base::Error{"grid.thetas[" + std::to_string(i) + "]: " + std::to_string(g.thetas[i]) +
                         " is outside (0, 1]"};
  }
  return base::Ok{};
}

// A fold's model: the histogram, or EM with the selection's own options.
base::Expected<PixelClassifier> foldFit(ClassifierKind kind, FeatureSpace space, int n,
                                        std::span<const Rgb> pixels, const SelectionOptions& o) {
  if (kind == ClassifierKind::kHistogram) {
    auto h = HistogramClassifier::train(space, n, pixels);
    if (!h) return base::Error{h.error()};
    return PixelClassifier(std::move(h).value());
  }
  EmOptions em;
  em.components = n;
  em.restarts = o.restarts;
  em.seed = o.seed;
  em.tolerance = o.em_tolerance;
  em.max_iterations = o.em_max_iterations;
  auto g = GmmClassifier::train(space, pixels, em);
  if (!g) return base::Error{g.error()};
  return PixelClassifier(std::move(g).value());
}

// Per fold, what its model is fitted on and scored on, built once.
struct FoldData {
  std::vector<size_t> train;
  // The held-out pixels grouped by colour: each is scored once.
  std::vector<Rgb> colours;
  std::vector<uint32_t> free_count;
  std::vector<uint32_t> other_count;
  std::map<size_t, std::vector<Rgb>> free_by_cap;  // spread to a cap, per cap
  std::map<size_t, std::vector<Rgb>> obstacle_by_cap;
};

struct FoldF {
  std::vector<std::vector<double>> f;  // [fold][theta]
};

// Mean and standard error of F over the folds at Θ index j.
// Groups `views`' scored pixels by colour, in colour order.
void groupByColour(std::span<const ViewSample> views, std::span<const size_t> which, FoldData& d) {
  std::vector<uint32_t> keys;  // colour << 1 | free
  for (size_t i : which) {
    const LabelledPixels& p = views[i].scored;
    for (size_t k = 0; k < p.pixels.size(); ++k) {
      const Rgb c = p.pixels[k];
      keys.push_back((uint32_t{c.r} << 17) | (uint32_t{c.g} << 9) | (uint32_t{c.b} << 1) |
                     (p.free[k] != 0 ? 1U : 0U));
    }
  }
  std::sort(keys.begin(), keys.end());
  uint32_t last = std::numeric_limits<uint32_t>::max();
  for (uint32_t key : keys) {
    const uint32_t colour = key >> 1;
    if (colour != last) {
      d.colours.push_back(Rgb{static_cast<uint8_t>(colour >> 16),
                              static_cast<uint8_t>((colour >> 8) & 0xFFU),
                              static_cast<uint8_t>(colour & 0xFFU)});
      d.free_count.push_back(0);
      d.other_count.push_back(0);
      last = colour;
    }
    ++((key & 1U) != 0 ? d.free_count : d.other_count).back();
  }
}

std::pair<double, double> meanSe(const FoldF& folds, size_t j) {
  const auto k = static_cast<double>(folds.f.size());
  double sum = 0.0;
  double sum2 = 0.0;
  for (const auto& f : folds.f) {
    sum += f[j];
    sum2 += f[j] * f[j];
  }
  const double mean = sum / k;
  const double var = k > 1 ? std::max(0.0, (sum2 - k * mean * mean) / (k - 1)) : 0.0;
  return {mean, std::sqrt(var / k)};
}

// The standard error of the mean fold-by-fold difference of two rows, each
// at its own Θ: folds that are hard for one are hard for the other, so this is
// far smaller than either row's own.
double pairedSe(const FoldF& a, size_t ja, const FoldF& b, size_t jb) {
  const auto k = static_cast<double>(a.f.size());
  double sum = 0.0;
  double sum2 = 0.0;
  for (size_t f = 0; f < a.f.size(); ++f) {
    const double d = a.f[f][ja] - b.f[f][jb];
    sum += d;
    sum2 += d * d;
  }
  const double mean = sum / k;
  const double var = k > 1 ? std::max(0.0, (sum2 - k * mean * mean) / (k - 1)) : 0.0;
  return std::sqrt(var / k);
}

// The calling thread's CPU time: what selection costs the robot, whatever
// else shares the machine.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

}  // namespace

std::vector<ViewSample> sampleViews(const std::vector<LabelledView>& views, const cv::Mat& valid,
                                    int score_stride, bool with_obstacle) {
  const int stride = std::max(1, score_stride);
  std::vector<ViewSample> out(views.size());
  for (size_t v = 0; v < views.size(); ++v) {
    const LabelledView& view = views[v];
    ViewSample& s = out[v];
    s.route_m = view.route_m;
    for (int row = 0; row < view.labels.rows; ++row) {
      const uint8_t* label = view.labels.ptr<uint8_t>(row);
      const uint8_t* ok = valid.ptr<uint8_t>(row);
      const uint8_t* px = view.view.ptr<uint8_t>(row);
      for (int col = 0; col < view.labels.cols; ++col) {
        if (ok[col] == 0 || label[col] == kUnknown) continue;
        const Rgb rgb = ycbcrPixelToRgb(px + 3 * col);
        const bool free = label[col] == kFree;
        if (free)
          s.free.push_back(rgb);
        else if (with_obstacle)
          s.obstacle.push_back(rgb);
        if (row % stride == 0 && col % stride == 0) {
          s.scored.pixels.push_back(rgb);
          s.scored.free.push_back(free ? 1 : 0);
        }
      }
    }
  }
  return out;
}

SelectionGrid selectionGrid(const TrainerSettings& s) {
  SelectionGrid g;
  if (s.choose_kind)
    g.kinds = {ClassifierKind::kHistogram, ClassifierKind::kGmm};
  else
    g.kinds = {s.kind};
  if (s.choose_space)
    g.spaces = {FeatureSpace::kRgb, FeatureSpace::kNormalizedRgb, FeatureSpace::kHueSaturation};
  else
    g.spaces = {s.space};
  // Bins from 2 to 80 a channel, about 1.4x apart: nRGB's floor and walls
  // share a bin below 16 (F about 0.3) and it still gains at 56.
  if (s.bins == 0)
    g.bins = {2, 3, 4, 5, 7, 9, 12, 16, 22, 30, 40, 56, 80};
  else
    g.bins = {s.bins};
  if (s.components == 0)
    g.components = {1, 2, 3, 4, 5, 6};
  else
    g.components = {s.components};
  // Θ ten steps a decade over the whole range the sweeps look at.
  if (s.theta == 0.0)
    g.thetas = logSpace(1e-8, 1.0, 81).value();
  else
    g.thetas = {s.theta};
  return g;
}

base::Expected<ModelSelection> selectModel(std::span<const ViewSample> views,
                                           const SelectionGrid& grid,
                                           const SelectionOptions& options) {
  if (auto ok = checkGrid(grid); !ok) return base::Error{ok.error()};
  const double start_s = threadCpuSeconds();
  std::vector<double> route(views.size());
  for (size_t i = 0; i < views.size(); ++i)
    route[i] = views[i].route_m;
  auto folds = routeBlockFolds(route, options.folds, options.gap_views);
  if (!folds) return base::Error{folds.error()};

  std::vector<FoldData> data(folds.value().size());
  for (size_t f = 0; f < data.size(); ++f) {
    const Fold& fold = folds.value()[f];
    data[f].train = fold.train;
    groupByColour(views, fold.held_out, data[f]);
    const auto where = [&] {
      char s[96];
      std::snprintf(s, sizeof s, "fold %zu (views at %.1f-%.1f m)", f,
                    views[fold.held_out.front()].route_m, views[fold.held_out.back()].route_m);
      return std::string(s);
    };
    if (data[f].colours.empty())
      return base::Error{where() + ": no labelled pixel to score the fold on"};
    size_t free = 0;
    for (size_t i : fold.train)
      free += views[i].free.size();
    if (free == 0) return base::Error{where() + ": its training views have no free pixel"};
    if (options.obstacle_model) {
      size_t obstacle = 0;
      for (size_t i : fold.train)
        obstacle += views[i].obstacle.size();
      if (obstacle == 0)
        return base::Error{where() + ": its training views have no obstacle pixel"};
    }
  }

  ModelSelection out;
  out.folds = static_cast<int>(data.size());
  std::vector<FoldF> scores;  // per row
  std::vector<float> probability;
  for (ClassifierKind kind : grid.kinds) {
    for (FeatureSpace space : grid.spaces) {
      const std::vector<int>& ns = kind == ClassifierKind::kHistogram ? grid.bins : grid.components;
      const size_t cap =
          kind == ClassifierKind::kHistogram ? options.histogram_samples : options.gmm_samples;
      for (int n : ns) {
        FoldF fold_f;
        size_t parameters = 0;
        for (FoldData& d : data) {
          auto& pixels = d.free_by_cap[cap];
          if (pixels.empty()) pixels = spread(views, d.train, &ViewSample::free, cap);
          auto model = foldFit(kind, space, n, pixels, options);
          ++out.fits;
          if (!model) return base::Error{settingName(kind, space, n) + ": " + model.error()};
          parameters = freespace::parameterCount(model.value());
          std::optional<PixelClassifier> obstacle;
          if (options.obstacle_model) {
            auto& walls = d.obstacle_by_cap[cap];
            if (walls.empty()) walls = spread(views, d.train, &ViewSample::obstacle, cap);
            auto o = foldFit(kind, space, n, walls, options);
            ++out.fits;
            if (!o)
              return base::Error{settingName(kind, space, n) + " obstacle model: " + o.error()};
            obstacle = std::move(o).value();
          }
          probability.resize(d.colours.size());
          for (size_t i = 0; i < probability.size(); ++i) {
            const double p = freespace::probability(model.value(), d.colours[i]);
            // With an obstacle model a pixel is free iff p_free >= Θ and
            // p_free > p_obstacle (obstacle_model.hpp); NaN is never free.
            const bool beaten = obstacle && !(p > freespace::probability(*obstacle, d.colours[i]));
            probability[i] =
                beaten ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(p);
          }
          auto sweep =
              sweepCountedThresholds(probability, d.free_count, d.other_count, grid.thetas);
          if (!sweep) return base::Error{settingName(kind, space, n) + ": " + sweep.error()};
          std::vector<double> f;
          for (const SweepPoint& point : sweep.value())
            f.push_back(point.f());
          fold_f.f.push_back(std::move(f));
        }
        SelectionRow row{kind, space, n, 0.0, -1.0, 0.0, parameters};
        for (size_t j = 0; j < grid.thetas.size(); ++j) {
          const auto [mean, se] = meanSe(fold_f, j);
          // Ties go to the smaller Θ, which keeps recall.
          if (mean > row.f_mean || (mean == row.f_mean && grid.thetas[j] < row.theta)) {
            row.theta = grid.thetas[j];
            row.f_mean = mean;
            row.f_se = se;
          }
        }
        out.rows.push_back(row);
        scores.push_back(std::move(fold_f));
      }
    }
  }
  size_t best = 0;
  for (size_t r = 1; r < out.rows.size(); ++r)
    if (out.rows[r].f_mean > out.rows[best].f_mean) best = r;
  if (options.rule == SelectionRule::kOneStandardError) {
    const auto index = [&](size_t r) {
      const auto it = std::find(grid.thetas.begin(), grid.thetas.end(), out.rows[r].theta);
      return static_cast<size_t>(it - grid.thetas.begin());
    };
    size_t simplest = best;
    for (size_t r = 0; r < out.rows.size(); ++r) {
      const SelectionRow& row = out.rows[r];
      if (row.kind != out.rows[best].kind || row.space != out.rows[best].space) continue;
      if (row.parameters >= out.rows[simplest].parameters) continue;
      const double se = pairedSe(scores[best], index(best), scores[r], index(r));
      if (row.f_mean >= out.rows[best].f_mean - se) simplest = r;
    }
    best = simplest;
  }
  out.chosen = out.rows[best];
  out.cpu_s = threadCpuSeconds() - start_s;
  return out;
}

SelectionOptions selectionOptions(const TrainerSettings& s, size_t view_count) {
  SelectionOptions o;
  o.folds = view_count < static_cast<size_t>(s.folds) ? static_cast<int>(view_count) : s.folds;
  o.seed = s.seed;
  o.obstacle_model = s.obstacle_model;
  o.histogram_samples = s.max_samples;
  o.gmm_samples = std::min(o.gmm_samples, s.max_samples);
  o.rule = s.one_standard_error ? SelectionRule::kOneStandardError : SelectionRule::kBestMean;
  return o;
}

base::Expected<ModelSelection> selectModel(const std::vector<LabelledView>& views,
                                           const cv::Mat& valid, const TrainerSettings& s) {
  if (views.size() < 2) {
    return base::Error{std::to_string(views.size()) +
                       " labelled view(s): cross-validation needs at least 2"};
  }
  const double start_s = threadCpuSeconds();
  const std::vector<ViewSample> samples =
      sampleViews(views, valid, kSelectionScoreStride, s.obstacle_model);
  auto selection = selectModel(samples, selectionGrid(s), selectionOptions(s, views.size()));
  if (selection) selection.value().cpu_s = threadCpuSeconds() - start_s;  // with the sampling
  return selection;
}

}  // namespace autochroma::freespace
