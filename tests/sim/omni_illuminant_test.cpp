// The omnidirectional renderer under a coloured light (issue 28): the
// illuminant's gains scale each channel of everything lit (the scene and the
// robot's own top) as specified, a frame under a white light is bit for bit
// a fresh renderer's, a relit frame is the frame of the world written under
// that light (sim.illuminant_gain), and the wheeled robot's camera follows a
// schedule that changes the colour by its clock.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "hal/ycbcr.hpp"
#include "sim/lighting_schedule.hpp"
#include "sim/omni_renderer.hpp"
#include "sim/wheeled_robot.hpp"
#include "sim/wheeled_robot_hal.hpp"
#include "world/conversion.hpp"
#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

// A small maze corner: a wall, a crate, two lamps (one casting shadows), a
// grey-brown floor; no noise, so channel ratios are the light's alone.
constexpr const char* kWorld = R"(
name: "omni-tinted"
colors: "wall" colors: "crate"
field { x_min_m: -2 x_max_m: 2 y_min_m: -2 y_max_m: 2 }
objects { label: "wall" color: "wall" geometry: BOX width_m: 3 depth_m: 0.1 height_m: 1.2
          position { x_m: 1.2 y_m: 0 z_m: 0.6 } }
objects { label: "crate" color: "crate" geometry: BOX width_m: 0.4 depth_m: 0.4 height_m: 0.45
          position { x_m: -0.8 y_m: 0.9 z_m: 0.225 } }
wheeled { omni { width_px: 160 height_px: 160 horizon_radius_px: 60 rim_radius_px: 78
                 body_mask_radius_px: 16 viewpoint_height_m: 0.8 } }
sim {
  ambient: 0.2
  lights { position { x_m: 0 y_m: 0.5 z_m: 2.5 } intensity: 0.9 falloff_m: 1.6 casts_shadows: true }
  lights { position { x_m: -1 y_m: -1 z_m: 2.5 } intensity: 0.5 falloff_m: 1.6 }
  floor { albedo { r: 132 g: 118 b: 100 } }
  appearance { object: "wall" albedo { r: 150 g: 147 b: 140 } specular: 0.03 }
  appearance { object: "crate" albedo { r: 160 g: 118 b: 72 } }
  EXTRA
}
)";

world::World worldWith(const std::string& extra) {
  std::string text = kWorld;
  text.replace(text.find("EXTRA"), 5, extra);
  auto w = planning::parseWorld(text, "omni-tinted");
  EXPECT_TRUE(w) << w.error();
  return w ? std::move(w).value() : world::World{};
}

OmniRenderer rendererOf(const world::World& w) {
  return OmniRenderer(buildScene(w).value(), planning::omniIntrinsics(w),
                      omniBody(wheeledParams(w)));
}

OmniView render(OmniRenderer& r) {
  base::Random rng(3);
  OmniView out;
  r.render({0.1, -0.3, 0.6}, rng, out);
  return out;
}

constexpr std::array<float, 3> kWarm{1.2F, 0.97F, 0.7F};

LightingState warm() {
  LightingState s;
  s.illuminant = kWarm;
  return s;
}

std::array<double, 3> rgbAt(const OmniView& v, size_t i) {
  const uint8_t* p = v.frame.pixels.data() + 3 * i;
  return hal::ycbcrToRgbExact(p[0], p[1], p[2]);
}

TEST(OmniIlluminant, ScalesEachChannelOfEverythingLitByItsGain) {
  const world::World w = worldWith("noise_sigma: 0");
  OmniRenderer white = rendererOf(w);
  OmniRenderer tinted = rendererOf(w);
  tinted.setLighting(warm());
  EXPECT_EQ(tinted.lighting().illuminant, kWarm);
  const OmniView a = render(white);
  const OmniView b = render(tinted);
  EXPECT_EQ(a.truth, b.truth);
  // Per class, the sums of each channel: their ratio is the gain.
  for (const OmniClass k : {OmniClass::kFloor, OmniClass::kObstacle, OmniClass::kBody}) {
    SCOPED_TRACE(static_cast<int>(k));
    std::array<double, 3> sum_a{};
    std::array<double, 3> sum_b{};
    int n = 0;
    for (size_t i = 0; i < a.truth.size(); ++i) {
      if (a.truth[i] != static_cast<uint8_t>(k)) continue;
      const auto pa = rgbAt(a, i);
      const auto pb = rgbAt(b, i);
      // Skip what the warm light would clip, and the darkest, whose ratio is rounding.
      if (pa[0] * kWarm[0] > 250 || pa[2] < 8) continue;
      for (size_t c = 0; c < 3; ++c) {
        sum_a[c] += pa[c];
        sum_b[c] += pb[c];
      }
      ++n;
    }
    ASSERT_GT(n, 60);
    // Within 1 %, or within the YCbCr bytes' rounding where a surface is one
    // flat colour (the plate) and its rounding does not average out.
    for (size_t c = 0; c < 3; ++c) {
      const double expected = sum_a[c] / n * kWarm[c];
      EXPECT_NEAR(sum_b[c] / n, expected, std::max(1.2, 0.01 * expected)) << "channel " << c;
    }
  }
  // Beyond the rim there is no light to tint.
  for (size_t i = 0; i < a.truth.size(); ++i) {
    if (a.truth[i] == static_cast<uint8_t>(OmniClass::kNone)) {
      EXPECT_EQ(b.frame.pixels[3 * i], 0);
      break;
    }
  }
}

