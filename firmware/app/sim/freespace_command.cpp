// `autochroma freespace --world W`: seed 001 on the simulator HAL. The
// wheeled robot drives the maze's route, labels bird-eye views from its laser,
// trains the histogram or GMM classifier on the free pixels, validates it on
// views from elsewhere, and publishes it; `--load-model` instead runs a
// camera-only robot on a model learnt before.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/data_path.hpp"
#include "app/freespace_telemetry.hpp"
#include "app/sim/freespace_pictures.hpp"
#include "app/sim/freespace_report.hpp"
#include "app/sim/sim_freespace_run.hpp"
#include "freespace/model_file.hpp"
#include "robot/robot_file.hpp"
#include "vision/image_io.hpp"
#include "vision/picture_labels.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma freespace --world FILE [--classifier auto|hist|gmm] [--space auto|rgb|nrgb|hs]
                            [--bins N] [--components K] [--theta T] [--folds N]
                            [--obstacle-model] [--seed N] [--out DIR] [--load-model FILE]
                            [--telemetry URL] [--robot FILE] [--no-scan-matching]
                            [--compare-dead-reckoning]

Seed 001 (free space in a bird-eye view) on the simulator HAL. The wheeled
robot drives the world's route with its omnidirectional camera and laser,
keeps bird-eye views along the way, labels them from the laser's occupancy
grid, trains a colour classifier on the free pixels of the first half of the
drive and scores it on views from the second half (precision, recall, F).

Whatever is left at auto or 0 (the defaults) is chosen by cross-validation
over the training views, in folds that are stretches of the route: the
setting of highest mean F on the views held out wins. The test views are
never looked at. Any value given is kept.

  --classifier  auto (default), hist (eqs. 4-5) or gmm (eqs. 6-7)
  --space       auto (default), rgb, nrgb (eq. 8) or hs (HSV hue-saturation); grayworld or
                whitepatch: each view colour-corrected, then rgb (grayworld-nrgb: then nrgb)
  --bins N      histogram bins per channel, 1..256; 0 (default): chosen
  --components K  GMM components, 1..16; 0 (default): chosen
  --theta T     the threshold of eqs. 5 and 7, in (0, 1]; 0 (default): chosen
  --folds N     cross-validation folds (default 7), at least 2
  --obstacle-model  also learn the obstacles' colours: (free, obstacle, unknown)
  --load-model FILE  a camera-only robot: no training, score FILE's model
  --seed N      (default 1)
  --no-scan-matching  place the scans and views by dead reckoning alone
  --compare-dead-reckoning  also label every view from dead reckoning alone and
                score those labels against the truth (dead_reckoning_labels_vs_truth)
  --robot FILE  hardware in the loop: a description with a hil section
                (robots/hil-turtlebot3.textproto). The wheels and the laser go
                through the real Dynamixel and SCIP 2.0 drivers over ptys to
                emulators in the maze, and the labels come from the SCIP 2.0
                scans of the description's laser at its mount
  --telemetry URL  stream the run as MAVLink v2 (udp://HOST:PORT, pty, file:PATH[.tlog],
                serial:PATH?baud=N): state, transitions, and the model and a
                free-space map when they are published. It serves the robot's
                parameters, saved in DIR/params.txt: FS_HIST_BINS, FS_GMM_COMP
                and FS_THETA are --bins, --components and --theta, which a
                params.txt overrides; a PARAM_SET trains the next run

Writes into DIR (default out/freespace): report.json, report.md (with the
settings chosen and how each cross-validated), freespace_model.bin (what a
camera-only robot loads), omni.png (the last omni frame), and views.png (test
views: bird-eye | laser labels | classified | ground truth).
)";

base::Expected<freespace::TrainerSettings> trainerSettings(const Args& args) {
  // Everything chosen unless the command line fixes it.
  freespace::TrainerSettings s = freespace::everythingChosen();
  const std::string kind = args.get("classifier", "auto");
  s.choose_kind = kind == "auto";
  if (!s.choose_kind) {
    auto parsed = freespace::parseClassifierKind(kind);
    if (!parsed) return base::Error{"--classifier: '" + kind + "' is not auto, hist or gmm"};
    s.kind = parsed.value();
  }
  const std::string space = args.get("space", "auto");
  s.choose_space = space == "auto";
  if (!s.choose_space) {
    auto parsed = freespace::parseSpaceChoice(space);
    if (!parsed) return base::Error{"--" + parsed.error()};
    s.space = parsed.value().space;
    s.constancy = parsed.value().constancy;  // colour constancy before the space (issue 28)
  }
  auto bins = args.getInt("bins", 0);
  if (!bins) return base::Error{bins.error()};
  if (bins.value() < 0 || bins.value() > 256)
    return base::Error{"--bins must be in 1..256, or 0 to choose"};
  s.bins = static_cast<int>(bins.value());
  auto k = args.getInt("components", 0);
  if (!k) return base::Error{k.error()};
  if (k.value() < 0 || k.value() > freespace::kMaxComponents)
    return base::Error{"--components must be in 1..16, or 0 to choose"};
  s.components = static_cast<int>(k.value());
  const std::string theta = args.get("theta", "0");
  char* end = nullptr;
  s.theta = std::strtod(theta.c_str(), &end);
  if (end == theta.c_str() || *end != '\0' || !(s.theta >= 0.0 && s.theta <= 1.0))
    return base::Error{"--theta: '" + theta + "' is not a number in [0, 1] (0 chooses)"};
  auto folds = args.getInt("folds", s.folds);
  if (!folds) return base::Error{folds.error()};
  if (folds.value() < 2 || folds.value() > 1000) return base::Error{"--folds must be in 2..1000"};
  s.folds = static_cast<int>(folds.value());
  s.obstacle_model = args.has("obstacle-model");
  return s;
}

}  // namespace

