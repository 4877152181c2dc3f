// One camera frame of the firmware's own work, with no rendering: what the
// robot's controller must do 30 times a second (issue 24, the embedded
// budget). Each iteration takes a frame rendered beforehand, then does what
// RobotContext::onFrame and the Runner do with it:
//   rectify the lens -> segment with the colour map -> regions (RLE +
//   union-find) -> landmark detection -> particle filter predict, correct and
//   resample (500 particles, as in a learning run) -> candidate tracking (the
//   learning bookkeeping: target prediction, candidate pixels, Valid()).
// The map is the lab's ground-truth map, so every object is segmented and
// the detectors and filter see as much as a robot with all colours learnt.
//
// At the ERS-7's 208x160 and a UVC camera's 640x480. Targets: medians of at
// most 2 ms and 8 ms on this machine. Run with --benchmark_repetitions=5 and
// read the medians.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "app/sim/evaluation.hpp"
#include "bench_support.hpp"
#include "perception/candidate_tracker.hpp"
#include "perception/landmark_localiser.hpp"
#include "perception/landmarks.hpp"
#include "sim/renderer.hpp"
#include "vision/lens_rectifier.hpp"
#include "world/world_file.hpp"

namespace autochroma::bench {
namespace {

struct Footage {
  world::World world;
  hal::CameraIntrinsics camera;
  std::vector<hal::Frame> frames;
  std::vector<hal::CameraPose> lenses;
  std::unique_ptr<vision::ColorMap> map;
};

// Frames from a walk around the lab, looking across it, at `width` x `height`
// (the ERS-7's field of view kept).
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
  sim::Renderer renderer(scene.value(), f.camera);
  const double lens = planning::cameraHeight(f.world);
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
    view.frame.timestamp_us = k * 33'333;
    view.frame.sequence = static_cast<uint32_t>(k);
    f.frames.push_back(view.frame);
    f.lenses.push_back({lens, 0.0, -0.1});
  }
  return f;
}

void BM_FirmwareFrameWork(benchmark::State& state) {
  const auto made = footage(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  if (!made) {
    state.SkipWithError(made.error().c_str());
    return;
  }
  const Footage& f = made.value();
  const planning::WorldModel model = planning::toWorldModel(f.world);
  const color_learning::ColorLearningParams params =
      app::learningParams(f.world, learning::ModelPolicy::kGaussHist);
  localization::ParticleFilterParams filter = params.filter;
  filter.bounds = model.bounds;
  perception::LandmarkLocaliser localiser(perception::buildLandmarkTable(model), f.camera, filter,
                                          {params.min_landmark_region_px, {}});
  localiser.start(planning::startPose(f.world), params.start_sigma);
  perception::CandidateTracker tracker(model, params.candidate, params.view);
  vision::LensRectifier rectifier(f.camera);
  bool known[vision::kMaxColors] = {};
  for (size_t c = 0; c < model.colors.size(); ++c)
    known[c] = true;
  perception::CandidateTarget target;
  target.region = 0;
  target.color = model.regions.empty() ? -1 : model.regions[0].color;
  target.known = std::span<const bool>(known, model.colors.size());

  size_t i = 0;
  double detections = 0, labelled = 0, found = 0;
  const hal::Odometry step{0.005, 0.0, 0.01};
  for (auto _ : state) {
    const size_t k = i++ % f.frames.size();
    const hal::Frame frame = rectifier.rectify(f.frames[k]);
    localiser.segment(frame.view(), *f.map);
    localiser.predict(step);
    localiser.correct(f.lenses[k], frame.timestamp_us);
    const hal::Pose2D pose = localiser.estimate().pose;
    tracker.track({frame, localiser.labels(), localiser.regions(), pose, f.camera, f.lenses[k]},
                  target);
    benchmark::DoNotOptimize(tracker.found());
  }
  // What the work saw, untimed, one pass over the footage: so that a fast
  // figure can be told from an idle one.
  for (const hal::Frame& raw : f.frames) {
    const hal::Frame frame = rectifier.rectify(raw);
    localiser.segment(frame.view(), *f.map);
    localiser.correct(f.lenses[0], frame.timestamp_us);
    detections += static_cast<double>(localiser.detections().size());
    tracker.track({frame, localiser.labels(), localiser.regions(), localiser.estimate().pose,
                   f.camera, f.lenses[0]},
                  target);
    found += tracker.found() ? 1 : 0;
    for (const vision::Label l : localiser.labels().data())
      labelled += l != vision::kUnlabeled ? 1 : 0;
  }
  state.SetItemsProcessed(state.iterations());
  const auto n = static_cast<double>(f.frames.size());
  const double pixels = static_cast<double>(state.range(0) * state.range(1));
  state.counters["pixels"] = pixels;
  state.counters["landmarks_per_frame"] = detections / n;
  state.counters["labelled_share"] = labelled / (n * pixels);
  state.counters["candidate_found_share"] = found / n;
}
BENCHMARK(BM_FirmwareFrameWork)
    ->Args({208, 160})
    ->Args({640, 480})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(1.0);

}  // namespace
}  // namespace autochroma::bench

BENCHMARK_MAIN();
