// Renderers relit by a lighting state (Renderer::setLighting,
// OmniRenderer::setLighting): under all factors 1 a frame is bit for bit a
// fresh renderer's, whatever lighting came before; under other factors it
// is what a renderer built afresh from lightingAt(world, t) draws. And the
// simulated robots relight from their own clock: a lamp that goes off at
// 2 s darkens the frames after it, a fade darkens them monotonically.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include "sim/legged_robot_hal.hpp"
#include "sim/lighting_schedule.hpp"
#include "sim/omni_renderer.hpp"
#include "sim/renderer.hpp"
#include "sim/wheeled_robot.hpp"
#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

// A wall wide enough for the walls' light cache, a glossy ball, a mat on the
// floor, two shadow-casting lamps (one a tube) and a third without shadows.
constexpr const char* kWorld = R"(
name: "relit"
colors: "yellow" colors: "orange" colors: "green"
field { x_min_m: -2 x_max_m: 4 y_min_m: -2 y_max_m: 2 }
objects { label: "wall" color: "yellow" geometry: BOX width_m: 2.0 depth_m: 0.2 height_m: 0.6
          position { x_m: 2.5 y_m: 0 z_m: 0.3 } }
objects { label: "ball" color: "orange" geometry: SPHERE width_m: 0.2 height_m: 0.2
          position { x_m: 1.2 y_m: 0.3 z_m: 0.1 } }
objects { label: "mat" color: "green" geometry: PLANE width_m: 1.0 height_m: 1.0
          position { x_m: 1 y_m: -0.5 z_m: 0 } }
CAMERA
sim {
  ambient: 0.35
  lights { position { x_m: 1.5 y_m: 0 z_m: 2.0 } intensity: 0.6 casts_shadows: true }
  lights { position { x_m: 0 y_m: 1 z_m: 2.2 } intensity: 1.5 kind: TUBE length_m: 1.2
           casts_shadows: true }
  lights { position { x_m: 3 y_m: -1 z_m: 1.5 } intensity: 0.3 }
  floor { albedo { r: 120 g: 120 b: 120 } }
  room { albedo { r: 150 g: 150 b: 150 } }
  appearance { object: "wall" albedo { r: 230 g: 200 b: 40 } specular: 0.1 }
  appearance { object: "ball" albedo { r: 250 g: 125 b: 25 } specular: 0.4 shininess: 40 }
  appearance { object: "mat" albedo { r: 40 g: 140 b: 60 } }
  SCHEDULE
}
)";

// The camera's defects on (noise, lens shading, blur, 4:2:2, distortion) for
// the bit-identity tests; an ideal camera where frames are compared within
// rounding, since noise drawn from a light one level apart diverges.
constexpr const char* kIdeal = "camera { distortion_k1: 0 }";

world::World worldWith(const std::string& camera, const std::string& schedule = "") {
  std::string text = kWorld;
  text.replace(text.find("CAMERA"), 6, camera);
  text.replace(text.find("SCHEDULE"), 8, schedule);
  if (camera == kIdeal) text.replace(text.find("sim {"), 5, "sim {\n  camera { ideal: true }");
  auto w = planning::parseWorld(text, "relit");
  EXPECT_TRUE(w) << w.error();
  return w ? std::move(w).value() : world::World{};
}

const std::vector<ViewPose> kViews = {
    {0, 0, 0.18, 0.0, -0.1}, {0.5, 0.6, 0.18, -0.4, -0.2}, {0.2, -0.8, 0.18, 0.5, 0.0}};

// A state that moves every light and the colour.
LightingState oddLighting() {
  LightingState s;
  s.lamps = {0.0F, 0.55F, 1.3F};
  s.ambient = 0.7F;
  s.illuminant = {1.2F, 0.95F, 0.8F};
  return s;
}

RenderedView render(Renderer& r, const ViewPose& view) {
  base::Random rng(11);
  RenderedView out;
  r.render(view, rng, out, {1.5F, 1.4F});
  return out;
}

