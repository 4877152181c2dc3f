#include "app/sim/sim_run_backend.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "app/paced_robot.hpp"
#include "app/run_output.hpp"
#include "app/sim/evaluation.hpp"
#include "app/sim/localization_test.hpp"
#include "app/sim/run_report.hpp"
#include "app/sim/run_trace.hpp"
#include "app/sim/sim_learning_run.hpp"
#include "linux/monotonic_clock.hpp"
#include "vision/color_map_picture.hpp"
#include "vision/image_io.hpp"
#include "vision/segmentation.hpp"
#include "vision/visualize.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kSimHelp =
    R"(  --skip-localization  sim: leave out the localisation test (faster)
  --trace DIR   sim: write DIR/trace.csv (state, believed and true poses and boxes
                every frame) and a PNG at every Valid() check and every colour given up
  --trace-at S,...  sim: and a PNG at each of these simulated times (seconds)
)";

// Test views in rows, each original beside segmented.
vision::RgbImage segmentedViews(const vision::ColorMap& map, sim::Renderer& renderer,
                                const std::vector<hal::Pose2D>& views, double lens, size_t count) {
  base::Random rng(99);
  sim::RenderedView view;
  vision::LabelImage labels;
  std::vector<vision::RgbImage> rows;
  for (size_t i = 0; i < std::min(count, views.size()); ++i) {
    renderer.render({views[i].x_m, views[i].y_m, lens, views[i].theta_rad, 0.0}, rng, view);
    vision::segment(view.frame.view(), map, labels);
    const vision::RgbImage a = vision::frameToRgb(view.frame.view());
    const vision::RgbImage b = vision::labelsToRgb(labels, map);
    rows.push_back(vision::sideBySide({&a, &b}));
  }
  if (rows.empty()) return {};
  constexpr int kGap = 4;
  vision::RgbImage out(rows[0].width, static_cast<int>(rows.size()) * (rows[0].height + kGap));
  std::fill(out.rgb.begin(), out.rgb.end(), 255);  // white gaps, as sideBySide's
  for (size_t r = 0; r < rows.size(); ++r) {
    const int y0 = static_cast<int>(r) * (rows[0].height + kGap);
    for (int y = 0; y < rows[r].height; ++y)
      std::copy_n(rows[r].at(0, y), rows[r].width * 3, out.at(0, y0 + y));
  }
  return out;
}

class SimRunSession final : public RunSession {
 public:
  SimRunSession(const RunRequest& request, std::unique_ptr<sim::LeggedRobotHal> robot)
      : request_(request),
        model_(planning::toWorldModel(request.world)),
        robot_(std::move(robot)) {}

  // The firmware's view of the robot: the simulated one, or `front` built
  // over it (hardware in the loop), then paced by the wall clock if asked.
  base::Status setFront(const SimFrontBuilder& build) {
    if (build) {
      auto front = build(*robot_);
      if (!front) return base::Error{front.error()};
      front_ = std::move(front).value();
    }
    hal::RobotHal& base = front_.hal ? *front_.hal : static_cast<hal::RobotHal&>(*robot_);
    if (request_.realtime)
      paced_ = std::make_unique<PacedRobot>(base, wall_clock_, [this](int64_t wake_us) {
        hal::linux_hal::sleepUntilUs(wall_clock_.toRawUs(wake_us));
      });
    return base::Ok{};
  }

  // --trace DIR [--trace-at S,...], when asked.
  base::Status openTrace() {
    if (request_.args.get("trace").empty()) return base::Ok{};
    auto opened = RunTrace::open(request_.args.get("trace"), model_);
    if (!opened) return base::Error{opened.error()};
    trace_ = std::move(opened).value();
    const auto times = request_.args.getSeconds("trace-at");
    if (!times) return base::Error{times.error()};
    trace_->snapshotAt(times.value());
    return base::Ok{};
  }

  hal::RobotHal& robot() override {
    if (paced_) return *paced_;
    return front_.hal ? *front_.hal : static_cast<hal::RobotHal&>(*robot_);
  }
  hal::Pose2D start() const override { return planning::startPose(request_.world); }
  void observe(RunOptions& options) override {
    if (!trace_) return;
    options.on_frame = [this](const FrameTrace& f) { trace_->onFrame(SimFrame{f, *robot_}); };
  }
  base::Expected<std::vector<std::string>> finish(const RunResult& run) override;

 private:
  const RunRequest& request_;
  const planning::WorldModel model_;  // the trace's
  std::unique_ptr<sim::LeggedRobotHal> robot_;
  SimFront front_;  // declared after robot_, which it drives
  hal::linux_hal::MonotonicClock wall_clock_;
  std::unique_ptr<PacedRobot> paced_;  // with --realtime
  std::unique_ptr<RunTrace> trace_;
};

