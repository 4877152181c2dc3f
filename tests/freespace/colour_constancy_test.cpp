// Gray-world and white-patch colour constancy (colour_constancy.hpp) on
// synthetic views whose colours and cast are known: a cast is removed to
// within rounding, black and tiny views are refused or passed through,
// saturated and masked-out pixels do not move the gains; and the trainer
// with a constancy, trained under one light, still finds the floor under
// another, and keeps the constancy in its model message.
#include "freespace/colour_constancy.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "base/random.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/trainer.hpp"
#include "support/two_region_views.hpp"

namespace autochroma::freespace {
namespace {

using testing::putRgb;
using testing::twoRegionView;

// A warmer light against the camera's white: incandescent for fluorescent.
constexpr std::array<double, 3> kCast{1.2, 0.97, 0.7};

std::array<double, 3> rgbAt(const cv::Mat& view, int row, int col) {
  const Rgb p = ycbcrPixelToRgb(view.ptr<uint8_t>(row) + 3 * col);
  return {static_cast<double>(p.r), static_cast<double>(p.g), static_cast<double>(p.b)};
}

// A floor-like scene: a grey-brown carpet in many shades with warm-grey
// walls in a quarter of it, as a bird-eye view of the maze holds.
cv::Mat sceneView(uint64_t seed, int size = 64) {
  base::Random random(seed);
  cv::Mat view(size, size, CV_8UC3);
  for (int row = 0; row < size; ++row) {
    for (int col = 0; col < size; ++col) {
      const bool wall = col >= size * 3 / 4;
      const double shade = 0.5 + 0.8 * random.uniform();
      const std::array<double, 3> albedo =
          wall ? std::array<double, 3>{150, 147, 140} : std::array<double, 3>{132, 118, 100};
      putRgb(view.ptr<uint8_t>(row) + 3 * col, static_cast<int>(albedo[0] * shade),
             static_cast<int>(albedo[1] * shade), static_cast<int>(albedo[2] * shade));
    }
  }
  return view;
}

// `view` under a light whose colour scales r, g, b by `cast` (clamped).
cv::Mat underCast(const cv::Mat& view, const std::array<double, 3>& cast) {
  cv::Mat out(view.size(), CV_8UC3);
  for (int row = 0; row < view.rows; ++row) {
    for (int col = 0; col < view.cols; ++col) {
      const auto c = rgbAt(view, row, col);
      putRgb(out.ptr<uint8_t>(row) + 3 * col,
             static_cast<int>(std::min(255.0, std::round(c[0] * cast[0]))),
             static_cast<int>(std::min(255.0, std::round(c[1] * cast[1]))),
             static_cast<int>(std::min(255.0, std::round(c[2] * cast[2]))));
    }
  }
  return out;
}

std::array<double, 3> meanRgb(const cv::Mat& view) {
  std::array<double, 3> sum{};
  for (int row = 0; row < view.rows; ++row)
    for (int col = 0; col < view.cols; ++col)
      for (size_t c = 0; c < 3; ++c)
        sum[c] += rgbAt(view, row, col)[c];
  for (double& s : sum)
    s /= static_cast<double>(view.total());
  return sum;
}

double meanAbsDifference(const cv::Mat& a, const cv::Mat& b) {
  double sum = 0;
  for (int row = 0; row < a.rows; ++row)
    for (int col = 0; col < a.cols; ++col)
      for (size_t c = 0; c < 3; ++c)
        sum += std::abs(rgbAt(a, row, col)[c] - rgbAt(b, row, col)[c]);
  return sum / (3.0 * static_cast<double>(a.total()));
}

class ConstancyMethod : public ::testing::TestWithParam<ColourConstancy> {};

TEST_P(ConstancyMethod, RemovesACastToWithinRoundingAndFindsItsGains) {
  const cv::Mat own = sceneView(1);
  const cv::Mat cast = underCast(own, kCast);
  cv::Mat a;
  cv::Mat b;
  const cv::Mat& own_corrected = correctedView(GetParam(), own, cv::Mat(), a);
  const cv::Mat& cast_corrected = correctedView(GetParam(), cast, cv::Mat(), b);
  ASSERT_EQ(&cast_corrected, &b);
  // Before: the cast moved every pixel by 10 or more levels on average.
  EXPECT_GT(meanAbsDifference(own, cast), 10.0);
  // After: the same colours, the three channels in the same ratio to the
  // view's own, up to the level (the luma of the reference) and rounding.
  const std::array<double, 3> m_own = meanRgb(own_corrected);
  const std::array<double, 3> m_cast = meanRgb(cast_corrected);
  const double level = m_cast[1] / m_own[1];
  EXPECT_NEAR(level, 1.0, 0.02);
  EXPECT_NEAR(m_cast[0] / m_own[0], level, 0.01);
  EXPECT_NEAR(m_cast[2] / m_own[2], level, 0.01);
  EXPECT_LT(meanAbsDifference(own_corrected, cast_corrected), 2.5);
  // The gains undo the cast, relative to the view's own light.
  const ChannelGains g_own = estimateGains(GetParam(), own, cv::Mat()).value();
  const ChannelGains g_cast = estimateGains(GetParam(), cast, cv::Mat()).value();
  for (size_t c = 0; c < 3; ++c)
    EXPECT_NEAR(g_cast.rgb[c] * kCast[c] / g_own.rgb[c], g_cast.rgb[1] * kCast[1] / g_own.rgb[1],
                0.03)
        << "channel " << c;
}

TEST(GrayWorld, MakesTheViewsMeanGreyAtItsOwnLevel) {
  const cv::Mat cast = underCast(sceneView(2), kCast);
  cv::Mat storage;
  const std::array<double, 3> before = meanRgb(cast);
  const std::array<double, 3> after =
      meanRgb(correctedView(ColourConstancy::kGrayWorld, cast, cv::Mat(), storage));
  const double level = 0.299 * before[0] + 0.587 * before[1] + 0.114 * before[2];
  for (double m : after)
    EXPECT_NEAR(m, level, 1.0);
  EXPECT_GT(before[0] - before[2], 30.0);  // it was far from grey
}

TEST(WhitePatch, UsesAHighPercentileNotTheSingleBrightestPixel) {
  // A grey view with one pure-red pixel at 240: the maximum of r would make
  // it the white, the 99th percentile ignores it.
  cv::Mat view(40, 40, CV_8UC3);
  for (int row = 0; row < 40; ++row)
    for (int col = 0; col < 40; ++col)
      putRgb(view.ptr<uint8_t>(row) + 3 * col, 100 + (row + col) % 20, 100 + (row + col) % 20,
             100 + (row + col) % 20);
  putRgb(view.ptr<uint8_t>(0), 240, 0, 0);
  const ChannelGains g = estimateGains(ColourConstancy::kWhitePatch, view, cv::Mat()).value();
  for (double v : g.rgb)
    EXPECT_NEAR(v, 1.0, 0.02);
}

TEST_P(ConstancyMethod, SaturatedPixelsDoNotMoveTheGains) {
  const cv::Mat own = underCast(sceneView(3), kCast);
  const ChannelGains clean = estimateGains(GetParam(), own, cv::Mat()).value();
  // A third of the view blown out to a clipped yellow-white (255, 255, 180),
  // as a highlight is: its ratios are the sensor's clipping, not the light's.
  cv::Mat blown = own.clone();
  for (int row = 0; row < blown.rows / 3; ++row)
    for (int col = 0; col < blown.cols; ++col)
      putRgb(blown.ptr<uint8_t>(row) + 3 * col, 255, 255, 180);
  const ChannelGains with = estimateGains(GetParam(), blown, cv::Mat()).value();
  for (size_t c = 0; c < 3; ++c)
    EXPECT_NEAR(with.rgb[c], clean.rgb[c], 0.04) << "channel " << c;
}

TEST_P(ConstancyMethod, PixelsOutsideTheMaskDoNotMoveTheGains) {
  const cv::Mat own = sceneView(4);
  cv::Mat mask(own.size(), CV_8UC1, cv::Scalar(1));
  cv::Mat painted = own.clone();
  for (int row = 0; row < 20; ++row) {
    for (int col = 0; col < own.cols; ++col) {
      putRgb(painted.ptr<uint8_t>(row) + 3 * col, 200, 20, 20);  // the robot's red top
      mask.at<uint8_t>(row, col) = 0;
    }
  }
  const ChannelGains a = estimateGains(GetParam(), own, mask).value();
  const ChannelGains b = estimateGains(GetParam(), painted, mask).value();
  EXPECT_EQ(a.rgb, b.rgb);
}

TEST_P(ConstancyMethod, ABlackOrTinyViewIsRefusedAndPassesThroughUncorrected) {
  const cv::Mat black(50, 50, CV_8UC3, cv::Scalar(0, 128, 128));
  auto none = estimateGains(GetParam(), black, cv::Mat());
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().find("0 of 625 pixels are usable"), std::string::npos) << none.error();
  cv::Mat storage;
  EXPECT_EQ(&correctedView(GetParam(), black, cv::Mat(), storage), &black);
  const cv::Mat tiny = sceneView(5, 8);
  auto few = estimateGains(GetParam(), tiny, cv::Mat());
  ASSERT_FALSE(few.ok());
  EXPECT_NE(few.error().find("16 of 16"), std::string::npos) << few.error();  // sampled
  EXPECT_EQ(&correctedView(GetParam(), tiny, cv::Mat(), storage), &tiny);
}

INSTANTIATE_TEST_SUITE_P(GrayWorldAndWhitePatch, ConstancyMethod,
                         ::testing::Values(ColourConstancy::kGrayWorld,
                                           ColourConstancy::kWhitePatch),
                         [](const auto& p) { return std::string(name(p.param)); });

TEST(Constancy, BadViewsAndMasksAreErrorsNamingThem) {
  const cv::Mat grey(8, 8, CV_8UC1, cv::Scalar(100));
  auto e = estimateGains(ColourConstancy::kGrayWorld, grey, cv::Mat());
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().find("view"), std::string::npos);
  auto m = estimateGains(ColourConstancy::kGrayWorld, sceneView(6), cv::Mat::ones(3, 3, CV_8UC1));
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().find("mask"), std::string::npos);
}