TEST(Relighting, AllFactorsOneIsBitForBitAFreshRenderer) {
  const world::World w = worldWith("");
  const Scene scene = buildScene(w).value();
  const hal::CameraIntrinsics camera = planning::cameraIntrinsics(w);
  Renderer fresh(scene, camera);
  Renderer relit(scene, camera);
  // Fill the caches under other light first: what they keep per lamp must
  // not depend on the light they were filled under.
  relit.setLighting(oddLighting());
  for (const ViewPose& view : kViews)
    render(relit, view);
  relit.setLighting(LightingState{});
  EXPECT_TRUE(relit.lighting().unchanged());
  for (const ViewPose& view : kViews) {
    EXPECT_EQ(render(relit, view).frame.pixels, render(fresh, view).frame.pixels);
  }
  EXPECT_EQ(relit.scene().lamps[1].intensity, fresh.scene().lamps[1].intensity);
  EXPECT_EQ(relit.scene().ambient, fresh.scene().ambient);
}

// Bytes that differ, and by how much at most.
struct Difference {
  size_t count = 0;
  int largest = 0;
};
Difference differenceOf(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  Difference d;
  for (size_t i = 0; i < a.size() && i < b.size(); ++i) {
    const int e = std::abs(static_cast<int>(a[i]) - static_cast<int>(b[i]));
    d.count += e > 0 ? 1 : 0;
    d.largest = std::max(d.largest, e);
  }
  return d;
}

TEST(Relighting, ARelitFrameIsTheFrameOfTheWorldLitAsAtThatTime) {
  const world::World w = worldWith(
      kIdeal,
      "lighting_schedule { at_s: 2 target: LAMP lamp: 0 factor: 0 }"
      "lighting_schedule { at_s: 3 target: ALL_LIGHT factor: 0.45 ramp_s: 4 }"
      "lighting_schedule { at_s: 3 ramp_s: 4 illuminant_gain { r: 1.22 g: 0.96 b: 0.75 } }"
      "lighting_schedule { at_s: 4 target: LAMP lamp: 2 factor: 1.6 }");
  const hal::CameraIntrinsics camera = planning::cameraIntrinsics(w);
  Renderer relit(buildScene(w).value(), camera);
  for (const double t : {2.5, 4.5, 9.0}) {
    SCOPED_TRACE("t = " + std::to_string(t));
    relit.setLighting(lightingStateAt(w, t));
    Renderer afresh(buildScene(lightingAt(w, t)).value(), camera);
    for (const ViewPose& view : kViews) {
      const RenderedView a = render(relit, view);
      const RenderedView b = render(afresh, view);
      const Difference d = differenceOf(a.frame.pixels, b.frame.pixels);
      EXPECT_LE(d.largest, 1);
      EXPECT_LT(d.count, a.frame.pixels.size() / 100);
      EXPECT_EQ(a.truth, b.truth);
    }
  }
}

TEST(Relighting, TheOmniRendererRelightsItsLampsAndAmbientLight) {
  std::string text = kWorld;
  text.replace(text.find("CAMERA"), 6, "wheeled { }");
  text.replace(text.find("SCHEDULE"), 8,
               "noise_sigma: 0 lighting_schedule { at_s: 1 target: LAMP lamp: 1 factor: 0.2 }"
               "lighting_schedule { at_s: 1 target: AMBIENT factor: 1.5 }");
  const auto parsed = planning::parseWorld(text, "relit-omni");
  ASSERT_TRUE(parsed) << parsed.error();
  const world::World& w = parsed.value();
  const hal::OmniIntrinsics omni = planning::omniIntrinsics(w);
  const OmniBody body = omniBody(wheeledParams(w));
  OmniRenderer relit(buildScene(w).value(), omni, body);
  OmniRenderer fresh(buildScene(w).value(), omni, body);
  OmniRenderer afresh(buildScene(lightingAt(w, 1)).value(), omni, body);
  const auto frame = [](OmniRenderer& r) {
    base::Random rng(5);
    OmniView out;
    r.render({0.3, -0.2, 0.4}, rng, out);
    return out.frame.pixels;
  };
  relit.setLighting(lightingStateAt(w, 1));
  const Difference d = differenceOf(frame(relit), frame(afresh));
  EXPECT_LE(d.largest, 1);
  EXPECT_LT(d.count, frame(afresh).size() / 100);
  EXPECT_NE(frame(relit), frame(fresh));
  relit.setLighting(LightingState{});
  EXPECT_EQ(frame(relit), frame(fresh));
}

