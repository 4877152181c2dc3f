// `autochroma run --world W`: Algorithm 1 in the simulator from the world's
// start pose to Done, then the learnt map judged against ground truth and the
// hand-labelled baseline (issue 4). Prints a line at each state change with a
// progress bar of the colours learnt.
#include <google/protobuf/text_format.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/evaluation.hpp"
#include "app/learning_run.hpp"
#include "app/localization_test.hpp"
#include "app/run_report.hpp"
#include "app/run_telemetry.hpp"
#include "app/run_trace.hpp"
#include "vision/color_map_file.hpp"
#include "vision/image_io.hpp"
#include "vision/segmentation.hpp"
#include "vision/visualize.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma run --world FILE [--hal sim] [--model gausshist|allgauss|allhist]
                      [--seed N] [--out DIR] [--max-time S] [--skip-localization]
                      [--trace DIR [--trace-at S,...]] [--telemetry URL [--telemetry-baud N] [--key-file F]]

Runs Algorithm 1 (planned colour learning) on the simulator HAL in the world
FILE until every colour is learnt or given up, at simulated time (a manual
clock stepped one camera frame at a time). Then segments the world's test
views with the learnt map and with a map built from ground truth, and has the
robot walk to the world's test points localising with each map.

FILE is a world (worlds/lab.textproto, corridor1, corridor2, lab-repainted) or
one of the planning configurations in worlds/configs/, each a world with its
objects moved and a start pose chosen to be hard (its "why" says how); see
docs/worlds.md. `autochroma experiment table2` runs all of them.

Writes into DIR (default out/run): colormap.bin, models.textproto, report.json,
report.md, segmented.png (test views, original beside segmented) and
colormap-slices.png.

  --model       gausshist (default): Algorithm 2 picks Gaussian or histogram;
                allgauss / allhist: the paper's baselines
  --max-time S  stop learning after S simulated seconds (default 900)
  --skip-localization  leave out the localisation test (faster)
  --trace DIR   write DIR/trace.csv (state, poses and boxes every frame) and
                a PNG at every Valid() check and every colour given up
  --trace-at S,...  and a PNG at each of these simulated times (seconds)
  --telemetry URL  stream the run as MAVLink v2 (docs/telemetry.md): udp://HOST:PORT,
                serial:PATH?baud=N, pty, pty:PATH, file:PATH (raw, or .tlog);
                parameters persist in DIR/params.txt
  --telemetry-baud N  fit the stream to N baud (default 921600 for serial and pty,
                unthrottled for UDP and files); prints the link utilisation at the end
  --key-file F  32-byte MAVLink signing key: commands and PARAM_SET must be signed
)";

std::string progressBar(int done, int total) {
  std::string bar = "[";
  for (int i = 0; i < total; ++i)
    bar += i < done ? '#' : '-';
  return bar + "] " + std::to_string(done) + "/" + std::to_string(total);
}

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
  for (size_t r = 0; r < rows.size(); ++r) {
    const int y0 = static_cast<int>(r) * (rows[0].height + kGap);
    for (int y = 0; y < rows[r].height; ++y)
      std::copy_n(rows[r].at(0, y), rows[r].width * 3, out.at(0, y0 + y));
  }
  return out;
}

int fail(const std::string& message, int code = 1) {
  std::fprintf(stderr, "autochroma run: %s\n", message.c_str());
  return code;
}

}  // namespace

