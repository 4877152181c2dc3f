// Choosing the classifier's settings by cross-validation over route-ordered
// folds (model_selection.hpp), on synthetic views whose colours and labels
// are known, so the right number of bins, components and Θ is known too.
#include "freespace/model_selection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <string>
#include <vector>

#include "base/random.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/model_selection_folds.hpp"
#include "support/two_region_views.hpp"

namespace autochroma::freespace {
namespace {

using testing::allValid;
using testing::putJittered;
using testing::putRgb;
constexpr int kSize = testing::kViewSize;

// The route position of each view's index in `order`.
std::vector<size_t> routeOrder(std::span<const double> route_m) {
  std::vector<size_t> order(route_m.size());
  for (size_t i = 0; i < order.size(); ++i)
    order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](size_t a, size_t b) { return route_m[a] < route_m[b]; });
  return order;
}

TEST(RouteBlockFolds, AreContiguousAlongTheRouteDisjointAndCoverEveryView) {
  // 14 views kept out of order (as a drive back along the route keeps them).
  const std::vector<double> route = {9.5,  1.3, 22.7, 4.5,  2.9,  14.4, 6.2,
                                     21.0, 7.8, 11.1, 19.4, 12.8, 17.8, 16.1};
  const std::vector<size_t> order = routeOrder(route);
  std::vector<size_t> position(route.size());
  for (size_t p = 0; p < order.size(); ++p)
    position[order[p]] = p;
  for (int k : {2, 4, 5, 7, 14}) {
    SCOPED_TRACE(k);
    auto folds = routeBlockFolds(route, k);
    ASSERT_TRUE(folds.ok()) << folds.error();
    ASSERT_EQ(folds.value().size(), static_cast<size_t>(k));
    std::multiset<size_t> held;
    size_t smallest = route.size();
    size_t largest = 0;
    for (const Fold& f : folds.value()) {
      ASSERT_FALSE(f.held_out.empty());
      smallest = std::min(smallest, f.held_out.size());
      largest = std::max(largest, f.held_out.size());
      // Contiguous: the held-out views are consecutive route positions.
      std::vector<size_t> p;
      for (size_t v : f.held_out)
        p.push_back(position[v]);
      std::sort(p.begin(), p.end());
      EXPECT_EQ(p.back() - p.front() + 1, p.size());
      // Training is exactly the rest.
      EXPECT_EQ(f.train.size() + f.held_out.size(), route.size());
      for (size_t v : f.train)
        EXPECT_EQ(std::count(f.held_out.begin(), f.held_out.end(), v), 0) << v;
      held.insert(f.held_out.begin(), f.held_out.end());
    }
    EXPECT_LE(largest - smallest, 1U);
    // Disjoint and covering: every view held out exactly once.
    EXPECT_EQ(held.size(), route.size());
    for (size_t v = 0; v < route.size(); ++v)
      EXPECT_EQ(held.count(v), 1U) << v;
  }
}

TEST(RouteBlockFolds, AGapLeavesTheBorderingViewsOutOfTraining) {
  const std::vector<double> route = {0, 1, 2, 3, 4, 5, 6, 7};
  auto folds = routeBlockFolds(route, 4, 1);
  ASSERT_TRUE(folds.ok()) << folds.error();
  // Fold 1 holds out views 2 and 3; 1 and 4 border it.
  EXPECT_EQ(folds.value()[1].held_out, (std::vector<size_t>{2, 3}));
  EXPECT_EQ(folds.value()[1].train, (std::vector<size_t>{0, 5, 6, 7}));
  EXPECT_EQ(folds.value()[0].train, (std::vector<size_t>{3, 4, 5, 6, 7}));
  // Ties keep the order the views came in.
  auto tied = routeBlockFolds(std::vector<double>(6, 0.0), 3);
  ASSERT_TRUE(tied.ok());
  EXPECT_EQ(tied.value()[2].held_out, (std::vector<size_t>{4, 5}));
}

