// The scan matcher's cost per laser scan (issue 28, item 2): one correlative
// match against a local map like the robot's (48 key scans of a room with
// corners), building that map's likelihood field, and one whole
// LocalScanMap::correct along a drive (the match, and the rebuild when the
// scan is a key scan). The laser sends a scan every 100 ms: the target is 5
// ms for a match on this machine, the room the robot leaves for the rest.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "bench_support.hpp"
#include "freespace/scan_match.hpp"
#include "freespace/scan_match_field.hpp"
#include "freespace/scan_match_map.hpp"
#include "freespace/synthetic_scans.hpp"

namespace autochroma::bench {
namespace {

using freespace::testing::castScan;
using freespace::testing::roomWithCorners;

// The points of 48 key scans along the drive, with 1 cm range noise.
std::vector<freespace::ScanPoint> localMap() {
  const auto walls = roomWithCorners();
  const std::vector<hal::Pose2D> path = freespace::testing::driveThroughRoom();
  std::vector<hal::Pose2D> keys;
  for (size_t i = 0; i < path.size() && keys.size() < 48; i += 2)
    keys.push_back(path[i]);
  return freespace::testing::mapFromPoses(walls, keys, 0.01);
}

void BM_ScanMatch(benchmark::State& state) {
  freespace::LikelihoodField field;
  field.build(localMap(), freespace::LikelihoodFieldParams{});
  const hal::Pose2D truth{-0.6, 0.9, 0.2};
  const std::vector<freespace::ScanPoint> points =
      freespace::scanPoints(castScan(roomWithCorners(), truth, 0.01, 9));
  const hal::Pose2D predicted{truth.x_m + 0.03, truth.y_m - 0.02, truth.theta_rad + 0.017};
  const freespace::ScanMatchParams params;
  int scored = 0;
  for (auto _ : state) {
    const freespace::ScanMatch m = freespace::matchScan(field, points, predicted, params);
    scored = m.poses_scored;
    benchmark::DoNotOptimize(m.pose);
  }
  state.counters["poses_scored"] = scored;
  state.counters["points"] = static_cast<double>(points.size());
}
BENCHMARK(BM_ScanMatch)->Unit(benchmark::kMillisecond);

void BM_LikelihoodFieldBuild(benchmark::State& state) {
  const std::vector<freespace::ScanPoint> map = localMap();
  freespace::LikelihoodField field;
  for (auto _ : state) {
    field.build(map, freespace::LikelihoodFieldParams{});
    benchmark::DoNotOptimize(field.points());
  }
  state.counters["map_points"] = static_cast<double>(map.size());
}
BENCHMARK(BM_LikelihoodFieldBuild)->Unit(benchmark::kMillisecond);

// Every scan of the drive through a fresh LocalScanMap, with odometry 3 %
// long: the mean cost of one correct().
void BM_LocalScanMapCorrect(benchmark::State& state) {
  const auto walls = roomWithCorners();
  const std::vector<hal::Pose2D> path = freespace::testing::driveThroughRoom();
  std::vector<hal::RangeScan> scans;
  for (size_t i = 0; i < path.size(); ++i)
    scans.push_back(castScan(walls, path[i], 0.01, i + 1));
  for (auto _ : state) {
    freespace::LocalScanMap map;
    hal::Pose2D estimate = path.front();
    for (size_t i = 0; i < path.size(); ++i) {
      if (i > 0) {
        const double c = std::cos(path[i - 1].theta_rad), s = std::sin(path[i - 1].theta_rad);
        const double dx = path[i].x_m - path[i - 1].x_m, dy = path[i].y_m - path[i - 1].y_m;
        estimate =
            hal::compose(estimate, {1.03 * (c * dx + s * dy), 1.03 * (-s * dx + c * dy),
                                    hal::wrapAngle(path[i].theta_rad - path[i - 1].theta_rad)});
      }
      estimate = map.correct(scans[i], estimate, 0.05 * static_cast<double>(i)).pose;
    }
    benchmark::DoNotOptimize(estimate);
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(path.size()));
  state.counters["scans"] = static_cast<double>(path.size());
}
BENCHMARK(BM_LocalScanMapCorrect)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  const Comparison comparisons[] = {
      {"BM_ScanMatch", "", 5e6},
      {"BM_LikelihoodFieldBuild", "", 0},
      {"BM_LocalScanMapCorrect", "", 5e6 * 89, 89, "scan"},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons);
}
