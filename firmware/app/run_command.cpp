// `autochroma run --world W`: Algorithm 1 on a robot's HAL (the simulator by
// default) from the start pose to Done; the firmware writes the colour map and
// the models, and the backend adds its verdict (the simulator's: the map
// against ground truth and the hand-labelled baseline, issue 4). Prints a line
// at each state change with a progress bar of the colours learnt.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/data_path.hpp"
#include "app/learning_run.hpp"
#include "app/run_backend.hpp"
#include "app/run_hooks.hpp"
#include "app/run_output.hpp"
#include "app/run_record.hpp"
#include "app/run_state.hpp"
#include "app/run_telemetry.hpp"
#include "app/service_notify.hpp"
#include "app/stop_signal.hpp"
#include "robot/robot_file.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma run --world FILE [--robot FILE] [--hal NAME]
                      [--model gausshist|allgauss|allhist] [--seed N] [--out DIR]
                      [--max-time S] [--realtime] [--operate] [backend options]
                      [--telemetry URL [--telemetry-baud N] [--key-file F] [--params F]
                       [--sysid N]]
                      [--state-dir DIR [--fresh]]
                      [--record FILE [--record-compress]]

Runs Algorithm 1 (planned colour learning) on a robot's HAL in the world FILE
until every colour is learnt or given up. On the simulator (--hal sim, the
default where it is built in) time is simulated: a manual clock stepped one
camera frame at a time. Then the simulator judges the map: it segments the
world's test views with the learnt map and with a map built from ground
truth, and has the robot walk to the world's test points localising with each.

FILE is a world (worlds/lab.textproto, corridor1, corridor2, lab-repainted) or
one of the planning configurations in worlds/configs/, each a world with its
objects moved and a start pose chosen to be hard (its "why" says how); see
docs/worlds.md. A relative FILE not found from here is looked for in the
installed data directory and beside the binary.

