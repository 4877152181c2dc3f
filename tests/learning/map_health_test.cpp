// The map-health monitor on synthetic streams: three colours learnt as
// Gaussians into a small colour map, frames of their pixels with camera-like
// noise (sensor noise, exposure jitter from frame to frame, a share of stray
// pixels at the objects' edges), and the light changed, objects occluded and
// frames starved on purpose. Each test states what it measures.
#include "learning/map_health.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <vector>

#include "vision/gaussian_model.hpp"

namespace autochroma::learning {
namespace {

using vision::Color3;

constexpr int kOrange = 0;
constexpr int kGreen = 1;
constexpr int kBlue = 2;

struct Look {
  std::array<double, 3> mean;   // Y, Cb, Cr
  std::array<double, 3> sigma;  // the sensor's noise
};
// Under the light the map was learnt in.
constexpr std::array<Look, 3> kLooks{{
    {{150, 90, 180}, {6, 4, 4}},
    {{120, 110, 90}, {5, 3, 3}},
    {{80, 170, 110}, {4, 4, 3}},
}};

uint8_t pixel(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// The light as a gain on linear RGB: Y scales, and chroma about 128.
struct Light {
  double gain = 1.0;
  Color3 apply(Color3 c) const {
    return {
        {pixel(c[0] * gain), pixel(128 + (c[1] - 128) * gain), pixel(128 + (c[2] - 128) * gain)}};
  }
};

std::vector<Color3> draws(base::Random& rng, const Look& look, size_t n, double exposure = 1.0) {
  std::vector<Color3> out(n);
  for (Color3& c : out) {
    c = {{pixel(rng.normal(look.mean[0] * exposure, look.sigma[0])),
          pixel(rng.normal(look.mean[1], look.sigma[1])),
          pixel(rng.normal(look.mean[2], look.sigma[2]))}};
  }
  return out;
}

// The map the robot learnt: each colour's Gaussian of its reference draws.
vision::ColorMap learntMap(const std::array<std::vector<Color3>, 3>& references) {
  vision::ColorMap map(vision::Quantizer{}, {"orange", "green", "blue"});
  std::vector<vision::ColorModel> models;
  for (const auto& r : references) {
    vision::GaussianModel g;
    g.add(r);
    models.emplace_back(g);
  }
  map.update(models, vision::ColorMapParams{});
  return map;
}

// Frames of one colour as the robot's evidence gives them.
class Stream {
 public:
  explicit Stream(uint64_t seed) : rng_(seed) {}

  // One frame: 60 to 400 pixels, the exposure a little off from frame to
  // frame, and `stray` of them something else (an edge, a highlight).
  std::vector<Color3> frame(int color, const Light& light = {}, double stray = 0.06) {
    const size_t n = 60 + rng_.below(341);
    const double exposure = 1.0 + 0.02 * rng_.normal();
    std::vector<Color3> px = draws(rng_, kLooks[static_cast<size_t>(color)], n, exposure);
    for (Color3& c : px) {
      if (rng_.uniform() < stray) {
        c = {{static_cast<uint8_t>(rng_.below(256)), static_cast<uint8_t>(rng_.below(256)),
              static_cast<uint8_t>(rng_.below(256))}};
      }
      c = light.apply(c);
    }
    return px;
  }
  base::Random& rng() { return rng_; }

 private:
  base::Random rng_;
};

class MapHealth : public ::testing::Test {
 protected:
  MapHealth() : map_(makeMap()), monitor_(3, MapHealthParams{}, 42) {
    for (int c = 0; c < 3; ++c)
      monitor_.reset(c, references_[static_cast<size_t>(c)]);
  }

  vision::ColorMap makeMap() {
    base::Random rng(7);
    for (size_t c = 0; c < 3; ++c)
      references_[c] = draws(rng, kLooks[c], 2000);
    return learntMap(references_);
  }

  // `frames` frames of `color` at 30 fps from `t_us`; counts the frames it
  // was seen Failed and Suspect after.
  struct Seen {
    int failed = 0;
    int suspect = 0;
    int64_t t_us = 0;
  };
  Seen run(Stream& s, int color, int frames, int64_t t_us, const Light& light = {},
           double stray = 0.06) {
    Seen seen;
    for (int k = 0; k < frames; ++k, t_us += 33'333) {
      monitor_.observe(color, s.frame(color, light, stray), map_, t_us);
      const ColorHealthState state = monitor_.health(color).state;
      seen.failed += state == ColorHealthState::kFailed ? 1 : 0;
      seen.suspect += state == ColorHealthState::kSuspect ? 1 : 0;
    }
    seen.t_us = t_us;
    return seen;
  }

  std::array<std::vector<Color3>, 3> references_;
  vision::ColorMap map_;
  MapHealthMonitor monitor_;
};

TEST_F(MapHealth, TheMapLabelsItsColoursAndNotTheirDarkerSelves) {
  // What the scenarios below rest on: a 40 % darker orange is no orange to
  // the map, a 7 % darker one still is.
  Stream s(1);
  auto share = [&](const Light& light) {
    size_t hit = 0, all = 0;
    for (int k = 0; k < 50; ++k) {
      for (const Color3& c : s.frame(kOrange, light)) {
        hit += map_.lookup(c) == kOrange ? 1 : 0;
        ++all;
      }
    }
    return static_cast<double>(hit) / static_cast<double>(all);
  };
  const double normal = share({});
  const double slightly = share({0.93});
  const double dark = share({0.6});
  std::printf("share of orange labelled: %.3f normal, %.3f at 93 %%, %.3f at 60 %%\n", normal,
              slightly, dark);
  EXPECT_GT(normal, 0.9);
  EXPECT_GT(slightly, normal - 0.1);
  EXPECT_LT(dark, 0.05);
}

TEST_F(MapHealth, ConstantLightRaisesNothingOverTenThousandFrames) {
  Stream s(2);
  const Seen seen = run(s, kOrange, 10'000, 0);
  const ColorHealth& h = monitor_.health(kOrange);
  std::printf("10000 frames: %lld windows, baseline share %.3f, last %.3f, %d frames Suspect\n",
              static_cast<long long>(h.windows), h.baseline_share, h.share, seen.suspect);
  EXPECT_EQ(seen.failed, 0);
  EXPECT_GT(h.windows, 1000);
  // Suspect is what a moved distribution gives. These windows hold strays
  // and exposure jitter the reference has not, and now and then two windows
  // in a row are told apart from it (measured: 90 frames of 10,000).
  EXPECT_LT(seen.suspect, 10'000 * 3 / 100);
  EXPECT_EQ(h.state, ColorHealthState::kHealthy);
}

TEST_F(MapHealth, ADropInShareFailsWithinThreeWindowsAndSaysWhen) {
  Stream s(3);
  Seen seen = run(s, kOrange, 300, 0);
  ASSERT_EQ(seen.failed, 0);
  const int64_t windows_before = monitor_.health(kOrange).windows;
  const int64_t changed_us = seen.t_us;
  int64_t t = changed_us;
  int frames = 0;
  while (monitor_.health(kOrange).state != ColorHealthState::kFailed && frames < 600) {
    monitor_.observe(kOrange, s.frame(kOrange, {0.6}), map_, t);
    t += 33'333;
    ++frames;
  }
  const ColorHealth& h = monitor_.health(kOrange);
  std::printf("40 %% darker: Failed after %d frames, %lld windows, share %.3f (baseline %.3f)\n",
              frames, static_cast<long long>(h.windows - windows_before), h.share,
              h.baseline_share);
  ASSERT_EQ(h.state, ColorHealthState::kFailed);
  // Three bad windows, and perhaps the one open at the change.
  EXPECT_GE(h.windows - windows_before, MapHealthParams{}.bad_windows_to_fail);
  EXPECT_LE(h.windows - windows_before, MapHealthParams{}.bad_windows_to_fail + 1);
  EXPECT_GT(h.failed_since_us, changed_us);
  EXPECT_EQ(h.failed_since_us, t - 33'333) << "the frame that closed the third bad window";
  EXPECT_EQ(monitor_.failedColors(), std::vector<int>{kOrange});
  EXPECT_LT(h.luminance_ratio, 0.7);
}

TEST_F(MapHealth, ASmallShiftThatStillClassifiesIsSuspectNeverFailed) {
  Stream s(4);
  run(s, kOrange, 120, 0);
  const Seen seen = run(s, kOrange, 3000, 4'000'000, {0.93});
  const ColorHealth& h = monitor_.health(kOrange);
  std::printf("7 %% darker, 3000 frames: %d frames Suspect, share %.3f (baseline %.3f), p %.3f\n",
              seen.suspect, h.share, h.baseline_share, h.p_value);
  EXPECT_EQ(seen.failed, 0);
  EXPECT_GT(seen.suspect, 2000) << "the divergence sees the move the share does not";
  EXPECT_EQ(h.state, ColorHealthState::kSuspect);
}

TEST_F(MapHealth, OneOddFrameRaisesNothing) {
  Stream s(5);
  run(s, kGreen, 120, 0);
  int64_t t = 4'000'000;
  for (int k = 0; k < 2000; ++k, t += 33'333) {
    // Every 40th frame all wrong: the blue's pixels where green should be.
    const auto px = k % 40 == 0 ? s.frame(kBlue) : s.frame(kGreen);
    monitor_.observe(kGreen, px, map_, t);
    ASSERT_NE(monitor_.health(kGreen).state, ColorHealthState::kFailed) << "frame " << k;
    ASSERT_EQ(monitor_.health(kGreen).bad_windows, 0) << "frame " << k;
  }
}

TEST_F(MapHealth, AnOccluderInAThirdOfTheFramesRaisesNothing) {
  Stream s(6);
  run(s, kGreen, 120, 0);
  int64_t t = 4'000'000;
  int bad_windows = 0;
  int64_t last_windows = monitor_.health(kGreen).windows;
  for (int k = 0; k < 6000; ++k, t += 33'333) {
    std::vector<Color3> px = s.frame(kGreen);
    if (s.rng().uniform() < 1.0 / 3.0) {
      // A robot walks in front: half the pixels are its red.
      const std::vector<Color3> robot = draws(s.rng(), kLooks[kOrange], px.size() / 2);
      std::copy(robot.begin(), robot.end(), px.begin());
    }
    monitor_.observe(kGreen, px, map_, t);
    const ColorHealth& h = monitor_.health(kGreen);
    ASSERT_NE(h.state, ColorHealthState::kFailed) << "frame " << k;
    if (h.windows != last_windows && h.bad_windows > 0) ++bad_windows;
    last_windows = h.windows;
  }
  std::printf("occluded a third of 6000 frames: %d bad windows of %lld\n", bad_windows,
              static_cast<long long>(monitor_.health(kGreen).windows));
}

TEST_F(MapHealth, FramesWithTooFewPixelsAddNothing) {
  Stream s(7);
  base::Random rng(8);
  for (int k = 0; k < 1000; ++k) {
    // All wrong, but each under min_frame_pixels.
    const auto px = draws(rng, kLooks[kBlue], MapHealthParams{}.min_frame_pixels - 1);
    monitor_.observe(kGreen, px, map_, k * 33'333);
  }
  EXPECT_EQ(monitor_.health(kGreen).windows, 0);
  EXPECT_EQ(monitor_.health(kGreen).state, ColorHealthState::kUnknown);
  // And a window needs window_frames frames: five big ones close none.
  for (int k = 0; k < MapHealthParams{}.window_frames - 1; ++k)
    monitor_.observe(kGreen, s.frame(kGreen), map_, 0);
  EXPECT_EQ(monitor_.health(kGreen).windows, 0);
  monitor_.observe(kGreen, s.frame(kGreen), map_, 0);
  EXPECT_EQ(monitor_.health(kGreen).windows, 1);
}

TEST_F(MapHealth, RecoversAfterGoodWindows) {
  Stream s(9);
  run(s, kBlue, 120, 0);
  run(s, kBlue, 60, 4'000'000, {0.6});
  ASSERT_EQ(monitor_.health(kBlue).state, ColorHealthState::kFailed);
  // The lamp comes back on: three good windows.
  const int64_t windows = monitor_.health(kBlue).windows;
  int frames = 0;
  for (int64_t t = 8'000'000; monitor_.health(kBlue).state == ColorHealthState::kFailed; ++frames) {
    ASSERT_LT(frames, 200);
    monitor_.observe(kBlue, s.frame(kBlue), map_, t += 33'333);
  }
  EXPECT_GE(monitor_.health(kBlue).windows - windows, MapHealthParams{}.good_windows_to_recover);
  EXPECT_LE(monitor_.health(kBlue).windows - windows,
            MapHealthParams{}.good_windows_to_recover + 1);
  EXPECT_EQ(monitor_.health(kBlue).failed_since_us, -1);
  EXPECT_TRUE(monitor_.failedColors().empty());
}

TEST_F(MapHealth, ResetAfterRelearningMeasuresTheBaselineAfresh) {
  Stream s(10);
  const Light dim{0.6};
  run(s, kOrange, 120, 0);
  run(s, kOrange, 60, 4'000'000, dim);
  ASSERT_EQ(monitor_.health(kOrange).state, ColorHealthState::kFailed);
  // Relearnt under the dim light: a new map and reference.
  base::Random rng(11);
  std::array<std::vector<Color3>, 3> relearnt = references_;
  for (Color3& c : relearnt[kOrange])
    c = dim.apply(c);
  const vision::ColorMap dim_map = learntMap(relearnt);
  monitor_.reset(kOrange, relearnt[kOrange]);
  const ColorHealth& h = monitor_.health(kOrange);
  EXPECT_EQ(h.state, ColorHealthState::kUnknown);
  EXPECT_EQ(h.windows, 0);
  EXPECT_EQ(h.failed_since_us, -1);
  EXPECT_TRUE(std::isnan(h.baseline_share));
  int64_t t = 8'000'000;
  for (int k = 0; k < 300; ++k, t += 33'333) {
    monitor_.observe(kOrange, s.frame(kOrange, dim), dim_map, t);
    ASSERT_NE(h.state, ColorHealthState::kFailed);
  }
  EXPECT_EQ(h.state, ColorHealthState::kHealthy);
  EXPECT_GT(h.baseline_share, 0.85);
  EXPECT_NEAR(h.luminance_ratio, 1.0, 0.05) << "against the new reference";
}

TEST_F(MapHealth, SeveralColoursFailingTogetherIsAGlobalChange) {
  Stream s(12);
  int64_t t = 0;
  for (int k = 0; k < 120; ++k, t += 33'333) {
    for (int c = 0; c < 3; ++c)
      monitor_.observe(c, s.frame(c), map_, t);
  }
  EXPECT_FALSE(monitor_.globalChange());
  // The room goes dark: everything darker, orange and green lost.
  for (int k = 0; k < 60; ++k, t += 33'333) {
    for (int c = 0; c < 3; ++c)
      monitor_.observe(c, s.frame(c, {0.6}), map_, t);
  }
  EXPECT_GE(monitor_.failedColors().size(), 2U);
  EXPECT_TRUE(monitor_.globalChange());
  EXPECT_TRUE(monitor_.report(t).global_change);
  EXPECT_EQ(monitor_.report(t).time_us, t);
}

TEST_F(MapHealth, OneFailureIsGlobalOnlyWhenEveryColoursLuminanceMovedWithIt) {
  Stream s(13);
  int64_t t = 0;
  for (int k = 0; k < 120; ++k, t += 33'333) {
    for (int c = 0; c < 3; ++c)
      monitor_.observe(c, s.frame(c), map_, t);
  }
  // Orange alone breaks (its lamp): local.
  for (int k = 0; k < 60; ++k, t += 33'333) {
    monitor_.observe(kOrange, s.frame(kOrange, {0.6}), map_, t);
    for (int c : {kGreen, kBlue})
      monitor_.observe(c, s.frame(c), map_, t);
  }
  ASSERT_EQ(monitor_.failedColors(), std::vector<int>{kOrange});
  EXPECT_FALSE(monitor_.globalChange());
  // Now green and blue darken by 30 %, still classified by their wide
  // gates or not: every colour darker while one fails is global.
  for (int k = 0; k < 30; ++k, t += 33'333) {
    monitor_.observe(kOrange, s.frame(kOrange, {0.6}), map_, t);
    for (int c : {kGreen, kBlue})
      monitor_.observe(c, s.frame(c, {0.7}), map_, t);
  }
  for (int c = 0; c < 3; ++c)
    EXPECT_LT(monitor_.health(c).luminance_ratio, 0.75) << c;
  EXPECT_TRUE(monitor_.globalChange());
}

TEST_F(MapHealth, ForgetStopsCounting) {
  Stream s(14);
  run(s, kGreen, 120, 0);
  run(s, kGreen, 60, 4'000'000, {0.6});
  ASSERT_EQ(monitor_.failedColors(), std::vector<int>{kGreen});
  monitor_.forget(kGreen);
  EXPECT_TRUE(monitor_.failedColors().empty());
  run(s, kGreen, 300, 8'000'000, {0.6});
  EXPECT_EQ(monitor_.health(kGreen).state, ColorHealthState::kUnknown);
  EXPECT_EQ(monitor_.health(kGreen).windows, 0);
  // Until it is learnt again.
  monitor_.reset(kGreen, references_[kGreen]);
  run(s, kGreen, 60, 20'000'000);
  EXPECT_GT(monitor_.health(kGreen).windows, 0);
}

TEST_F(MapHealth, TheSameSeedAndFramesGiveTheSameReports) {
  auto play = [&](uint64_t seed) {
    MapHealthMonitor m(3, MapHealthParams{}, seed);
    for (int c = 0; c < 3; ++c)
      m.reset(c, references_[static_cast<size_t>(c)]);
    Stream s(15);
    std::vector<double> figures;
    for (int k = 0; k < 300; ++k) {
      const int c = k % 3;
      m.observe(c, s.frame(c, {k > 200 ? 0.9 : 1.0}), map_, k * 33'333);
      figures.push_back(m.health(c).p_value);
      figures.push_back(m.health(c).divergence);
      figures.push_back(m.health(c).share);
    }
    return figures;
  };
  const auto a = play(1);
  const auto b = play(1);
  ASSERT_EQ(a.size(), b.size());
  for (size_t k = 0; k < a.size(); ++k) {
    if (std::isnan(a[k])) {
      EXPECT_TRUE(std::isnan(b[k])) << k;
    } else {
      EXPECT_EQ(a[k], b[k]) << k;
    }
  }
  const auto c = play(2);
  EXPECT_NE(a, c) << "the bootstrap's draws come from the seed";
}

TEST_F(MapHealth, BadCallsAreIgnoredAndFiguresStayFinite) {
  Stream s(16);
  // Out-of-range colours: ignored, and health() of one is Unknown.
  monitor_.observe(-1, s.frame(kGreen), map_, 0);
  monitor_.observe(3, s.frame(kGreen), map_, 0);
  monitor_.observe(1000, s.frame(kGreen), map_, 0);
  monitor_.reset(-1, references_[0]);
  monitor_.reset(7, references_[0]);
  monitor_.forget(-3);
  EXPECT_EQ(monitor_.health(99).state, ColorHealthState::kUnknown);
  EXPECT_EQ(monitor_.health(-1).windows, 0);
  EXPECT_EQ(monitor_.report(0).colors.size(), 3U);
  // Empty frames add nothing.
  for (int k = 0; k < 100; ++k)
    monitor_.observe(kGreen, {}, map_, 0);
  EXPECT_EQ(monitor_.health(kGreen).windows, 0);
  // A colour learnt from nothing (no reference): shares still count, the
  // divergence is 0 and p 1; a black colour's ratio stays finite.
  MapHealthMonitor bare(2, MapHealthParams{}, 1);
  bare.reset(0, {});
  const std::vector<Color3> black(100, Color3{{0, 128, 128}});
  bare.reset(1, black);
  for (int k = 0; k < 60; ++k) {
    bare.observe(0, s.frame(kOrange), map_, k);
    bare.observe(1, black, map_, k);
  }
  for (int c = 0; c < 2; ++c) {
    const ColorHealth& h = bare.health(c);
    EXPECT_GT(h.windows, 0) << c;
    for (double v : {h.share, h.baseline_share, h.divergence, h.p_value, h.luminance_ratio})
      EXPECT_TRUE(std::isfinite(v)) << c;
  }
  EXPECT_EQ(bare.health(0).p_value, 1.0);
  EXPECT_EQ(bare.health(1).share, 0.0) << "the map has no black";
  // And after a long mixed stream every figure of every colour is finite.
  run(s, kOrange, 200, 0, {0.8});
  for (const ColorHealth& h : monitor_.report(0).colors) {
    if (h.windows == 0) continue;
    for (double v : {h.share, h.baseline_share, h.divergence, h.p_value, h.luminance_ratio})
      EXPECT_TRUE(std::isfinite(v));
  }
}

TEST(MapHealthNames, EveryStateHasOne) {
  EXPECT_STREQ(healthStateName(ColorHealthState::kUnknown), "unknown");
  EXPECT_STREQ(healthStateName(ColorHealthState::kHealthy), "healthy");
  EXPECT_STREQ(healthStateName(ColorHealthState::kSuspect), "suspect");
  EXPECT_STREQ(healthStateName(ColorHealthState::kFailed), "failed");
}

}  // namespace
}  // namespace autochroma::learning
