// The map-health monitor's per-frame cost (issue 27): expectedPixels() on a
// rectified frame from the robot's pose, then MapHealthMonitor::observe() for
// every colour it gave evidence of, with the lab's ground-truth map. Frames
// from the walk frame_work_bench.cpp uses, at the ERS-7's 208x160 and at
// 640x480; compare the medians with BM_FirmwareFrameWork's (the rest of a
// frame's work). Run with --benchmark_repetitions=5 and read the medians.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "app/sim/evaluation.hpp"
#include "learning/map_health.hpp"
#include "perception/expected_pixels.hpp"
#include "sim/renderer.hpp"
#include "vision/lens_rectifier.hpp"
#include "world/world_file.hpp"

namespace autochroma::bench {
namespace {

struct Footage {
  world::World world;
  planning::WorldModel model;
  hal::CameraIntrinsics camera;
  std::vector<hal::Frame> frames;  // rectified
  std::vector<hal::Pose2D> poses;
  hal::CameraPose lens;
  std::unique_ptr<vision::ColorMap> map;
};

base::Expected<Footage> footage(int width, int height) {
  auto world = planning::loadWorld(std::string(AUTOCHROMA_WORLDS_DIR) + "/lab.textproto");
  if (!world) return base::Error{world.error()};
  Footage f;
  f.world = std::move(world).value();
  const auto scene = sim::buildScene(f.world);
  if (!scene) return base::Error{scene.error()};
  {
    sim::Renderer small(scene.value(), planning::cameraIntrinsics(f.world));
    f.map = app::groundTruthMap(f.world, small, 5);
  }
  f.world.mutable_camera()->set_width_px(width);
  f.world.mutable_camera()->set_height_px(height);
  f.camera = planning::cameraIntrinsics(f.world);
  f.model = planning::toWorldModel(f.world);
  sim::Renderer renderer(scene.value(), f.camera);
  vision::LensRectifier rectifier(f.camera);
  const double lens = planning::cameraHeight(f.world);
  f.lens = {lens, 0.0, -0.1};
  base::Random rng(11);
  sim::RenderedView view;
  const auto& field = f.world.field();
  for (int k = 0; k < 24; ++k) {
    const double x =
        field.x_min_m() + (0.2 + 0.6 * (k % 4) / 3.0) * (field.x_max_m() - field.x_min_m());
    const double y =
        field.y_min_m() + (0.3 + 0.4 * (k % 3) / 2.0) * (field.y_max_m() - field.y_min_m());
    const double heading = k * 2 * std::numbers::pi / 24;
    renderer.render({x, y, lens, heading, -0.1}, rng, view);
    f.frames.push_back(rectifier.rectify(view.frame));
    f.poses.push_back({x, y, heading});
  }
  return f;
}

void BM_MapHealthFrame(benchmark::State& state) {
  const auto made = footage(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (!made) {
    state.SkipWithError(made.error().c_str());
    return;
  }
  const Footage& f = made.value();
  learning::MapHealthMonitor monitor(f.model.colors.size(), {}, 1);
  std::vector<perception::ColorEvidence> evidence;
  // Each colour's reference: its evidence over the footage.
  std::vector<std::vector<vision::Color3>> reference(f.model.colors.size());
  for (size_t k = 0; k < f.frames.size(); ++k) {
    perception::expectedPixels(f.model, f.poses[k], -1, f.camera, f.lens, f.frames[k].view(), {},
                               evidence);
    for (const perception::ColorEvidence& e : evidence) {
      auto& r = reference[static_cast<size_t>(e.color)];
      r.insert(r.end(), e.pixels.begin(), e.pixels.end());
    }
  }
  for (size_t c = 0; c < reference.size(); ++c)
    monitor.reset(static_cast<int>(c), reference[c]);

  size_t i = 0;
  int64_t t_us = 0;
  double pixels = 0, colours = 0;
  for (auto _ : state) {
    const size_t k = i++ % f.frames.size();
    perception::expectedPixels(f.model, f.poses[k], 0.05, f.camera, f.lens, f.frames[k].view(), {},
                               evidence);
    for (const perception::ColorEvidence& e : evidence) {
      monitor.observe(e.color, e.pixels, *f.map, t_us);
      pixels += static_cast<double>(e.pixels.size());
    }
    colours += static_cast<double>(evidence.size());
    t_us += 33'333;
    benchmark::DoNotOptimize(monitor.health(0));
  }
  const auto n = static_cast<double>(state.iterations());
  state.counters["evidence_px_per_frame"] = pixels / n;
  state.counters["colours_per_frame"] = colours / n;
}
// The evidence alone, to split the figure above.
void BM_ExpectedPixels(benchmark::State& state) {
  const auto made = footage(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (!made) {
    state.SkipWithError(made.error().c_str());
    return;
  }
  const Footage& f = made.value();
  std::vector<perception::ColorEvidence> evidence;
  size_t i = 0;
  for (auto _ : state) {
    const size_t k = i++ % f.frames.size();
    perception::expectedPixels(f.model, f.poses[k], 0.05, f.camera, f.lens, f.frames[k].view(), {},
                               evidence);
    benchmark::DoNotOptimize(evidence.data());
  }
}
BENCHMARK(BM_ExpectedPixels)
    ->Args({208, 160})
    ->Args({640, 480})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

BENCHMARK(BM_MapHealthFrame)
    ->Args({208, 160})
    ->Args({640, 480})
    ->Unit(benchmark::kMicrosecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace autochroma::bench

BENCHMARK_MAIN();
