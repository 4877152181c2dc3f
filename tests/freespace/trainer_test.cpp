// The free-space trainer on synthetic laser-labelled views whose colours are
// known: a floor colour the laser called free and a wall colour it called
// obstacle, each jittered, with the boundary moving from view to view. What
// the views hold is known exactly, so precision, recall and F are judged
// against it, not against the trainer's own output.
#include "freespace/trainer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "base/random.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/model_selection.hpp"
#include "hal/ycbcr.hpp"
#include "support/two_region_views.hpp"

namespace autochroma::freespace {
namespace {

using testing::allValid;
using testing::kJitter;
using testing::putJittered;
using testing::putRgb;
using testing::twoRegionView;
constexpr int kSize = testing::kViewSize;
constexpr Rgb kFloor = testing::kFloorRgb;
constexpr Rgb kWall = testing::kWallRgb;
constexpr Rgb kGrass{40, 190, 60};  // neither class has seen it

// A view of one colour everywhere (labels free, as it does not matter).
LabelledView plainView(Rgb rgb, uint64_t seed) {
  return twoRegionView(kSize, seed, rgb, rgb);
}

std::vector<LabelledView> views(int count, uint64_t seed) {
  std::vector<LabelledView> out;
  for (int i = 0; i < count; ++i)
    out.push_back(twoRegionView(8 + (i * 5) % 17, seed * 1000 + static_cast<uint64_t>(i)));
  return out;
}

TrainerSettings settings(ClassifierKind kind) {
  TrainerSettings s;
  s.kind = kind;
  s.space = FeatureSpace::kNormalizedRgb;
  s.bins = 12;
  s.components = 1;
  s.theta = 0.0;
  s.max_samples = 4000;
  s.restarts = 1;
  return s;
}

class TrainerOnSeparableColours : public ::testing::TestWithParam<ClassifierKind> {};

TEST_P(TrainerOnSeparableColours, ScoresFAtLeast099OnTestViewsWithAThetaInZeroOne) {
  const std::vector<LabelledView> train = views(6, 1);
  const std::vector<LabelledView> held_out = views(2, 2);
  const std::vector<LabelledView> test = views(4, 3);
  FreeSpaceClassifier c;
  EXPECT_FALSE(c.trained());
  const base::Status ok = c.train(train, held_out, allValid(), settings(GetParam()));
  ASSERT_TRUE(ok.ok()) << ok.error();
  EXPECT_TRUE(c.trained());
  EXPECT_GT(c.theta(), 0.0);
  EXPECT_LE(c.theta(), 1.0);
  EXPECT_GT(c.trainingPixels(), 0U);
  EXPECT_LE(c.trainingPixels(), 4000U);
  const Scores s = c.score(test, allValid());
  EXPECT_GE(s.laser.f(), 0.99) << "tp " << s.laser.tp << " fp " << s.laser.fp << " fn "
                               << s.laser.fn << " tn " << s.laser.tn;
  EXPECT_EQ(s.laser.total(), 4U * kSize * kSize);
  // The synthetic truth is the labels, so it scores the same.
  EXPECT_EQ(s.truth, s.laser);
  // And per pixel: the floor's pixels are free, the wall's are obstacles.
  cv::Mat classes;
  c.classify(test[0].view, allValid(), classes);
  EXPECT_EQ(cv::countNonZero(classes != test[0].labels), 0);
}

INSTANTIATE_TEST_SUITE_P(BothKinds, TrainerOnSeparableColours,
                         ::testing::Values(ClassifierKind::kHistogram, ClassifierKind::kGmm),
                         [](const auto& param_info) {
                           return std::string(name(param_info.param));
                         });

TEST(Trainer, EverythingChosenLeavesEverySettingToCrossValidation) {
  const TrainerSettings s = everythingChosen(42);
  EXPECT_TRUE(s.choose_kind);
  EXPECT_TRUE(s.choose_space);
  EXPECT_EQ(s.bins, 0);
  EXPECT_EQ(s.components, 0);
  EXPECT_EQ(s.theta, 0.0);
  EXPECT_EQ(s.seed, 42U);
  EXPECT_TRUE(choosesSettings(s));
  TrainerSettings fixed;  // a GMM of 1 component, nRGB
  fixed.theta = 0.5;
  EXPECT_FALSE(choosesSettings(fixed));
}

TEST(Trainer, AFixedThetaIsKeptAndNeedsNoHeldOutViews) {
  FreeSpaceClassifier c;
  TrainerSettings s = settings(ClassifierKind::kHistogram);
  s.theta = 0.001;
  const base::Status ok = c.train(views(4, 1), {}, allValid(), s);
  ASSERT_TRUE(ok.ok()) << ok.error();
  EXPECT_DOUBLE_EQ(c.theta(), 0.001);
  EXPECT_EQ(c.components(), 0);
  EXPECT_EQ(c.parameterCount(), 12U * 12U * 12U);
}

TEST(Trainer, PixelsOutsideTheValidMaskAreNeitherClassifiedNorScored) {
  FreeSpaceClassifier c;
  const base::Status ok =
      c.train(views(4, 1), views(2, 2), allValid(), settings(ClassifierKind::kGmm));
  ASSERT_TRUE(ok.ok()) << ok.error();
  cv::Mat valid = allValid();
  valid.rowRange(0, 8).setTo(0);
  cv::Mat classes;
  const LabelledView v = twoRegionView(16, 9);
  c.classify(v.view, valid, classes);
  EXPECT_EQ(cv::countNonZero(classes.rowRange(0, 8) != kUnknown), 0);
  EXPECT_EQ(cv::countNonZero(classes.rowRange(8, kSize) == kUnknown), 0);
  EXPECT_EQ(c.score({v}, valid).laser.total(), static_cast<uint64_t>((kSize - 8) * kSize));
}

TEST(Trainer, ObstacleModelCallsAColourNeitherClassHasUnknown) {
  for (ClassifierKind kind : {ClassifierKind::kHistogram, ClassifierKind::kGmm}) {
    SCOPED_TRACE(name(kind));
    TrainerSettings s = settings(kind);
    s.obstacle_model = true;
    FreeSpaceClassifier c;
    const base::Status ok = c.train(views(6, 1), views(2, 2), allValid(), s);
    ASSERT_TRUE(ok.ok()) << ok.error();
    EXPECT_TRUE(c.settings().obstacle_model);
    cv::Mat classes;
    c.classify(plainView(kGrass, 5).view, allValid(), classes);
    EXPECT_EQ(cv::countNonZero(classes != kUnknown), 0) << "grass is neither floor nor wall";
    c.classify(plainView(kFloor, 6).view, allValid(), classes);
    EXPECT_EQ(cv::countNonZero(classes != kFree), 0);
    c.classify(plainView(kWall, 7).view, allValid(), classes);
    EXPECT_EQ(cv::countNonZero(classes != kObstacle), 0);
    EXPECT_TRUE(c.toMessage().has_obstacle());
  }
}

TEST(Trainer, WithoutAnObstacleModelAnUnseenColourIsNotFree) {
  FreeSpaceClassifier c;
  const base::Status ok =
      c.train(views(6, 1), views(2, 2), allValid(), settings(ClassifierKind::kGmm));
  ASSERT_TRUE(ok.ok()) << ok.error();
  cv::Mat classes;
  c.classify(plainView(kGrass, 5).view, allValid(), classes);
  EXPECT_EQ(cv::countNonZero(classes != kObstacle), 0);
  EXPECT_FALSE(c.toMessage().has_obstacle());
}

TEST(Trainer, BadSettingsAreErrorsAndLeaveTheModelAsItWas) {
  const std::vector<LabelledView> train = views(4, 1);
  const std::vector<LabelledView> held_out = views(2, 2);
  for (ClassifierKind kind : {ClassifierKind::kHistogram, ClassifierKind::kGmm}) {
    SCOPED_TRACE(name(kind));
    FreeSpaceClassifier fresh;
    TrainerSettings s = settings(kind);

    s.theta = -0.1;
    base::Status st = fresh.train(train, held_out, allValid(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find("theta"), std::string::npos) << st.error();
    s.theta = 1.5;
    st = fresh.train(train, held_out, allValid(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find("theta"), std::string::npos) << st.error();

    // Bins and components outside their ranges (0 chooses them).
    s.theta = 0.01;
    TrainerSettings bad = s;
    (kind == ClassifierKind::kHistogram ? bad.bins : bad.components) = 300;
    st = fresh.train(train, held_out, allValid(), bad);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find(kind == ClassifierKind::kHistogram ? "bins: 300 is outside 1..256"
                                                                 : "components: 300 is outside"),
              std::string::npos)
        << st.error();
    (kind == ClassifierKind::kHistogram ? bad.bins : bad.components) = -1;
    EXPECT_FALSE(fresh.train(train, held_out, allValid(), bad).ok());
    // Cross-validation needs folds, and views to fold.
    bad = s;
    bad.theta = 0.0;
    bad.folds = 1;
    st = fresh.train(train, held_out, allValid(), bad);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find("folds: 1"), std::string::npos) << st.error();
    bad.folds = 7;
    st = fresh.train({views(1, 1)}, {}, allValid(), bad);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find("choosing the settings: 1 labelled view"), std::string::npos)
        << st.error();

    // Nothing to train on, with Θ fixed and with Θ to choose.
    s.theta = 0.01;
    st = fresh.train({}, {}, allValid(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find("training"), std::string::npos) << st.error();
    s.theta = 0.0;
    st = fresh.train({}, {}, allValid(), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find("choosing the settings"), std::string::npos) << st.error();
    // Views whose pixels are all outside the valid mask are as empty.
    s.theta = 0.01;
    st = fresh.train(train, {}, cv::Mat::zeros(kSize, kSize, CV_8UC1), s);
    ASSERT_FALSE(st.ok());
    EXPECT_NE(st.error().find("training"), std::string::npos) << st.error();
    EXPECT_FALSE(fresh.trained());

    // A failed retraining keeps the model that was there.
    FreeSpaceClassifier c;
    s.theta = 0.0;
    st = c.train(train, held_out, allValid(), s);
    ASSERT_TRUE(st.ok()) << st.error();
    const double theta = c.theta();
    s.theta = 2.0;
    EXPECT_FALSE(c.train(train, held_out, allValid(), s).ok());
    EXPECT_TRUE(c.trained());
    EXPECT_EQ(c.theta(), theta);
    EXPECT_GE(c.score(views(2, 3), allValid()).laser.f(), 0.99);
  }
}

TEST(Trainer, ChoosesThetaByCrossValidationWithoutHeldOutViews) {
  // Every view is held out once in turn: no view needs to be set apart.
  FreeSpaceClassifier c;
  const base::Status ok = c.train(views(6, 1), {}, allValid(), settings(ClassifierKind::kGmm));
  ASSERT_TRUE(ok.ok()) << ok.error();
  ASSERT_NE(c.selection(), nullptr);
  EXPECT_EQ(c.selection()->folds, 6);  // fewer views than the 7 folds: one view a fold
  EXPECT_GT(c.theta(), 0.0);
  EXPECT_EQ(c.settings().theta, c.theta());
  EXPECT_GE(c.selection()->chosen.f_mean, 0.99);
  EXPECT_GE(c.score(views(2, 3), allValid()).laser.f(), 0.99);
  // Given by hand, nothing is chosen.
  TrainerSettings fixed = settings(ClassifierKind::kGmm);
  fixed.theta = 0.001;
  ASSERT_TRUE(c.train(views(6, 1), {}, allValid(), fixed).ok());
  EXPECT_EQ(c.selection(), nullptr);
}

TEST(Trainer, ChosenSettingsRoundTripThroughTheModelMessage) {
  // The classifier, its space, the bins or components and Θ all chosen.
  TrainerSettings s = settings(ClassifierKind::kGmm);
  s.choose_kind = true;
  s.choose_space = true;
  s.bins = 0;
  s.components = 0;
  s.folds = 3;
  FreeSpaceClassifier c;
  const base::Status ok = c.train(views(6, 1), {}, allValid(), s);
  ASSERT_TRUE(ok.ok()) << ok.error();
  const ModelSelection* chosen = c.selection();
  ASSERT_NE(chosen, nullptr);
  EXPECT_EQ(chosen->rows.size(),
            3U * (selectionGrid(s).bins.size() + selectionGrid(s).components.size()));
  const TrainerSettings& used = c.settings();
  EXPECT_EQ(used.kind, chosen->chosen.kind);
  EXPECT_EQ(used.space, chosen->chosen.space);
  EXPECT_EQ(used.theta, chosen->chosen.theta);
  EXPECT_EQ(used.kind == ClassifierKind::kHistogram ? used.bins : used.components,
            chosen->chosen.n);

  auto back = FreeSpaceClassifier::fromMessage(c.toMessage());
  ASSERT_TRUE(back.ok()) << back.error();
  const TrainerSettings& loaded = back.value().settings();
  EXPECT_EQ(loaded.kind, used.kind);
  EXPECT_EQ(loaded.space, used.space);
  EXPECT_EQ(loaded.theta, used.theta);
  if (used.kind == ClassifierKind::kHistogram)
    EXPECT_EQ(loaded.bins, used.bins);
  else
    EXPECT_EQ(loaded.components, used.components);
  EXPECT_EQ(back.value().selection(), nullptr);  // a loaded model was chosen elsewhere
  const LabelledView v = twoRegionView(11, 77);
  cv::Mat a, b;
  c.classify(v.view, allValid(), a);
  back.value().classify(v.view, allValid(), b);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
}

TEST(PixelsLabelled, TakesOnlyTheLabelInsideTheValidMask) {
  // Floor (free) in columns 0..11, wall (obstacle) from 12; columns 0..3 are
  // outside the valid mask and painted grass there, so a pixel taken from them
  // would show.
  LabelledView v = twoRegionView(12, 1);
  base::Random random(2);
  for (int row = 0; row < kSize; ++row)
    for (int col = 0; col < 4; ++col)
      putJittered(v.view.ptr<uint8_t>(row) + 3 * col, kGrass, random);
  cv::Mat valid = allValid();
  valid.colRange(0, 4).setTo(0);

  const std::vector<Rgb> free = pixelsLabelled({v}, valid, kFree, 0);
  EXPECT_EQ(free.size(), static_cast<size_t>(8 * kSize));
  const std::vector<Rgb> wall = pixelsLabelled({v}, valid, kObstacle, 0);
  EXPECT_EQ(wall.size(), static_cast<size_t>(20 * kSize));
  const auto near = [](const Rgb& p, Rgb c) {
    return std::abs(p.r - c.r) <= kJitter + 2 && std::abs(p.g - c.g) <= kJitter + 2 &&
           std::abs(p.b - c.b) <= kJitter + 2;
  };
  for (const Rgb& p : free)
    ASSERT_TRUE(near(p, kFloor)) << int{p.r} << "," << int{p.g} << "," << int{p.b};
  for (const Rgb& p : wall)
    ASSERT_TRUE(near(p, kWall)) << int{p.r} << "," << int{p.g} << "," << int{p.b};
  // With every pixel valid the grass comes in as free.
  EXPECT_EQ(pixelsLabelled({v}, allValid(), kFree, 0).size(), static_cast<size_t>(12 * kSize));
  EXPECT_TRUE(pixelsLabelled({v}, valid, kUnknown, 0).empty());
}

TEST(PixelsLabelled, RespectsTheMaximumCountAndSpreadsOverEveryView) {
  // Three views of 16 free columns each: 3 * 512 = 1536 free pixels.
  const std::vector<LabelledView> vs = {twoRegionView(16, 1), twoRegionView(16, 2),
                                        twoRegionView(16, 3)};
  const size_t total = 3U * 16U * kSize;
  EXPECT_EQ(pixelsLabelled(vs, allValid(), kFree, 0).size(), total);
  EXPECT_EQ(pixelsLabelled(vs, allValid(), kFree, total).size(), total);
  EXPECT_EQ(pixelsLabelled(vs, allValid(), kFree, 10 * total).size(), total);
  for (size_t max : {1UL, 7UL, 100UL, 500UL, 1000UL, total - 1}) {
    const std::vector<Rgb> some = pixelsLabelled(vs, allValid(), kFree, max);
    EXPECT_LE(some.size(), max) << max;
    EXPECT_GE(some.size(), std::min(max, total) / 2) << max;  // even spreading, not a prefix cut
  }
  // The last view contributes too when the count is capped: make its floor a
  // different colour and look for it.
  std::vector<LabelledView> marked = vs;
  marked[2] = twoRegionView(16, 3, kGrass, kWall);
  const std::vector<Rgb> some = pixelsLabelled(marked, allValid(), kFree, 100);
  EXPECT_TRUE(std::any_of(some.begin(), some.end(), [](const Rgb& p) { return p.g > 150; }));
}

TEST(YcbcrPixelToRgb, InvertsTheCameraEncodingToWithinRounding) {
  for (Rgb c : {kFloor, kWall, kGrass, Rgb{0, 0, 0}, Rgb{255, 255, 255}}) {
    uint8_t ycc[3];
    putRgb(ycc, c.r, c.g, c.b);
    const Rgb back = ycbcrPixelToRgb(ycc);
    EXPECT_LE(std::abs(back.r - c.r), 2);
    EXPECT_LE(std::abs(back.g - c.g), 2);
    EXPECT_LE(std::abs(back.b - c.b), 2);
  }
}

TEST(LabelAgreement, CountsByHandOnATinyExample) {
  // labels   F F O      truth  F O O
  //          O U F             F F U
  // Where both say something: (F,F) tp, (F,O) fp, (O,O) tn, (O,F) fn; the
  // unknown label and the unknown truth are skipped.
  LabelledView v;
  v.labels = (cv::Mat_<uint8_t>(2, 3) << kFree, kFree, kObstacle, kObstacle, kUnknown, kFree);
  v.truth = (cv::Mat_<uint8_t>(2, 3) << kFree, kObstacle, kObstacle, kFree, kFree, kUnknown);
  v.view = cv::Mat::zeros(2, 3, CV_8UC3);
  Scores s = labelAgreement({v});
  EXPECT_EQ(s.truth, (Confusion{1, 1, 1, 1}));
  EXPECT_EQ(s.laser.total(), 0U);

  // A view without ground truth adds nothing; a second copy doubles the counts.
  LabelledView no_truth = v;
  no_truth.truth = cv::Mat();
  s = labelAgreement({v, no_truth, v});
  EXPECT_EQ(s.truth, (Confusion{2, 2, 2, 2}));
  EXPECT_DOUBLE_EQ(s.truth.precision(), 0.5);
  EXPECT_DOUBLE_EQ(s.truth.recall(), 0.5);
  EXPECT_DOUBLE_EQ(s.truth.f(), 0.5);
  EXPECT_EQ(labelAgreement({no_truth}).truth.total(), 0U);
  EXPECT_EQ(labelAgreement({}).truth.total(), 0U);
}

TEST(ClassifierKindNames, ParseAndPrintAreInverse) {
  for (ClassifierKind kind : {ClassifierKind::kHistogram, ClassifierKind::kGmm}) {
    auto parsed = parseClassifierKind(name(kind));
    ASSERT_TRUE(parsed.ok()) << parsed.error();
    EXPECT_EQ(parsed.value(), kind);
  }
  auto bad = parseClassifierKind("svm");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().find("svm"), std::string::npos) << bad.error();
}

}  // namespace
}  // namespace autochroma::freespace