TEST(RouteBlockFolds, RefusesWhatCannotBeFoldedNamingTheArgument) {
  const std::vector<double> route = {0, 1, 2, 3};
  const auto error = [](const base::Expected<std::vector<Fold>>& r) {
    return r.ok() ? std::string("(ok)") : r.error();
  };
  EXPECT_NE(error(routeBlockFolds(route, 1)).find("folds: 1"), std::string::npos);
  EXPECT_NE(error(routeBlockFolds(route, 5)).find("folds: 5"), std::string::npos);
  EXPECT_NE(error(routeBlockFolds(route, 2, -1)).find("gap_views"), std::string::npos);
  EXPECT_NE(error(routeBlockFolds(route, 2, 2)).find("gap_views"), std::string::npos);
  const std::vector<double> bad = {0, std::numeric_limits<double>::quiet_NaN(), 2};
  EXPECT_NE(error(routeBlockFolds(bad, 2)).find("route_m[1]"), std::string::npos);
}

// A view made of colour runs: `parts` gives each colour, its label and how
// many of the view's pixels it takes, row-major; the rest is unknown.
struct Part {
  Rgb rgb;
  uint8_t label;
  int pixels;
};

LabelledView composedView(const std::vector<Part>& parts, double route_m, uint64_t seed) {
  base::Random random(seed);
  LabelledView v;
  v.view = cv::Mat::zeros(kSize, kSize, CV_8UC3);
  v.labels = cv::Mat(kSize, kSize, CV_8UC1, cv::Scalar(kUnknown));
  v.route_m = route_m;
  int i = 0;
  for (const Part& part : parts) {
    for (int k = 0; k < part.pixels && i < kSize * kSize; ++k, ++i) {
      putJittered(v.view.ptr<uint8_t>(i / kSize) + 3 * (i % kSize), part.rgb, random);
      v.labels.at<uint8_t>(i / kSize, i % kSize) = part.label;
    }
  }
  v.truth = v.labels.clone();
  return v;
}

std::vector<ViewSample> samplesOf(const std::vector<Part>& parts, int views) {
  std::vector<LabelledView> vs;
  for (int i = 0; i < views; ++i)
    vs.push_back(composedView(parts, 1.5 * i, static_cast<uint64_t>(i + 1)));
  return sampleViews(vs, allValid(), 1, false);
}

SelectionGrid grid(ClassifierKind kind, FeatureSpace space, std::vector<int> ns,
                   std::vector<double> thetas) {
  SelectionGrid g;
  g.kinds = {kind};
  g.spaces = {space};
  (kind == ClassifierKind::kHistogram ? g.bins : g.components) = std::move(ns);
  g.thetas = std::move(thetas);
  return g;
}

SelectionOptions folds(int k) {
  SelectionOptions o;
  o.folds = k;
  return o;
}

TEST(SelectModel, PicksTheFewestBinsThatSeparateFloorFromWall) {
  // Floor grey 40 and wall grey 110 share a bin at 1 and 2 bins a channel
  // (edge at 127.5) and fall in bins 1 and 3 at 8 (edges every 31.9).
  const std::vector<Part> parts = {{{40, 40, 40}, kFree, 500}, {{110, 110, 110}, kObstacle, 524}};
  const auto samples = samplesOf(parts, 8);
  auto s = selectModel(
      samples,
      grid(ClassifierKind::kHistogram, FeatureSpace::kRgb, {1, 2, 8, 16}, {1e-4, 1e-2, 0.5}),
      folds(4));
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(s.value().chosen.n, 8);  // 16 separates too, and loses the tie to fewer bins
  EXPECT_DOUBLE_EQ(s.value().chosen.f_mean, 1.0);
  EXPECT_EQ(s.value().folds, 4);
  EXPECT_EQ(s.value().fits, 4U * 4U);  // every n on every fold
  ASSERT_EQ(s.value().rows.size(), 4U);
  // One bin calls everything free: precision 500/1024.
  const double all_free = 2 * (500.0 / 1024) / (1 + 500.0 / 1024);
  EXPECT_NEAR(s.value().rows[0].f_mean, all_free, 1e-9);
  EXPECT_NEAR(s.value().rows[1].f_mean, all_free, 1e-9);
}