// Mean luma over the pixels that show a labelled surface (the lit floor
// patch and the objects).
double meanLitLuma(const RenderedView& v) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < v.scored.size(); ++i) {
    if (v.truth[i] == kNoLabel) continue;
    sum += v.frame.pixels[3 * i];
    ++n;
  }
  EXPECT_GT(n, 1000);
  return n > 0 ? sum / n : 0.0;
}

std::unique_ptr<LeggedRobotHal> robotIn(const world::World& w) {
  auto built = LeggedRobotHal::build(
      w, {planning::cameraIntrinsics(w), planning::startPose(w), planning::cameraHeight(w), 1});
  EXPECT_TRUE(built) << built.error();
  return built ? std::move(built).value() : nullptr;
}

// The frame the camera grabs once the clock has reached t_s.
RenderedView grabAt(LeggedRobotHal& hal, double t_s) {
  while (static_cast<double>(hal.clock().nowUs()) * 1e-6 < t_s - 1e-9)
    hal.endCycle(0.05);
  EXPECT_TRUE(hal.camera()->grab().has_value());
  return hal.lastView();
}

TEST(Relighting, TheLeggedRobotsFramesFollowTheScheduleByItsClock) {
  const world::World w =
      worldWith(kIdeal, "lighting_schedule { at_s: 2 target: LAMP lamp: 0 factor: 0 }");
  auto hal = robotIn(w);
  ASSERT_NE(hal, nullptr);
  const RenderedView before = grabAt(*hal, 1.9);
  EXPECT_TRUE(hal->lighting().unchanged());
  const RenderedView after = grabAt(*hal, 2.1);
  EXPECT_EQ(hal->lighting().lamp(0), 0.0F);

  // Before: the world's own light, bit for bit; after: the world without
  // lamp 0, within rounding.
  const ViewPose view = hal->robot().lens();
  world::World own = w;
  own.mutable_sim()->clear_lighting_schedule();
  const hal::CameraIntrinsics camera = planning::cameraIntrinsics(w);
  Renderer unlit(buildScene(own).value(), camera);
  Renderer dark(buildScene(lightingAt(w, 2.1)).value(), camera);
  base::Random rng(1);
  RenderedView expected_before;
  RenderedView expected_after;
  unlit.render(view, rng, expected_before);
  dark.render(view, rng, expected_after);
  EXPECT_EQ(before.frame.pixels, expected_before.frame.pixels);
  EXPECT_LE(differenceOf(after.frame.pixels, expected_after.frame.pixels).largest, 1);

  // The lamp gave the floor ahead about a third of its light.
  const double ratio = meanLitLuma(after) / meanLitLuma(before);
  EXPECT_LT(ratio, 0.85);
  EXPECT_GT(ratio, 0.4);
}

TEST(Relighting, AFadeDarkensTheFramesMonotonically) {
  const world::World w =
      worldWith(kIdeal, "lighting_schedule { at_s: 1 target: ALL_LIGHT factor: 0.45 ramp_s: 2 }");
  auto hal = robotIn(w);
  ASSERT_NE(hal, nullptr);
  std::vector<double> luma;
  for (double t = 0.5; t <= 3.6; t += 0.25)
    luma.push_back(meanLitLuma(grabAt(*hal, t)));
  for (size_t i = 1; i < luma.size(); ++i)
    EXPECT_LE(luma[i], luma[i - 1] + 1e-9) << "frame " << i;
  EXPECT_LT(luma[5], luma[3]);  // darker during the ramp, not only at its ends
  EXPECT_NEAR(luma.back() / luma.front(), 0.45, 0.03);
}

}  // namespace
}  // namespace autochroma::sim
