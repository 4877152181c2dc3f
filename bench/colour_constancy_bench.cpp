// The per-view cost of colour constancy (issue 28, item 3): estimating the
// gray-world and white-patch gains over a bird-eye view's valid pixels,
// applying them, and both (correctedView: what the trainer and a camera-only
// robot pay per view), on a real view of maze-normal-lamp-colour after its
// lamps turned warmer (500 x 500, 8 m of floor). Beside them a plain copy of
// the view, the least any correction into a new image costs, as the
// baseline. Run with --benchmark_repetitions=5 and read the medians.
#include <benchmark/benchmark.h>

#include <string>

#include "bench_support.hpp"
#include "freespace/bird_eye.hpp"
#include "freespace/colour_constancy.hpp"
#include "sim/lighting_schedule.hpp"
#include "sim/omni_renderer.hpp"
#include "sim/wheeled_robot.hpp"
#include "world/conversion.hpp"
#include "world/world_file.hpp"

namespace autochroma::bench {
namespace {

using freespace::ColourConstancy;

struct View {
  cv::Mat view;
  cv::Mat valid;
  std::string error;
};

// A view from the middle of a corridor, under the light after the change.
const View& maze() {
  static const View v = [] {
    View out;
    auto w = planning::loadWorld(std::string(AUTOCHROMA_WORLDS_DIR) +
                                 "/maze-normal-lamp-colour.textproto");
    if (!w) return View{{}, {}, w.error()};
    const world::World lit = sim::lightingAt(w.value(), 1000.0);
    auto scene = sim::buildScene(lit);
    if (!scene) return View{{}, {}, scene.error()};
    const hal::OmniIntrinsics omni = planning::omniIntrinsics(lit);
    sim::OmniRenderer renderer(scene.value(), omni, sim::omniBody(sim::wheeledParams(lit)));
    base::Random noise(7);
    sim::OmniView frame;
    renderer.render({2.4, 2.6, 3.14}, noise, frame);
    const freespace::BirdEyeView bird_eye(omni, {});
    bird_eye.remap(frame.frame, out.view);
    out.valid = bird_eye.validMask().clone();
    return out;
  }();
  return v;
}

void estimate(benchmark::State& state, ColourConstancy constancy) {
  const View& v = maze();
  if (!v.error.empty()) return state.SkipWithError(v.error.c_str());
  for (auto _ : state) {
    auto gains = freespace::estimateGains(constancy, v.view, v.valid);
    benchmark::DoNotOptimize(gains);
  }
}

void BM_EstimateGrayWorld(benchmark::State& state) {
  estimate(state, ColourConstancy::kGrayWorld);
}
void BM_EstimateWhitePatch(benchmark::State& state) {
  estimate(state, ColourConstancy::kWhitePatch);
}

void BM_ApplyGains(benchmark::State& state) {
  const View& v = maze();
  if (!v.error.empty()) return state.SkipWithError(v.error.c_str());
  const freespace::ChannelGains gains{{0.82, 1.05, 1.56}};
  cv::Mat out;
  for (auto _ : state) {
    freespace::applyGains(v.view, gains, out);
    benchmark::DoNotOptimize(out.data);
  }
}

void corrected(benchmark::State& state, ColourConstancy constancy) {
  const View& v = maze();
  if (!v.error.empty()) return state.SkipWithError(v.error.c_str());
  cv::Mat storage;
  for (auto _ : state) {
    const cv::Mat& out = freespace::correctedView(constancy, v.view, v.valid, storage);
    benchmark::DoNotOptimize(out.data);
  }
}

void BM_CorrectedViewGrayWorld(benchmark::State& state) {
  corrected(state, ColourConstancy::kGrayWorld);
}
void BM_CorrectedViewWhitePatch(benchmark::State& state) {
  corrected(state, ColourConstancy::kWhitePatch);
}

void BM_CopyView(benchmark::State& state) {
  const View& v = maze();
  if (!v.error.empty()) return state.SkipWithError(v.error.c_str());
  cv::Mat out;
  for (auto _ : state) {
    v.view.copyTo(out);
    benchmark::DoNotOptimize(out.data);
  }
}

BENCHMARK(BM_EstimateGrayWorld)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EstimateWhitePatch)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_ApplyGains)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CorrectedViewGrayWorld)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CorrectedViewWhitePatch)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CopyView)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  constexpr double kPixels = 500.0 * 500.0;
  const Comparison comparisons[] = {
      {"BM_EstimateGrayWorld", "", 0, kPixels, "pixel"},
      {"BM_EstimateWhitePatch", "", 0, kPixels, "pixel"},
      {"BM_ApplyGains", "BM_CopyView", 0, kPixels, "pixel"},
      {"BM_CorrectedViewGrayWorld", "BM_CopyView", 0, kPixels, "pixel"},
      {"BM_CorrectedViewWhitePatch", "BM_CopyView", 0, kPixels, "pixel"},
      {"BM_CopyView", "", 0, kPixels, "pixel"},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons);
}