TEST(SelectModel, PicksTheThetaThatDropsTheFloorColourTheWallsShare) {
  // The floor is 90 % grey 40 and 10 % grey 200; every wall is grey 200. At
  // 4 bins a channel the two greys are one bin each, P = 0.9 and 0.1:
  //   Θ <= 0.1:       everything free, precision 1/2, recall 1: F 2/3;
  //   0.1 < Θ <= 0.9: only grey 40, precision 1, recall 0.9:    F 0.947;
  //   Θ > 0.9:        nothing free:                             F 0.
  const std::vector<Part> parts = {
      {{40, 40, 40}, kFree, 450}, {{200, 200, 200}, kFree, 50}, {{200, 200, 200}, kObstacle, 500}};
  const auto samples = samplesOf(parts, 8);
  const std::vector<double> thetas = {0.01, 0.05, 0.2, 0.5, 0.95};
  auto s = selectModel(samples, grid(ClassifierKind::kHistogram, FeatureSpace::kRgb, {4}, thetas),
                       folds(4));
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(s.value().chosen.n, 4);
  EXPECT_DOUBLE_EQ(s.value().chosen.theta, 0.2);  // ties to 0.5 go to the smaller
  EXPECT_NEAR(s.value().chosen.f_mean, 2 * 0.9 / 1.9, 1e-9);
  EXPECT_NEAR(s.value().chosen.f_se, 0.0, 1e-9);  // every fold is alike
}

TEST(SelectModel, PicksTwoComponentsForAFloorOfTwoColoursWithTheWallBetween) {
  // One Gaussian over both floor colours is widest at the wall's colour
  // halfway between them, so no Θ keeps the floor and drops the wall; two
  // components do. With the one-standard-error rule the third component,
  // which gains nothing, is not taken either.
  const std::vector<Part> parts = {
      {{40, 40, 200}, kFree, 300}, {{200, 40, 40}, kFree, 300}, {{120, 40, 120}, kObstacle, 424}};
  const auto samples = samplesOf(parts, 8);
  SelectionOptions o = folds(4);
  o.rule = SelectionRule::kOneStandardError;
  auto s = selectModel(
      samples,
      grid(ClassifierKind::kGmm, FeatureSpace::kRgb, {1, 2, 3}, logSpace(1e-6, 1.0, 25).value()),
      o);
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(s.value().chosen.n, 2);
  EXPECT_GE(s.value().chosen.f_mean, 0.99);
  EXPECT_LT(s.value().rows[0].f_mean, 0.9);  // K = 1
}

TEST(SelectModel, ChoosesTheClassifierAndSpaceThatSeparate) {
  // Floor and wall differ only in brightness: normalised RGB and
  // hue-saturation see one colour, RGB sees two.
  const std::vector<Part> parts = {{{60, 90, 120}, kFree, 500}, {{120, 180, 240}, kObstacle, 524}};
  const auto samples = samplesOf(parts, 6);
  SelectionGrid g;
  g.kinds = {ClassifierKind::kHistogram, ClassifierKind::kGmm};
  g.spaces = {FeatureSpace::kNormalizedRgb, FeatureSpace::kHueSaturation, FeatureSpace::kRgb};
  g.bins = {8};
  g.components = {1};
  g.thetas = logSpace(1e-6, 1.0, 13).value();
  auto s = selectModel(samples, g, folds(3));
  ASSERT_TRUE(s.ok()) << s.error();
  EXPECT_EQ(s.value().rows.size(), 6U);
  EXPECT_EQ(s.value().chosen.space, FeatureSpace::kRgb);
  EXPECT_EQ(s.value().chosen.kind, ClassifierKind::kHistogram);  // first of the tie at F = 1
  EXPECT_DOUBLE_EQ(s.value().chosen.f_mean, 1.0);
}