TEST(Constancy, NoneAndIdentityGainsLeaveTheViewAlone) {
  const cv::Mat view = sceneView(7);
  cv::Mat storage;
  EXPECT_EQ(&correctedView(ColourConstancy::kNone, view, cv::Mat(), storage), &view);
  cv::Mat copy;
  applyGains(view, ChannelGains{}, copy);
  EXPECT_EQ(cv::norm(copy, view, cv::NORM_INF), 0.0);
}

TEST(Constancy, AppliedGainsScaleEachChannelAsRgbReadsIt) {
  // Every pixel's r, g, b times the gains, clamped where the classifiers
  // clamp (reading RGB), within the YCbCr bytes' rounding: a level of the
  // input's, times the gain, and one of the output's.
  const cv::Mat view = sceneView(8);
  const ChannelGains g{{0.8, 1.05, 1.6}};
  cv::Mat out;
  applyGains(view, g, out);
  double worst = 0;
  for (int row = 0; row < view.rows; ++row) {
    for (int col = 0; col < view.cols; ++col) {
      const auto before = rgbAt(view, row, col);
      const auto after = rgbAt(out, row, col);
      for (size_t c = 0; c < 3; ++c)
        worst = std::max(worst, std::abs(after[c] - std::min(255.0, before[c] * g.rgb[c])));
    }
  }
  EXPECT_LE(worst, 2.7);
}

