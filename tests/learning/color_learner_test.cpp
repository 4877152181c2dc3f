// learnColor (Algorithm 1 lines 10-16: PossibleGaussianFit, then a Gaussian or
// a histogram), the same steps one at a time as the robot takes them, and
// selectCandidatePixels (which region pixels are worth learning from).
#include "learning/color_learner.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <variant>
#include <vector>

namespace autochroma::learning {
namespace {

using ::testing::ElementsAre;
using vision::Color3;

constexpr size_t kN = 500;

uint8_t pixel(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

std::vector<Color3> gaussianPixels(base::Random& rng, size_t n, std::array<double, 3> mean,
                                   double sigma) {
  std::vector<Color3> out(n);
  for (Color3& s : out) {
    for (int i = 0; i < 3; ++i)
      s[i] = pixel(rng.normal(mean[static_cast<size_t>(i)], sigma));
  }
  return out;
}

// Two equal modes 6 sigma apart along channel 0: a lit and a shadowed surface.
std::vector<Color3> twoModePixels(base::Random& rng, size_t n, double sigma) {
  std::vector<Color3> out(n);
  for (Color3& s : out) {
    const double y = rng.uniform() < 0.5 ? 90.0 : 90.0 + 6.0 * sigma;
    s = Color3{{pixel(rng.normal(y, sigma)), pixel(rng.normal(120, sigma)),
                pixel(rng.normal(140, sigma))}};
  }
  return out;
}

// The generator's next output, without disturbing `rng`.
uint64_t peek(const base::Random& rng) {
  base::Random copy = rng;
  return copy.next();
}

TEST(LearnColor, GaussianSamplesGiveAGaussian) {
  base::Random data(11);
  const auto samples = gaussianPixels(data, kN, {120, 100, 150}, 4.0);
  base::Random rng(12);
  const LearnedColor learned = learnColor(samples, ColorLearnerParams{}, rng);
  EXPECT_TRUE(learned.gaussian_fit);
  EXPECT_GE(learned.fit.p_value, 0.05);
  EXPECT_EQ(learned.fit.bins_per_channel, 3);  // the test ran, at N = 500
  EXPECT_EQ(learned.samples, kN);
  const auto* g = std::get_if<vision::GaussianModel>(&learned.model);
  ASSERT_NE(g, nullptr) << vision::kindName(learned.model);
  EXPECT_EQ(g->count(), kN);
  EXPECT_NEAR(g->mean()[0], 120.0, 1.0);
  EXPECT_NEAR(g->mean()[1], 100.0, 1.0);
  EXPECT_NEAR(g->mean()[2], 150.0, 1.0);
  EXPECT_NEAR(g->sigma()[0], 4.0, 0.5);
  // The model's parameters are those Algorithm 2 fitted.
  EXPECT_NEAR(g->mean()[0], learned.fit.mean[0], 1e-9);
}

TEST(LearnColor, TwoModeSamplesGiveAHistogram) {
  base::Random data(21);
  const auto samples = twoModePixels(data, kN, 4.0);
  base::Random rng(22);
  ColorLearnerParams params;
  params.histogram_bins = {32, 32, 16};
  params.smoothing = vision::HistogramSmoothing::kNone;
  const LearnedColor learned = learnColor(samples, params, rng);
  EXPECT_FALSE(learned.gaussian_fit);
  EXPECT_LT(learned.fit.p_value, 0.05);
  EXPECT_EQ(learned.samples, kN);
  const auto* h = std::get_if<vision::HistogramModel>(&learned.model);
  ASSERT_NE(h, nullptr) << vision::kindName(learned.model);
  EXPECT_EQ(h->total(), kN);
  EXPECT_EQ(h->bins(), (std::array<uint16_t, 3>{32, 32, 16}));
  EXPECT_EQ(h->smoothing(), vision::HistogramSmoothing::kNone);
}

TEST(LearnColor, PThresholdDecides) {
  base::Random data(21);
  const auto samples = twoModePixels(data, kN, 4.0);
  ColorLearnerParams params;
  params.p_threshold = 0.0;  // every p passes: always a Gaussian
  base::Random rng(22);
  const LearnedColor learned = learnColor(samples, params, rng);
  EXPECT_TRUE(learned.gaussian_fit);
  EXPECT_TRUE(std::holds_alternative<vision::GaussianModel>(learned.model));
}

TEST(LearnColor, AllGaussSkipsTheTestAndLearnsAGaussian) {
  base::Random data(21);
  const auto samples = twoModePixels(data, kN, 4.0);  // the hybrid would pick a histogram
  ColorLearnerParams params;
  params.policy = ModelPolicy::kAllGauss;
  base::Random rng(22);
  const uint64_t before = peek(rng);
  const LearnedColor learned = learnColor(samples, params, rng);
  EXPECT_EQ(peek(rng), before) << "the bootstrap drew random numbers";
  EXPECT_EQ(learned.fit.bins_per_channel, 0);  // untouched GoodnessOfFitResult
  EXPECT_EQ(learned.fit.p_value, 1.0);
  EXPECT_TRUE(learned.gaussian_fit);
  EXPECT_EQ(learned.samples, kN);
  const auto* g = std::get_if<vision::GaussianModel>(&learned.model);
  ASSERT_NE(g, nullptr) << vision::kindName(learned.model);
  EXPECT_EQ(g->count(), kN);
}

TEST(LearnColor, AllHistSkipsTheTestAndLearnsAHistogram) {
  base::Random data(11);
  const auto samples = gaussianPixels(data, kN, {120, 100, 150}, 4.0);  // a Gaussian fits
  ColorLearnerParams params;
  params.policy = ModelPolicy::kAllHist;
  base::Random rng(12);
  const uint64_t before = peek(rng);
  const LearnedColor learned = learnColor(samples, params, rng);
  EXPECT_EQ(peek(rng), before) << "the bootstrap drew random numbers";
  EXPECT_EQ(learned.fit.bins_per_channel, 0);
  EXPECT_FALSE(learned.gaussian_fit);
  EXPECT_EQ(learned.samples, kN);
  const auto* h = std::get_if<vision::HistogramModel>(&learned.model);
  ASSERT_NE(h, nullptr) << vision::kindName(learned.model);
  EXPECT_EQ(h->total(), kN);
  EXPECT_EQ(h->bins(), params.histogram_bins) << "the learner's bins, not the vision default";
  EXPECT_EQ(h->smoothing(), vision::HistogramSmoothing::kBinomial);
}

TEST(LearnColor, IsReproducibleForASeed) {
  base::Random data(31);
  const auto samples = gaussianPixels(data, kN, {60, 140, 90}, 3.0);
  base::Random a(5);
  base::Random b(5);
  const LearnedColor x = learnColor(samples, ColorLearnerParams{}, a);
  const LearnedColor y = learnColor(samples, ColorLearnerParams{}, b);
  EXPECT_EQ(x.fit.p_value, y.fit.p_value);
  EXPECT_EQ(x.fit.distance, y.fit.distance);
  EXPECT_EQ(x.model.index(), y.model.index());
}

// The Algorithm 1 machine takes the steps one state at a time (FitTest,
// LearnGaussian or LearnHistogram): taken so, they learn what learnColor does.
TEST(LearnerSteps, OneAtATimeTheyLearnWhatLearnColorLearns) {
  base::Random data(41);
  for (const auto& samples :
       {gaussianPixels(data, kN, {120, 100, 150}, 4.0), twoModePixels(data, kN, 4.0)}) {
    base::Random a(7);
    base::Random b(7);
    const ColorLearnerParams params;
    const LearnedColor whole = learnColor(samples, params, a);
    const GoodnessOfFitResult fit = possibleGaussianFit(samples, params, b);
    EXPECT_EQ(fit.p_value, whole.fit.p_value);
    ASSERT_EQ(gaussianFits(fit, params), whole.gaussian_fit);
    if (whole.gaussian_fit) {
      const vision::GaussianModel g = learnGaussParams(samples);
      const auto& w = std::get<vision::GaussianModel>(whole.model);
      EXPECT_EQ(g.mean(), w.mean());
      EXPECT_EQ(g.count(), w.count());
    } else {
      const vision::HistogramModel h = learnHistVals(samples, params);
      const auto& w = std::get<vision::HistogramModel>(whole.model);
      EXPECT_EQ(h.total(), w.total());
      EXPECT_EQ(h.probability(samples[0]), w.probability(samples[0]));
    }
    EXPECT_EQ(peek(a), peek(b)) << "the same draws";
  }
}

TEST(LearnerSteps, TheBaselinesAnswerByTheirPolicyWhateverTheThreshold) {
  base::Random data(21);
  const auto samples = twoModePixels(data, kN, 4.0);
  base::Random rng(22);
  ColorLearnerParams params;
  params.p_threshold = 0.0;  // the hybrid would now take anything for a Gaussian
  params.policy = ModelPolicy::kAllHist;
  const uint64_t before = peek(rng);
  const GoodnessOfFitResult hist = possibleGaussianFit(samples, params, rng);
  EXPECT_EQ(peek(rng), before) << "no test: no draws";
  EXPECT_EQ(hist.bins_per_channel, 0) << "untouched";
  EXPECT_FALSE(gaussianFits(hist, params));
  EXPECT_EQ(recordedPValue(hist, params), -1.0) << "no test, no p-value on record";
  params.policy = ModelPolicy::kAllGauss;
  params.p_threshold = 1.0;
  GoodnessOfFitResult gauss = possibleGaussianFit(samples, params, rng);
  EXPECT_EQ(gauss.bins_per_channel, 0);
  gauss.p_value = 0.0;  // whatever it says
  EXPECT_TRUE(gaussianFits(gauss, params));
  EXPECT_EQ(recordedPValue(gauss, params), -1.0);
  params.policy = ModelPolicy::kGaussHist;
  params.p_threshold = 0.05;
  const GoodnessOfFitResult tested = possibleGaussianFit(samples, params, rng);
  EXPECT_LT(tested.p_value, 0.05) << "two modes";
  EXPECT_FALSE(gaussianFits(tested, params));
  EXPECT_EQ(recordedPValue(tested, params), tested.p_value);
}

TEST(LearnerSteps, AddHistValsUpdatesTheHistogramItIsGiven) {
  base::Random data(51);
  const auto first = gaussianPixels(data, kN, {120, 100, 150}, 3.0);
  const auto second = gaussianPixels(data, kN, {60, 140, 90}, 3.0);
  vision::HistogramModel h = learnHistVals(first, ColorLearnerParams{});
  ASSERT_EQ(h.probability(second[0]), 0.0);
  addHistVals(h, second);
  EXPECT_EQ(h.total(), 2 * kN);
  EXPECT_GT(h.probability(second[0]), 0.0);
  EXPECT_GT(h.probability(first[0]), 0.0);
}

// A map of the default 7-bit quantiser with two colours, and one known Gaussian
// (mean 100, sigma 2 on every channel) as colour 0; colour 1 is unlearnt.
class SelectCandidatePixels : public ::testing::Test {
 protected:
  SelectCandidatePixels() : map_(vision::Quantizer{}, {"pink", "green"}) {
    known_.push_back(vision::GaussianModel::fromParameters({100, 100, 100}, {4, 4, 4}, 100));
    known_.emplace_back(std::monostate{});
    // The map already labels the cell of (200, 60, 60) as colour 1, whatever made it.
    map_.mutableCells()[map_.quantizer().index(kLabelled)] = 1;
  }

  // The cases are built around a 2-sigma exclusion (the default is 4).
  static ColorLearnerParams twoSigmas() {
    ColorLearnerParams p;
    p.exclusion_sigmas = 2.0;
    return p;
  }
  std::vector<Color3> select(const std::vector<Color3>& region,
                             const ColorLearnerParams& params = twoSigmas()) const {
    return selectCandidatePixels(region, map_, known_, params);
  }

  static constexpr Color3 kLabelled{{200, 60, 60}};
  // Same 7-bit cell as kLabelled (values differ only in the dropped low bit).
  static constexpr Color3 kSameCell{{201, 61, 61}};
  static constexpr Color3 kAtMean{{100, 100, 100}};
  static constexpr Color3 kNear{{103, 100, 100}};      // 1.5 sigma from the mean
  static constexpr Color3 kFarther{{105, 100, 100}};   // 2.5 sigma
  static constexpr Color3 kDiagonal{{102, 102, 102}};  // sqrt(3) = 1.73 sigma
  static constexpr Color3 kElsewhere{{30, 200, 40}};

  vision::ColorMap map_;
  std::vector<vision::ColorModel> known_;
};

TEST_F(SelectCandidatePixels, DropsPixelsTheMapAlreadyLabels) {
  EXPECT_THAT(select({kLabelled, kElsewhere, kSameCell, kElsewhere}),
              ElementsAre(kElsewhere, kElsewhere));
}

TEST_F(SelectCandidatePixels, DropsPixelsNearAKnownGaussiansMean) {
  // Within 2 sigmas (Mahalanobis, not per channel).
  EXPECT_THAT(select({kAtMean, kNear, kFarther, kDiagonal, kElsewhere}),
              ElementsAre(kFarther, kElsewhere));
}

TEST_F(SelectCandidatePixels, ExclusionRadiusIsAParameter) {
  ColorLearnerParams wide;
  wide.exclusion_sigmas = 3.0;
  EXPECT_THAT(select({kAtMean, kNear, kFarther, kElsewhere}, wide), ElementsAre(kElsewhere));
  ColorLearnerParams none;
  none.exclusion_sigmas = 0.0;
  EXPECT_THAT(select({kAtMean, kNear, kFarther, kElsewhere}, none),
              ElementsAre(kAtMean, kNear, kFarther, kElsewhere));
}

TEST_F(SelectCandidatePixels, OnlyGaussiansExclude) {
  // A histogram holding exactly these pixels does not make them known: only a
  // Gaussian has a mean to keep away from.
  vision::HistogramModel h;
  h.add(std::vector<Color3>{kElsewhere, kFarther});
  known_[1] = std::move(h);
  EXPECT_THAT(select({kFarther, kElsewhere}), ElementsAre(kFarther, kElsewhere));
}

TEST_F(SelectCandidatePixels, EveryKnownGaussianExcludes) {
  known_[1] = vision::GaussianModel::fromParameters({30, 200, 40}, {9, 9, 9}, 100);
  constexpr Color3 kOutside{{37, 200, 40}};  // 2.33 sigma from the second mean
  EXPECT_THAT(select({kAtMean, kFarther, kElsewhere, kOutside}), ElementsAre(kFarther, kOutside));
}

TEST_F(SelectCandidatePixels, KeepsEverythingWhenNothingIsKnown) {
  const vision::ColorMap empty(vision::Quantizer{}, {"pink"});
  const std::vector<Color3> region{kLabelled, kAtMean, kNear, kAtMean};
  EXPECT_EQ(selectCandidatePixels(region, empty, {}, ColorLearnerParams{}), region);
}

}  // namespace
}  // namespace autochroma::learning