TEST(SelectModel, AFoldWithNothingToScoreOrTrainOnIsAnErrorNamingIt) {
  const auto drive = [] {
    std::vector<LabelledView> vs;
    for (int i = 0; i < 6; ++i)
      vs.push_back(composedView({{{40, 40, 40}, kFree, 500}, {{110, 110, 110}, kObstacle, 524}},
                                2.0 * i, static_cast<uint64_t>(i + 1)));
    return vs;
  };
  const SelectionGrid g = grid(ClassifierKind::kHistogram, FeatureSpace::kRgb, {8}, {1e-3, 1e-1});
  // The laser saw nothing in the views at 8 m and 10 m: the fold holding them
  // has no labelled pixel.
  std::vector<LabelledView> vs = drive();
  vs[4].labels.setTo(kUnknown);
  vs[5].labels.setTo(kUnknown);
  auto s = selectModel(sampleViews(vs, allValid(), 1, false), g, folds(3));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("fold 2 (views at 8.0-10.0 m)"), std::string::npos) << s.error();
  EXPECT_NE(s.error().find("no labelled pixel"), std::string::npos) << s.error();
  // Only walls from 4 m on: the first fold has no free pixel to learn from.
  vs = drive();
  for (size_t i = 2; i < vs.size(); ++i)
    vs[i].labels.setTo(kObstacle);
  s = selectModel(sampleViews(vs, allValid(), 1, false), g, folds(3));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("fold 0 (views at 0.0-2.0 m)"), std::string::npos) << s.error();
  EXPECT_NE(s.error().find("no free pixel"), std::string::npos) << s.error();
}

TEST(SelectModel, RefusesABadGridNamingTheEntry) {
  const auto samples =
      samplesOf({{{40, 40, 40}, kFree, 500}, {{110, 110, 110}, kObstacle, 524}}, 4);
  const auto error = [&](const SelectionGrid& g) {
    auto s = selectModel(samples, g, folds(2));
    return s.ok() ? std::string("(ok)") : s.error();
  };
  const auto hist = [](std::vector<int> bins, std::vector<double> thetas) {
    return grid(ClassifierKind::kHistogram, FeatureSpace::kRgb, std::move(bins), std::move(thetas));
  };
  EXPECT_NE(error(hist({8, 0}, {0.1})).find("grid.bins[1]: 0 is outside 1..256"),
            std::string::npos);
  EXPECT_NE(error(hist({257}, {0.1})).find("grid.bins[0]: 257"), std::string::npos);
  EXPECT_NE(error(hist({8}, {})).find("grid.thetas: empty"), std::string::npos);
  EXPECT_NE(error(hist({8}, {0.1, 0.0})).find("grid.thetas[1]"), std::string::npos);
  EXPECT_NE(error(hist({8}, {1.5})).find("grid.thetas[0]"), std::string::npos);
  EXPECT_NE(error(hist({}, {0.1})).find("grid.bins: empty"), std::string::npos);
  EXPECT_NE(error(grid(ClassifierKind::kGmm, FeatureSpace::kRgb, {17}, {0.1}))
                .find("grid.components[0]: 17 is outside 1..16"),
            std::string::npos);
  SelectionGrid none = hist({8}, {0.1});
  none.kinds.clear();
  EXPECT_NE(error(none).find("grid.kinds: empty"), std::string::npos);
  auto s = selectModel(samples, hist({8}, {0.1}), folds(5));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().find("folds: 5"), std::string::npos) << s.error();
}

TEST(SelectionGrid, ZeroMeansChosenAndAValueIsKept) {
  TrainerSettings s;
  s.kind = ClassifierKind::kHistogram;
  s.bins = 0;
  s.theta = 0.0;
  SelectionGrid g = selectionGrid(s);
  EXPECT_EQ(g.kinds, (std::vector<ClassifierKind>{ClassifierKind::kHistogram}));
  EXPECT_EQ(g.spaces, (std::vector<FeatureSpace>{FeatureSpace::kNormalizedRgb}));
  EXPECT_GT(g.bins.size(), 5U);
  EXPECT_GT(g.thetas.size(), 40U);
  EXPECT_TRUE(std::is_sorted(g.thetas.begin(), g.thetas.end()));
  s.bins = 22;
  s.theta = 0.003;
  s.choose_kind = true;
  s.choose_space = true;
  s.components = 2;
  g = selectionGrid(s);
  EXPECT_EQ(g.kinds.size(), 2U);
  EXPECT_EQ(g.spaces.size(), 3U);
  EXPECT_EQ(g.bins, (std::vector<int>{22}));
  EXPECT_EQ(g.components, (std::vector<int>{2}));
  EXPECT_EQ(g.thetas, (std::vector<double>{0.003}));
}

}  // namespace
}  // namespace autochroma::freespace