TEST(Constancy, GainsAreBounded) {
  // A view of one saturated-free pure green: gray world would scale r and b
  // without end.
  cv::Mat green(30, 30, CV_8UC3);
  for (int row = 0; row < 30; ++row)
    for (int col = 0; col < 30; ++col)
      putRgb(green.ptr<uint8_t>(row) + 3 * col, 2, 160, 3);
  const ChannelGains g = estimateGains(ColourConstancy::kGrayWorld, green, cv::Mat()).value();
  EXPECT_DOUBLE_EQ(g.rgb[0], 4.0);
  EXPECT_DOUBLE_EQ(g.rgb[2], 4.0);
  EXPECT_GE(g.rgb[1], 0.25);
}

TEST(SpaceChoice, ParsesAndPrintsTheCommandLinesSpellings) {
  for (const char* text :
       {"rgb", "nrgb", "hs", "grayworld", "whitepatch", "grayworld-nrgb", "whitepatch-hs"}) {
    auto choice = parseSpaceChoice(text);
    ASSERT_TRUE(choice.ok()) << text << ": " << choice.error();
    EXPECT_EQ(spaceChoiceName(choice.value()), text);
  }
  EXPECT_EQ(parseSpaceChoice("grayworld").value().space, FeatureSpace::kRgb);
  EXPECT_EQ(parseSpaceChoice("whitepatch-nrgb").value().constancy, ColourConstancy::kWhitePatch);
  for (const char* bad : {"", "none", "none-rgb", "rgb-nrgb", "grayworld-", "greyworld", "hsv"}) {
    auto choice = parseSpaceChoice(bad);
    ASSERT_FALSE(choice.ok()) << bad;
    EXPECT_NE(choice.error().find("space"), std::string::npos) << choice.error();
  }
  EXPECT_FALSE(parseColourConstancy("gray").ok());
}

