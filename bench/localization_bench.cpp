// Particle filter benchmarks: one localisation cycle (predict, update with
// three landmark observations, resample) at 100, 1000 and 5000 particles.
// The target: at most 1 ms at 1000 particles, the robot's frame budget share.
#include <benchmark/benchmark.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "bench_support.hpp"
#include "localization/particle_filter.hpp"

namespace autochroma::bench {
namespace {

using localization::Landmark;
using localization::LandmarkObservation;
using localization::ParticleFilter;
using localization::ParticleFilterParams;

const std::array<Landmark, 6> kLandmarks = {{
    {"beacon_pink_yellow", 1.35, 1.95},
    {"beacon_yellow_pink", 1.35, -1.95},
    {"beacon_pink_blue", -1.35, 1.95},
    {"beacon_blue_pink", -1.35, -1.95},
    {"goal_yellow", 3.0, 0.0},
    {"goal_blue", -3.0, 0.0},
}};

// What a robot at the origin facing +x with a wide view would see: two
// beacons with distances and the goal ahead with a bearing only. The robot
// stands still, so the observations stay consistent from one cycle to the next.
std::array<LandmarkObservation, 3> observationsFromOrigin() {
  std::array<LandmarkObservation, 3> obs{};
  for (int k = 0; k < 2; ++k) {
    const Landmark& l = kLandmarks[static_cast<std::size_t>(k)];
    obs[static_cast<std::size_t>(k)] = {
        k, std::atan2(l.y_m, l.x_m), std::hypot(l.x_m, l.y_m), 0.05, 0.15, true};
  }
  obs[2] = {4, 0.0, 0.0, 0.05, 0.0, false};
  return obs;
}

void BM_ParticleFilterUpdate(benchmark::State& state) {
  // The legged robot's filter (decorrelated frames, calibrated odometry):
  // what runs on it, at 30 Hz frame times.
  ParticleFilterParams params = localization::leggedFilterParams();
  params.count = static_cast<int>(state.range(0));
  params.seed = 7;
  ParticleFilter filter(params);
  filter.initialize({0.0, 0.0, 0.0}, {0.1, 0.1, 0.1});
  const std::array<LandmarkObservation, 3> observations = observationsFromOrigin();
  // A small step forward and back keeps the odometry non-zero without walking off.
  const hal::Odometry forward{0.01, 0.0, 0.01};
  const hal::Odometry back{-0.01, 0.0, -0.01};
  int64_t cycle = 0;
  int64_t resampled = 0;
  for (auto _ : state) {
    filter.predict((cycle++ & 1) == 0 ? forward : back);
    filter.update(observations, kLandmarks, cycle * 33'333);
    resampled += filter.resample() ? 1 : 0;
    benchmark::DoNotOptimize(filter.weights().data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
  state.counters["resampled"] =
      benchmark::Counter(static_cast<double>(resampled), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ParticleFilterUpdate)->Arg(100)->Arg(1000)->Arg(5000);

void BM_ParticleFilterEstimate(benchmark::State& state) {
  ParticleFilterParams params;
  params.count = static_cast<int>(state.range(0));
  ParticleFilter filter(params);
  for (auto _ : state)
    benchmark::DoNotOptimize(filter.estimate());
}
BENCHMARK(BM_ParticleFilterEstimate)->Arg(1000);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  const Comparison comparisons[] = {
      {"BM_ParticleFilterUpdate/100", "", 0, 100, "particle"},
      {"BM_ParticleFilterUpdate/1000", "", 1e6, 1000, "particle"},
      {"BM_ParticleFilterUpdate/5000", "", 0, 5000, "particle"},
      {"BM_ParticleFilterEstimate/1000", "", 0, 1000, "particle"},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons);
}
