// The map-health monitor on the lab's renders, its evidence from
// expectedPixels() and the lab's ground-truth map (app/sim/evaluation.hpp):
// the shares a right map scores on real pixels, steady light raising nothing
// over a walk seen many times, a room 40 % darker failing the carpet within
// 5 s, and one 7 % darker failing nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "app/sim/evaluation.hpp"
#include "learning/map_health.hpp"
#include "rendered_world.hpp"

namespace autochroma::perception {
namespace {

// The light as a gain on the frame: Y scales, and chroma about 128.
hal::Frame dimmed(const hal::Frame& f, double gain) {
  hal::Frame out = f;
  for (size_t k = 0; k < out.pixels.size(); ++k) {
    const double v = out.pixels[k];
    const double scaled = k % 3 == 0 ? v * gain : 128 + (v - 128) * gain;
    out.pixels[k] = static_cast<uint8_t>(std::clamp(std::lround(scaled), 0L, 255L));
  }
  return out;
}

class MapHealthOnRenders : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    lab_ = new testing::RenderedWorld("lab.textproto");
    map_ = app::groundTruthMap(lab_->world(), lab_->renderer(), 7).release();
    // A walk round the lab, turning as it goes: 24 frames.
    for (int k = 0; k < 24; ++k) {
      const double a = k * 2 * std::numbers::pi / 24;
      poses_.push_back({1.6 * std::cos(a), 0.9 * std::sin(a), a + 1.9});
      lab_->render(poses_.back());
      frames_.push_back(lab_->frame());
    }
  }
  static void TearDownTestSuite() {
    delete map_;
    delete lab_;
  }

  // The monitor reset with each colour's evidence of the walk in its light.
  learning::MapHealthMonitor learnt() {
    learning::MapHealthMonitor m(lab_->model().colors.size(), {}, 3);
    std::vector<std::vector<vision::Color3>> reference(lab_->model().colors.size());
    std::vector<ColorEvidence> evidence;
    for (size_t k = 0; k < frames_.size(); ++k) {
      expectedPixels(lab_->model(), poses_[k], -1, lab_->camera(), lab_->lens(), frames_[k].view(),
                     {}, evidence);
      for (const ColorEvidence& e : evidence) {
        auto& r = reference[static_cast<size_t>(e.color)];
        r.insert(r.end(), e.pixels.begin(), e.pixels.end());
      }
    }
    for (size_t c = 0; c < reference.size(); ++c) {
      if (!reference[c].empty()) m.reset(static_cast<int>(c), reference[c]);
    }
    return m;
  }

  // `laps` of the walk through the monitor at 30 fps from `t_us`, in `gain`.
  int64_t walk(learning::MapHealthMonitor& m, int laps, double gain, int64_t t_us,
               int* failed_frames = nullptr) {
    std::vector<ColorEvidence> evidence;
    for (int lap = 0; lap < laps; ++lap) {
      for (size_t k = 0; k < frames_.size(); ++k, t_us += 33'333) {
        const hal::Frame f = gain == 1.0 ? frames_[k] : dimmed(frames_[k], gain);
        expectedPixels(lab_->model(), poses_[k], -1, lab_->camera(), lab_->lens(), f.view(), {},
                       evidence);
        for (const ColorEvidence& e : evidence)
          m.observe(e.color, e.pixels, *map_, t_us);
        if (failed_frames != nullptr && !m.failedColors().empty()) ++*failed_frames;
      }
    }
    return t_us;
  }

  void print(const learning::MapHealthMonitor& m, const char* what) const {
    std::printf("%s:", what);
    for (size_t c = 0; c < lab_->model().colors.size(); ++c) {
      const learning::ColorHealth& h = m.health(static_cast<int>(c));
      if (h.windows == 0) continue;
      std::printf(" %s %s share %.3f (baseline %.3f) Y x%.2f windows %lld bad %d;",
                  lab_->model().colors[c].c_str(), learning::healthStateName(h.state), h.share,
                  h.baseline_share, h.luminance_ratio, static_cast<long long>(h.windows),
                  h.bad_windows);
    }
    std::printf("\n");
  }

  static testing::RenderedWorld* lab_;
  static vision::ColorMap* map_;
  static std::vector<hal::Pose2D> poses_;
  static std::vector<hal::Frame> frames_;
};

testing::RenderedWorld* MapHealthOnRenders::lab_ = nullptr;
vision::ColorMap* MapHealthOnRenders::map_ = nullptr;
std::vector<hal::Pose2D> MapHealthOnRenders::poses_;
std::vector<hal::Frame> MapHealthOnRenders::frames_;

TEST_F(MapHealthOnRenders, SteadyLightRaisesNothing) {
  learning::MapHealthMonitor m = learnt();
  int failed_frames = 0;
  walk(m, 20, 1.0, 0, &failed_frames);  // 480 frames, 16 s
  print(m, "steady light, 480 frames");
  EXPECT_EQ(failed_frames, 0);
  int healthy = 0;
  for (size_t c = 0; c < lab_->model().colors.size(); ++c) {
    const learning::ColorHealth& h = m.health(static_cast<int>(c));
    if (h.windows == 0) continue;
    EXPECT_NE(h.state, learning::ColorHealthState::kUnknown) << lab_->model().colors[c];
    EXPECT_GT(h.baseline_share, 0.8) << lab_->model().colors[c] << ": the right map";
    ++healthy;
  }
  EXPECT_GE(healthy, 4) << "colours with evidence";
  EXPECT_FALSE(m.globalChange());
}

TEST_F(MapHealthOnRenders, ARoomFortyPercentDarkerFailsWithinFiveSeconds) {
  learning::MapHealthMonitor m = learnt();
  const int64_t changed_us = walk(m, 4, 1.0, 0);
  ASSERT_TRUE(m.failedColors().empty());
  walk(m, 8, 0.6, changed_us);  // 6.4 s
  print(m, "40 % darker");
  int64_t first_us = -1;
  for (int c : m.failedColors()) {
    const int64_t since = m.health(c).failed_since_us;
    if (first_us < 0 || since < first_us) first_us = since;
  }
  std::printf("40 %% darker: %zu colours failed, the first %.2f s after the change, global %d\n",
              m.failedColors().size(), (first_us - changed_us) / 1e6, m.globalChange());
  ASSERT_FALSE(m.failedColors().empty());
  EXPECT_LE(first_us - changed_us, 5'000'000) << "issue 27: detected within 5 s";
  const int green = 7;
  ASSERT_EQ(lab_->model().colors[green], "green");
  EXPECT_EQ(m.health(green).state, learning::ColorHealthState::kFailed) << "the carpet";
}

TEST_F(MapHealthOnRenders, ARoomSevenPercentDarkerFailsNothing) {
  learning::MapHealthMonitor m = learnt();
  const int64_t t = walk(m, 4, 1.0, 0);
  int failed_frames = 0;
  walk(m, 10, 0.93, t, &failed_frames);
  print(m, "7 % darker");
  EXPECT_EQ(failed_frames, 0);
}

}  // namespace
}  // namespace autochroma::perception