// Views with the floor left of a column and a brick wall right of it, in
// which the robot trained under the lamps' own white light, and the same
// under the warmer light.
std::vector<LabelledView> splitViews(int count, uint64_t seed, bool warm) {
  std::vector<LabelledView> out;
  for (int i = 0; i < count; ++i) {
    LabelledView v = twoRegionView(10 + (i * 5) % 13, seed * 100 + static_cast<uint64_t>(i));
    if (warm) v.view = underCast(v.view, kCast);
    out.push_back(v);
  }
  return out;
}

// Histograms, whose lookup table compiles faster than a mixture's, and a
// fixed Θ (cross-validating it costs seconds): a 12-bin cell of the floor's
// jittered colour holds well over 0.1 % of its pixels, the wall's none.
TrainerSettings histogramSettings(FeatureSpace space, ColourConstancy constancy) {
  TrainerSettings s;
  s.kind = ClassifierKind::kHistogram;
  s.space = space;
  s.bins = 12;
  s.theta = 0.001;
  s.max_samples = 3000;
  s.constancy = constancy;
  return s;
}

TEST(TrainerWithConstancy, FindsTheFloorUnderAWarmerLightWhereNormalisedRgbCannot) {
  const std::vector<LabelledView> train = splitViews(4, 1, false);
  const std::vector<LabelledView> held_out = splitViews(2, 2, false);
  const std::vector<LabelledView> warm = splitViews(4, 3, true);
  const cv::Mat valid = testing::allValid();
  FreeSpaceClassifier plain;
  ASSERT_TRUE(plain.train(train, held_out, valid,
                          histogramSettings(FeatureSpace::kNormalizedRgb, ColourConstancy::kNone)));
  FreeSpaceClassifier corrected;
  ASSERT_TRUE(corrected.train(train, held_out, valid,
                              histogramSettings(FeatureSpace::kRgb, ColourConstancy::kGrayWorld)));
  EXPECT_EQ(corrected.settings().constancy, ColourConstancy::kGrayWorld);
  const double f_plain = plain.score(warm, valid).laser.f();
  const double f_corrected = corrected.score(warm, valid).laser.f();
  EXPECT_LT(f_plain, 0.5);
  EXPECT_GE(f_corrected, 0.95);
  // Under the light it was trained in, the correction costs nothing.
  EXPECT_GE(corrected.score(splitViews(4, 4, false), valid).laser.f(), 0.97);
  // The training views themselves were not changed.
  EXPECT_EQ(cv::norm(train[0].view, splitViews(1, 1, false)[0].view, cv::NORM_INF), 0.0);
}

TEST(TrainerWithConstancy, TheModelMessageKeepsTheConstancyAndRefusesAnUnknownOne) {
  const cv::Mat valid = testing::allValid();
  FreeSpaceClassifier trained;
  ASSERT_TRUE(trained.train(splitViews(3, 5, false), splitViews(1, 6, false), valid,
                            histogramSettings(FeatureSpace::kRgb, ColourConstancy::kWhitePatch)));
  models::FreeSpaceModel message = trained.toMessage();
  EXPECT_EQ(message.constancy(), models::FreeSpaceModel::WHITE_PATCH);
  auto loaded = FreeSpaceClassifier::fromMessage(message);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  EXPECT_EQ(loaded.value().settings().constancy, ColourConstancy::kWhitePatch);
  // The camera-only robot corrects its views as the trainer did.
  const std::vector<LabelledView> warm = splitViews(2, 7, true);
  cv::Mat a;
  cv::Mat b;
  trained.classify(warm[0].view, valid, a);
  loaded.value().classify(warm[0].view, valid, b);
  EXPECT_EQ(cv::countNonZero(a != b), 0);
  // A model without the field (an older file) corrects nothing.
  message.clear_constancy();
  EXPECT_EQ(FreeSpaceClassifier::fromMessage(message).value().settings().constancy,
            ColourConstancy::kNone);
  message.set_constancy(static_cast<models::FreeSpaceModel::Constancy>(7));
  auto bad = FreeSpaceClassifier::fromMessage(message);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error(), "constancy: unknown colour constancy 7");
}

}  // namespace
}  // namespace autochroma::freespace