Writes into DIR (default out/run): colormap.bin, models.textproto and
colormap-slices.png; on the simulator also report.json, report.md and
segmented.png (test views, original beside segmented).

  --robot FILE  a robot description (robots/*.textproto, docs/robot.md): its devices,
                telemetry and state directory; robots/sim-ers7.textproto is the simulated
                Aibo. Without it the robot is the simulator's
  --hal NAME    the backend: %s; --robot chooses it
  --realtime    pace the loop by the wall clock, as a real robot is paced by its camera
                (a real robot always is)
  --model       gausshist (default): Algorithm 2 picks Gaussian or histogram;
                allgauss / allhist: the paper's baselines
  --max-time S  stop learning after S seconds of robot time (default 900; with
                --operate, no limit)
  --operate     after learning, work on instead of stopping: patrol the world's test
                points localising with the map while a monitor checks each colour's
                health; a colour a change of light breaks is relearnt from where the
                robot stands (docs/map_health.md). What a robot in service does
  --telemetry URL  stream the run as MAVLink v2 (docs/telemetry.md): udp://HOST:PORT,
                serial:PATH?baud=N, pty, pty:PATH, file:PATH (raw, or .tlog);
                parameters persist in DIR/params.txt
  --telemetry-baud N  fit the stream to N baud (default 921600 for serial and pty,
                unthrottled for UDP and files); prints the link utilisation at the end
  --sysid N     the robot's MAVLink system id, 1..254 (default: the description's
                system_id, else 1); each robot on one ground station needs its own
  --key-file F  32-byte MAVLink signing key: commands and PARAM_SET must be signed
  --params F    the operator's parameter defaults (NAME=VALUE lines; the package's
                /etc/autochroma/params.txt), read first; DIR/params.txt, where each
                PARAM_SET is saved, overrides them
  --state-dir DIR  keep the learnt state in DIR (docs/state.md): each colour is
                saved as it is validated, and a run that finds a state there
                resumes from it; a damaged file is reported and set aside.
                With --robot it defaults to the description's state_dir
                (/var/lib/autochroma unless it says); without, none is kept
  --fresh       start over: remove the state in the state directory first
  --record FILE  log every HAL input and output, operator commands and the parameters
                to FILE (appended to if it is a log already), for `autochroma replay FILE`;
                about 3 MB per second of robot time at 208x160 (docs/record_replay.md)
  --record-compress  deflate the recorded frames (lossless): about half the size, for
                about 1.2 ms of CPU a frame
%s)";

std::string progressBar(int done, int total) {
  std::string bar = "[";
  for (int i = 0; i < total; ++i)
    bar += i < done ? '#' : '-';
  return bar + "] " + std::to_string(done) + "/" + std::to_string(total);
}

std::string backendNames() {
  std::string names;
  for (const RunBackend* b : builtInBackends())
    names += (names.empty() ? "" : ", ") + b->name();
  return names.empty() ? std::string("none in this build")
                       : names + " (default " + builtInBackends()[0]->name() + ")";
}

std::string helpText() {
  std::string backend_help;
  for (const RunBackend* b : builtInBackends())
    backend_help += b->help();
  const std::string names = backendNames();
  const int size = std::snprintf(nullptr, 0, kHelp, names.c_str(), backend_help.c_str());
  std::string text(static_cast<size_t>(size) + 1, '\0');
  std::snprintf(text.data(), text.size(), kHelp, names.c_str(), backend_help.c_str());
  text.pop_back();
  return text;
}

// The manager's WatchdogSec against the longest cycle the description
// allows: a period shorter than the loop may take kills a healthy robot.
void reportServiceWatchdog(const ServiceNotifier& service, const robot::Robot* description) {
  const double watchdog_s = static_cast<double>(service.watchdogUs()) * 1e-6;
  if (watchdog_s <= 0.0) {
    std::printf("service: supervised, no watchdog (WatchdogSec unset)\n");
    return;
  }
  std::printf("service: supervised, watchdog %.1f s\n", watchdog_s);
  if (description != nullptr && description->loop().watchdog_timeout_s() >= watchdog_s) {
    std::printf(
        "service: warning: WatchdogSec %.1f s is not above loop.watchdog_timeout_s %.1f s; a "
        "slow cycle will get the robot restarted\n",
        watchdog_s, description->loop().watchdog_timeout_s());
  }
}

}  // namespace

int runCommand(int argc, char** argv) {
  const auto started = std::chrono::steady_clock::now();
  ArgSpec spec{{"world", "robot", "hal", "model", "seed", "out", "max-time", "telemetry",
                "telemetry-baud", "key-file", "params", "state-dir", "record", "sysid"},
               {"realtime", "fresh", "record-compress", "operate"}};
  for (const RunBackend* b : builtInBackends()) {
    const ArgSpec own = b->options();
    spec.options.insert(own.options.begin(), own.options.end());
    spec.flags.insert(own.flags.begin(), own.flags.end());
  }
  const CommandLine cli("autochroma run", helpText());
  const auto fail = [&cli](const std::string& message, int code = 1) {
    return cli.fail(message, code);
  };
  int exit_code = 0;
  const auto parsed = cli.parse(argc, argv, spec, &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.get("world").empty()) return fail("needs --world FILE (see --help)", 2);
  const auto backends = builtInBackends();
  if (backends.empty()) return fail("this build has no HAL backend to run on", 2);
  // A description chooses the backend: the simulator plays it, or it is real.
  std::optional<robot::Robot> description;
  std::string default_hal = backends[0]->name();
  if (!args.get("robot").empty()) {
    auto loaded = robot_file::loadRobot(findDataFile(args.get("robot")));
    if (!loaded) return fail(loaded.error());
    description = std::move(loaded).value();
    default_hal = robot_file::simulated(*description)           ? "sim"
                  : robot_file::hardwareInTheLoop(*description) ? "hil"
                                                                : "robot";
    if (!args.get("hal").empty() && args.get("hal") != default_hal)
      return fail("--hal " + args.get("hal") + ": the robot description says " + default_hal, 2);
  }
  RunBackend* backend = nullptr;
  const std::string hal_name = args.get("hal", default_hal);
  if (hal_name == "robot" && !description)
    return fail("--hal robot: needs --robot FILE, the robot's description (docs/robot.md)", 2);
  for (RunBackend* b : backends)
    if (b->name() == hal_name) backend = b;
  if (backend == nullptr)
    return fail("--hal: no backend '" + hal_name + "' in this build (" + backendNames() + ")", 2);
  const std::string model_name = args.get("model", "gausshist");
  const auto policy = learning::parseModelPolicy(model_name);
  if (!policy) return fail("--model: " + policy.error(), 2);
  constexpr long long kNoLimit = std::numeric_limits<long long>::max();
  const auto seed = cli.intIn(args, "seed", 1, 0, kNoLimit);
  if (!seed) return fail(seed.error(), 2);
  const bool operate = args.has("operate");
  const auto max_time = cli.intIn(args, "max-time", operate ? kNoLimit : 900, 1, kNoLimit);
  if (!max_time) return fail(max_time.error(), 2);
  const auto world = planning::loadWorldOrConfig(findDataFile(args.get("world")));
  if (!world) return fail(world.error());
  const auto out_dir = cli.outDir(args, "out/run");
  if (!out_dir) return fail(out_dir.error());
  const std::string& out = out_dir.value();

  // Under systemd (Type=notify): READY=1 below, once the HAL is open and the
  // state loaded; WATCHDOG=1 from the loop. From a shell: nothing.
  ServiceNotifier service;
  RunOptions options;
  options.policy = policy.value();
  options.seed = static_cast<uint64_t>(seed.value());
  options.max_sim_time_s = static_cast<double>(max_time.value());
  options.operate = operate;
  options.on_state_change = [&service](const StateChange& s) {
    std::printf("%7.1f s  %-52s %-10s %s\n", s.sim_time_s, s.path.c_str(), s.color.c_str(),
                progressBar(s.learnt, s.total).c_str());
    std::fflush(stdout);
    service.status(s.path + " " + s.color + " " + progressBar(s.learnt, s.total));
  };
  options.on_health_change = [](const HealthChange& h) {
    if (h.relearning) {
      std::printf("%7.1f s  %s: relearning %s\n", h.sim_time_s,
                  h.by_operator ? "operator"
                  : h.retry     ? "trying again"
                  : h.global    ? "light changed everywhere"
                                : "light changed",
                  h.color.c_str());
    } else if (h.to == learning::ColorHealthState::kFailed ||
               h.from == learning::ColorHealthState::kFailed) {
      // Suspect comes and goes with the view; the telemetry shows it.
      std::printf("%7.1f s  map health: %s %s -> %s (share %.2f, baseline %.2f)\n", h.sim_time_s,
                  h.color.c_str(), learning::healthStateName(h.from),
                  learning::healthStateName(h.to), h.share, h.baseline_share);
    }
    std::fflush(stdout);
  };
  RunRequest request{world.value(), args, model_name, options.seed, out, started};
  request.robot = description ? &*description : nullptr;
  request.realtime = args.has("realtime") || (description && description->loop().realtime());
  auto session = backend->open(request);
  if (!session) return fail(session.error());
  session.value()->observe(options);
  std::unique_ptr<RunTelemetry> telemetry;
  // The command line overrides the description's telemetry.
  const robot::Telemetry from_robot = description ? description->telemetry() : robot::Telemetry{};
  const std::string url = args.get("telemetry", from_robot.url());
  if (!args.get("params").empty() && url.empty())
    return fail("--params: the parameters are the telemetry's; needs --telemetry URL", 2);
  // 255 is the ground station's by convention; 0 is broadcast.
  const auto sysid =
      cli.intIn(args, "sysid", description ? robot_file::systemId(*description) : 1, 1, 254);
  if (!sysid) return fail(sysid.error(), 2);
  if (!args.get("sysid").empty() && url.empty())
    return fail("--sysid: the system id is the telemetry's; needs --telemetry URL", 2);
  if (!url.empty()) {
    const std::string baud = from_robot.baud() > 0 ? std::to_string(from_robot.baud()) : "";
    auto opened = RunTelemetry::open(
        url, args.get("telemetry-baud", baud), args.get("key-file", from_robot.key_file()), out,
        static_cast<uint8_t>(sysid.value()),
        args.get("params").empty() ? "" : findDataFile(args.get("params")));
    if (!opened) return fail(opened.error(), 2);
    telemetry = std::move(opened).value();
    options.hook = telemetry.get();
    std::printf("%s\n", telemetry->banner().c_str());
  }
  std::printf("autochroma run: world %s, model %s, seed %lld\n", world.value().name().c_str(),
              model_name.c_str(), seed.value());
  const planning::WorldModel world_model = planning::toWorldModel(world.value());
  // A robot description keeps its state by default; the simulator alone, none.
  const auto state_choice =
      chooseStateDir(args, description ? robot_file::stateDir(*description) : "");
  if (!state_choice) return fail(state_choice.error(), 2);
  auto keeper = openRunState(state_choice.value(),
                             {world.value().name(), model_name, world_model.colors}, options);
  if (!keeper) return fail(keeper.error());
  RunHooks hooks;  // the state keeper last: its saved parameters win
  hooks.add(options.hook);
  hooks.add(keeper.value().get());
  options.hook = hooks.asHook();
  // Last: it records what the run reads, with every other hook inside it.
  std::unique_ptr<RunRecorder> recorder;
  if (!args.get("record").empty()) {
    auto opened = RunRecorder::open(
        {args.get("record"), world.value(), args.get("world"), model_name, session.value()->start(),
         hal_name, std::vector<std::string>(argv, argv + argc), args.has("record-compress")},
        options, session.value()->robot(), telemetry.get());
    if (!opened) return fail(opened.error());
    recorder = std::move(opened).value();
    options.hook = recorder->hook();
    std::printf("%s\n", recorder->banner().c_str());
  }
  // SIGINT and SIGTERM end the loop; the run then stops, saves and exits 0.
  StopSignal::install();
  options.stop = &StopSignal::flag();
  if (recorder) options.stop = recorder->stopFlag(options.stop);  // a recorded input too
  color_learning::ColorLearningParams params = learningParams(world.value(), options.policy);
  session.value()->configure(params);
  options.watchdog = [&service] { service.loopAlive(); };
  if (service.supervised()) reportServiceWatchdog(service, description ? &*description : nullptr);
  service.ready("learning the colours of " + world.value().name());
  const auto ran = runLearning(recorder ? recorder->robot() : session.value()->robot(), world_model,
                               session.value()->start(), params, options);
  if (recorder) std::printf("%s\n", recorder->finish().c_str());
  if (!ran) {
    service.stopping("failed: " + ran.error());
    return fail(ran.error());
  }
  const RunResult& run = ran.value();
  service.stopping(run.interrupted ? "stopped by a signal, saving" : "run over, saving");
  if (telemetry) std::printf("%s\n", telemetry->summary().c_str());
  if (keeper.value() && !keeper.value()->error().empty())
    return fail("the state directory is behind the run: " + keeper.value()->error());

  auto written = writeRunOutputs(out, world.value().name(), model_name, options.seed, run);
  if (!written) return fail(written.error());
  const auto judged = session.value()->finish(run);
  if (!judged) return fail(judged.error());
  std::vector<std::string> files = std::move(written).value();
  files.insert(files.end(), judged.value().begin(), judged.value().end());
  std::string names;
  for (const std::string& n : files)
    names += (names.empty() ? "" : ",") + n;
  std::printf("wrote %s/{%s}\n", out.c_str(), names.c_str());
  if (run.interrupted) {
    const double stop_ms = StopSignal::msSinceRequest();
    std::printf("autochroma run: stopped by signal %d; motion stopped and state saved in %.1f ms\n",
                StopSignal::signalNumber(), stop_ms);
  }
  return 0;
}

}  // namespace autochroma::app