base::Expected<std::vector<std::string>> SimRunSession::finish(const RunResult& run) {
  const world::World& world = request_.world;
  // A run stopped by a signal must exit at once: the judging (rendering
  // and walking the test views) is left out, and report.json says so.
  if (run.interrupted) {
    if (const auto st =
            writeText(request_.out_dir + "/report.json",
                      firmwareReportJson(world.name(), request_.model_name, request_.seed, run));
        !st)
      return base::Error{st.error()};
    return std::vector<std::string>{"report.json"};
  }
  const hal::Pose2D true_pose = robot_->robot().truePose();
  sim::Renderer renderer(robot_->scene(), planning::cameraIntrinsics(world));
  // Judged under the light in force at the end (a world's lighting schedule
  // may have changed it): what the robot's map must work under now, and the
  // ground truth built under the same.
  renderer.setLighting(robot_->lighting());
  const double lens = planning::cameraHeight(world);
  const std::vector<hal::Pose2D> views = testViews(world);
  const uint64_t seed = request_.seed;
  RunReport report;
  report.world = world.name();
  report.model = request_.model_name;
  report.seed = seed;
  report.run = &run;
  report.accuracy = segmentationAccuracy(*run.map, renderer, views, lens, seed + 1000);
  const auto baseline = groundTruthMap(world, renderer, seed + 2000);
  report.baseline_accuracy = segmentationAccuracy(*baseline, renderer, views, lens, seed + 1000);
  report.localization_colors.assign(world.localization_colors().begin(),
                                    world.localization_colors().end());
  report.planning_success = planningSuccess(world, run);
  if (!request_.args.has("skip-localization")) {
    report.localization =
        localizationTest(world, *run.map, true_pose, run.believed_pose, seed + 3000);
    report.baseline_localization =
        localizationTest(world, *baseline, true_pose, run.believed_pose, seed + 3000);
  }

  const std::string& out = request_.out_dir;
  vision::PictureLabels caption;
  caption.title = "Test views of " + world.name() + " segmented with the learnt map (" +
                  request_.model_name + ", seed " + std::to_string(seed) + ")";
  caption.legend = vision::colorLegend(run.map->colorNames());
  caption.notes = {"each row: the rendered camera view, then its segmentation"};
  const vision::RgbImage segmented =
      vision::labelled(segmentedViews(*run.map, renderer, views, lens, 4), caption);
  if (const auto st = vision::writePng(segmented, out + "/segmented.png"); !st)
    return base::Error{st.error()};
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - request_.started).count();
  if (const auto st = writeText(out + "/report.json", reportJson(report)); !st)
    return base::Error{st.error()};
  if (const auto st = writeText(out + "/report.md", reportMarkdown(report)); !st)
    return base::Error{st.error()};

  int learnt = 0;
  for (const ColorOutcome& c : run.colors)
    learnt += c.valid ? 1 : 0;
  std::printf(
      "autochroma run: %s %d/%zu colours in %.1f s robot time (%.1f s wall, %.0fx real time); "
      "accuracy %.2f %% (ground-truth map %.2f %%); models %zu B; planning %s\n",
      run.finished ? "learnt" : "stopped at", learnt, run.colors.size(), run.sim_time_s,
      run.wall_time_s, run.sim_time_s / std::max(run.wall_time_s, 1e-9),
      100 * report.accuracy.accuracy, 100 * report.baseline_accuracy.accuracy, totalStorage(run),
      report.planning_success ? "success" : "failure");
  if (front_.summary) std::printf("%s\n", front_.summary().c_str());
  if (report.localization.ran) {
    std::printf(
        "autochroma run: localisation error %.1f cm, %.1f cm, %.1f deg (ground-truth map "
        "%.1f cm, %.1f cm, %.1f deg)\n",
        report.localization.x_cm, report.localization.y_cm, report.localization.theta_deg,
        report.baseline_localization.x_cm, report.baseline_localization.y_cm,
        report.baseline_localization.theta_deg);
  }
  return std::vector<std::string>{"report.json", "report.md", "segmented.png"};
}

class SimRunBackend final : public RunBackend {
 public:
  std::string name() const override { return "sim"; }
  std::string help() const override { return kSimHelp; }
  ArgSpec options() const override { return {{"trace", "trace-at"}, {"skip-localization"}}; }
  base::Expected<std::unique_ptr<RunSession>> open(const RunRequest& request) override {
    return openSimSession(request, {});
  }
};

}  // namespace

base::Expected<std::unique_ptr<RunSession>> openSimSession(const RunRequest& request,
                                                           const SimFrontBuilder& front) {
  auto robot = buildSimRobot(request.world, request.seed);
  if (!robot) return base::Error{robot.error()};
  auto session = std::make_unique<SimRunSession>(request, std::move(robot).value());
  if (const auto st = session->setFront(front); !st) return base::Error{st.error()};
  if (const auto st = session->openTrace(); !st) return base::Error{st.error()};
  return std::unique_ptr<RunSession>(std::move(session));
}

RunBackend& simRunBackend() {
  static SimRunBackend backend;
  return backend;
}

}  // namespace autochroma::app