int freespaceCommand(int argc, char** argv) {
  const CommandLine cli("autochroma freespace", kHelp);
  const auto fail = [&cli](const std::string& message, int code = 1) {
    return cli.fail(message, code);
  };
  int exit_code = 0;
  const auto parsed =
      cli.parse(argc, argv,
                {{"world", "classifier", "space", "bins", "components", "theta", "folds", "seed",
                  "out", "load-model", "max-time", "telemetry", "robot"},
                 {"obstacle-model", "no-scan-matching", "compare-dead-reckoning"}},
                &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.get("world").empty()) return fail("needs --world FILE (see --help)", 2);
  const auto settings = trainerSettings(args);
  if (!settings) return fail(settings.error(), 2);
  constexpr long long kNoLimit = std::numeric_limits<long long>::max();
  const auto seed = cli.intIn(args, "seed", 1, 0, kNoLimit);
  if (!seed) return fail(seed.error(), 2);
  const auto max_time = cli.intIn(args, "max-time", 900, 1, kNoLimit);
  if (!max_time) return fail(max_time.error(), 2);
  const auto world = planning::loadWorld(findDataFile(args.get("world")));
  if (!world) return fail(world.error());
  std::optional<models::FreeSpaceModel> loaded;
  if (!args.get("load-model").empty()) {
    // Checked in full (the classifier built) before the run starts.
    auto model = freespace::loadModel(args.get("load-model"));
    if (!model) return fail(model.error());
    loaded = model.value().toMessage();
  }
  const auto out_dir = cli.outDir(args, "out/freespace");
  if (!out_dir) return fail(out_dir.error());
  const std::string& out = out_dir.value();

  FreeSpaceRunOptions options;
  options.model = loaded;
  options.trainer = settings.value();
  options.seed = static_cast<uint64_t>(seed.value());
  options.max_time_s = static_cast<double>(max_time.value());
  options.scan_matching = !args.has("no-scan-matching");
  options.compare_dead_reckoning = args.has("compare-dead-reckoning");
  options.log = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  std::unique_ptr<FreeSpaceTelemetry> telemetry;
  if (!args.get("telemetry").empty()) {
    auto opened = FreeSpaceTelemetry::open(args.get("telemetry"), out);
    if (!opened) return fail(opened.error());
    telemetry = std::move(opened).value();
    options.hook = telemetry.get();
  }
  std::optional<robot::Robot> hil;
  if (!args.get("robot").empty()) {
    auto loaded_robot = robot_file::loadRobot(findDataFile(args.get("robot")));
    if (!loaded_robot) return fail(loaded_robot.error());
    if (!robot_file::hardwareInTheLoop(loaded_robot.value()))
      return fail("--robot " + args.get("robot") +
                      ": freespace runs in a simulated maze, so it takes a description with a hil "
                      "section (its drivers and emulated devices), such as "
                      "robots/hil-turtlebot3.textproto",
                  2);
    hil = std::move(loaded_robot).value();
  }
  auto run = runFreeSpace(world.value(), options, hil ? &*hil : nullptr);
  if (!run) return fail(run.error());
  FreeSpaceRun& r = run.value();
  if (r.classifier.trained() && !loaded) {
    models::FreeSpaceModel message = r.classifier.toMessage();
    message.set_world(r.world);
    message.set_seed(options.seed);
    message.set_precision(r.test_scores.laser.precision());
    message.set_recall(r.test_scores.laser.recall());
    message.set_f_measure(r.test_scores.laser.f());
    auto saved = freespace::saveModel(message, out + "/freespace_model.bin");
    if (!saved) return fail(saved.error());
  }
  vision::PictureLabels omni_labels;
  omni_labels.title = r.world + ": the omnidirectional camera's last frame";
  if (auto s = vision::writePng(
          vision::labelled(vision::frameToRgb(r.last_omni.view()), omni_labels), out + "/omni.png");
      !s)
    return fail(s.error());
  vision::PictureLabels views_labels;
  views_labels.title = r.world + ": test views";
  views_labels.notes = {
      "laser errors: red = labelled free on an obstacle, blue = labelled obstacle on the floor"};
  views_labels.legend = {{{{255, 255, 255}}, "free"},
                         {{{0, 0, 0}}, "obstacle"},
                         {{{128, 128, 128}}, "unknown"},
                         {{{230, 200, 0}}, "the robot's own pixels"},
                         {{{60, 200, 60}}, "classified free (green tint)"},
                         {{{200, 60, 60}}, "classified obstacle (red tint)"}};
  views_labels.frame = false;
  if (auto s = vision::writePng(
          vision::labelled(testViewsPicture(r.test, r.classifier, r.valid, 3), views_labels),
          out + "/views.png");
      !s)
    return fail(s.error());
  if (auto s = writeFreeSpaceReport(r, options, loaded.has_value(), out); !s)
    return fail(s.error());
  std::printf("%s: %s after %.1f s simulated (%.1f s wall), %.1f m driven, %.1f s stalled\n",
              r.world.c_str(), r.final_state.c_str(), r.sim_time_s, r.wall_time_s, r.travelled_m,
              r.stalled_s);
  std::printf("test views vs laser: precision %.3f recall %.3f F %.3f   vs truth: F %.3f\n",
              r.test_scores.laser.precision(), r.test_scores.laser.recall(),
              r.test_scores.laser.f(), r.test_scores.truth.f());
  if (telemetry) std::printf("%s\n", telemetry->summary().c_str());
  std::printf("wrote %s/report.json, report.md, views.png, omni.png\n", out.c_str());
  return r.ok || loaded ? 0 : 1;
}

}  // namespace autochroma::app
