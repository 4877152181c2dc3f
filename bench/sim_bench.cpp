// Simulator benchmarks: one camera frame (208x160, ray cast, shaded, noisy,
// with ground truth) of the lab and of the corridors, from poses that look
// across the field. The target (issue 4): at least 300 frames/s on one core,
// 3.33 ms a frame, so that a learning run goes well over 10x real time.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "bench_support.hpp"
#include "planning/world_file.hpp"
#include "sim/renderer.hpp"

namespace autochroma::bench {
namespace {

void renderWorld(benchmark::State& state, const std::string& file) {
  const auto world = planning::loadWorld(std::string(AUTOCHROMA_WORLDS_DIR) + "/" + file);
  if (!world) {
    state.SkipWithError(world.error().c_str());
    return;
  }
  const auto scene = sim::buildScene(world.value());
  if (!scene) {
    state.SkipWithError(scene.error().c_str());
    return;
  }
  sim::Renderer renderer(scene.value(), planning::cameraIntrinsics(world.value()));
  const double height = planning::cameraHeight(world.value());
  // Eight headings from two places: views full of objects and views of the
  // bare floor and walls, as a learning run sees them.
  std::vector<sim::ViewPose> views;
  const auto& f = world.value().field();
  for (int k = 0; k < 8; ++k) {
    const double x = (k % 2 == 0 ? 0.25 : 0.75) * (f.x_max_m() - f.x_min_m()) + f.x_min_m();
    const double y = 0.5 * (f.y_max_m() + f.y_min_m());
    views.push_back({x, y, height, k * std::numbers::pi / 4, -0.05});
  }
  util::Random rng(3);
  sim::RenderedView out;
  size_t i = 0;
  for (auto _ : state) {
    renderer.render(views[i++ % views.size()], rng, out);
    benchmark::DoNotOptimize(out.frame.pixels.data());
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_RenderLab(benchmark::State& state) { renderWorld(state, "lab.textproto"); }
void BM_RenderCorridor1(benchmark::State& state) { renderWorld(state, "corridor1.textproto"); }
void BM_RenderCorridor2(benchmark::State& state) { renderWorld(state, "corridor2.textproto"); }
BENCHMARK(BM_RenderLab)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderCorridor1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderCorridor2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  constexpr double kFrameBudgetNs = 1e9 / 300;
  const Comparison comparisons[] = {
      {"BM_RenderLab", "", kFrameBudgetNs, 1, "frame"},
      {"BM_RenderCorridor1", "", kFrameBudgetNs, 1, "frame"},
      {"BM_RenderCorridor2", "", kFrameBudgetNs, 1, "frame"},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons);
}