TEST(OmniIlluminant, AWhiteLightIsBitForBitAFreshRenderersFrame) {
  const world::World w = worldWith("noise_sigma: 3");  // with noise: every draw must line up
  OmniRenderer fresh = rendererOf(w);
  OmniRenderer relit = rendererOf(w);
  relit.setLighting(warm());
  EXPECT_NE(render(relit).frame.pixels, render(fresh).frame.pixels);
  relit.setLighting(LightingState{});
  EXPECT_TRUE(relit.lighting().unchanged());
  EXPECT_EQ(render(relit).frame.pixels, render(fresh).frame.pixels);
  // Lamps and ambient relit with the colour, then back: still the same bits.
  LightingState both = warm();
  both.lamps = {0.5F, 1.2F};
  both.ambient = 0.8F;
  relit.setLighting(both);
  relit.setLighting(LightingState{});
  EXPECT_EQ(render(relit).frame.pixels, render(fresh).frame.pixels);
}

TEST(OmniIlluminant, ARelitFrameIsTheWorldWrittenUnderThatLight) {
  const world::World w = worldWith(
      "noise_sigma: 0 illuminant_gain { b: 0.9 }"
      "lighting_schedule { at_s: 2 target: ALL_LAMPS factor: 0.8 "
      "                    illuminant_gain { r: 1.2 g: 0.97 b: 0.7 } }");
  OmniRenderer relit = rendererOf(w);
  relit.setLighting(lightingStateAt(w, 3));
  OmniRenderer afresh = rendererOf(lightingAt(w, 3));
  const OmniView a = render(relit);
  const OmniView b = render(afresh);
  int largest = 0;
  size_t differ = 0;
  for (size_t i = 0; i < a.frame.pixels.size(); ++i) {
    const int d = std::abs(a.frame.pixels[i] - b.frame.pixels[i]);
    largest = std::max(largest, d);
    differ += d > 0 ? 1 : 0;
  }
  EXPECT_LE(largest, 1);
  EXPECT_LT(differ, a.frame.pixels.size() / 100);
  // The world's own illuminant_gain reaches the omni camera too.
  world::World own = w;
  own.mutable_sim()->clear_lighting_schedule();
  own.mutable_sim()->clear_illuminant_gain();
  OmniRenderer plain = rendererOf(own);
  OmniRenderer bluer = rendererOf(lightingAt(w, 0));
  EXPECT_NE(render(plain).frame.pixels, render(bluer).frame.pixels);
}

TEST(OmniIlluminant, TheWheeledRobotsCameraFollowsTheColourByItsClock) {
  const world::World w =
      worldWith("noise_sigma: 0 lighting_schedule { at_s: 1 illuminant_gain { r: 1.2 b: 0.7 } }");
  auto built = WheeledRobotHal::build(w, {planning::omniIntrinsics(w), 1});
  ASSERT_TRUE(built) << built.error();
  WheeledRobotHal& hal = *built.value();
  const auto meanRb = [&] {
    EXPECT_TRUE(hal.omniCamera()->grab().has_value());
    const OmniView& v = hal.omni().lastView();
    double r = 0;
    double b = 0;
    for (size_t i = 0; i < v.truth.size(); ++i) {
      if (v.truth[i] != static_cast<uint8_t>(OmniClass::kFloor)) continue;
      const auto p = rgbAt(v, i);
      r += p[0];
      b += p[2];
    }
    return r / b;
  };
  const double before = meanRb();
  while (hal.clock().nowUs() < 1'100'000)
    hal.endCycle(0.05);
  const double after = meanRb();
  EXPECT_NEAR(after / before, 1.2 / 0.7, 0.03);
}

}  // namespace
}  // namespace autochroma::sim