int runCommand(int argc, char** argv) {
  const auto wall0 = std::chrono::steady_clock::now();
  const auto parsed = parseArgs(argc, argv, 2,
                                {{"world", "hal", "model", "seed", "out", "max-time", "trace",
                                  "trace-at", "telemetry", "telemetry-baud", "key-file"},
                                 {"skip-localization"}});
  if (!parsed) return fail(parsed.error(), 2);
  const Args& args = parsed.value();
  if (args.has("help")) {
    std::fputs(kHelp, stdout);
    return 0;
  }
  if (args.get("world").empty()) return fail("needs --world FILE (see --help)", 2);
  if (args.get("hal", "sim") != "sim")
    return fail("--hal: only 'sim' is built in this binary, not '" + args.get("hal") + "'", 2);
  const std::string model_name = args.get("model", "gausshist");
  const auto policy = learning::parseModelPolicy(model_name);
  if (!policy) return fail("--model: " + policy.error(), 2);
  const auto seed = args.getInt("seed", 1);
  if (!seed || seed.value() < 0) return fail(seed ? "--seed must be >= 0" : seed.error(), 2);
  const auto max_time = args.getInt("max-time", 900);
  if (!max_time || max_time.value() < 1)
    return fail(max_time ? "--max-time must be >= 1" : max_time.error(), 2);
  const auto world = planning::loadWorldOrConfig(args.get("world"));
  if (!world) return fail(world.error());
  const std::string out = args.get("out", "out/run");
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) return fail(out + ": " + ec.message());

  RunOptions options;
  options.policy = policy.value();
  options.seed = static_cast<uint64_t>(seed.value());
  options.max_sim_time_s = static_cast<double>(max_time.value());
  options.on_state_change = [](const StateChange& s) {
    std::printf("%7.1f s  %-52s %-10s %s\n", s.sim_time_s, s.path.c_str(), s.color.c_str(),
                progressBar(s.learnt, s.total).c_str());
    std::fflush(stdout);
  };
  std::unique_ptr<RunTrace> trace;
  const planning::WorldModel world_model = planning::toWorldModel(world.value());
  if (!args.get("trace").empty()) {
    auto opened = RunTrace::open(args.get("trace"), world_model);
    if (!opened) return fail(opened.error());
    trace = std::move(opened).value();
    const auto times = args.getSeconds("trace-at");
    if (!times) return fail(times.error(), 2);
    trace->snapshotAt(times.value());
    options.on_frame = [&trace](const FrameTrace& f) { trace->onFrame(f); };
  }
  std::unique_ptr<RunTelemetry> telemetry;
  if (!args.get("telemetry").empty()) {
    auto opened = RunTelemetry::open(args.get("telemetry"), args.get("telemetry-baud"),
                                     args.get("key-file"), out);
    if (!opened) return fail(opened.error(), 2);
    telemetry = std::move(opened).value();
    options.hook = telemetry.get();
    std::printf("%s\n", telemetry->banner().c_str());
  }
  std::printf("autochroma run: world %s, model %s, seed %lld\n", world.value().name().c_str(),
              model_name.c_str(), seed.value());
  const RunResult run = runLearning(world.value(), options);
  if (telemetry) std::printf("%s\n", telemetry->summary().c_str());

  // Evaluation.
  const auto scene = sim::buildScene(world.value());
  if (!scene) return fail(scene.error());
  sim::Renderer renderer(scene.value(), planning::cameraIntrinsics(world.value()));
  const double lens = planning::cameraHeight(world.value());
  const std::vector<hal::Pose2D> views = testViews(world.value());
  RunReport report;
  report.world = world.value().name();
  report.model = model_name;
  report.seed = options.seed;
  report.run = &run;
  report.accuracy = segmentationAccuracy(*run.map, renderer, views, lens, options.seed + 1000);
  const auto baseline = groundTruthMap(world.value(), renderer, options.seed + 2000);
  report.baseline_accuracy =
      segmentationAccuracy(*baseline, renderer, views, lens, options.seed + 1000);
  report.localization_colors.assign(world.value().localization_colors().begin(),
                                    world.value().localization_colors().end());
  report.planning_success = planningSuccess(world.value(), run);
  if (!args.has("skip-localization")) {
    report.localization = localizationTest(world.value(), *run.map, run.true_pose,
                                           run.believed_pose, options.seed + 3000);
    report.baseline_localization = localizationTest(world.value(), *baseline, run.true_pose,
                                                    run.believed_pose, options.seed + 3000);
  }

  // Output.
  if (const auto saved = vision::saveColorMap(*run.map, out + "/colormap.bin"); !saved)
    return fail(saved.error());
  std::string models_text;
  google::protobuf::TextFormat::Printer printer;
  printer.SetUseShortRepeatedPrimitives(true);
  printer.PrintToString(modelsMessage(report), &models_text);
  if (const auto st = writeText(out + "/models.textproto", models_text); !st)
    return fail(st.error());
  const vision::RgbImage segmented = segmentedViews(*run.map, renderer, views, lens, 4);
  if (const auto st = vision::writePng(segmented, out + "/segmented.png"); !st)
    return fail(st.error());
  if (const auto st =
          vision::writePng(vision::colorMapSlices(*run.map), out + "/colormap-slices.png");
      !st)
    return fail(st.error());
  report.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  if (const auto st = writeText(out + "/report.json", reportJson(report)); !st)
    return fail(st.error());
  if (const auto st = writeText(out + "/report.md", reportMarkdown(report)); !st)
    return fail(st.error());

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
  if (report.localization.ran) {
    std::printf(
        "autochroma run: localisation error %.1f cm, %.1f cm, %.1f deg (ground-truth map "
        "%.1f cm, %.1f cm, %.1f deg)\n",
        report.localization.x_cm, report.localization.y_cm, report.localization.theta_deg,
        report.baseline_localization.x_cm, report.baseline_localization.y_cm,
        report.baseline_localization.theta_deg);
  }
  std::printf(
      "wrote %s/{colormap.bin,models.textproto,report.json,report.md,segmented.png,"
      "colormap-slices.png}\n",
      out.c_str());
  return 0;
}

}  // namespace autochroma::app
