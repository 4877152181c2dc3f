// `autochroma replay FILE`: runs the firmware's learning loop again on what
// `run --record FILE` recorded (docs/record_replay.md). Every HAL input is
// served from the log in order, every output is checked against it, and the
// run's end (time, frames, the colour map's SHA-256, the final state) must
// match. A recording of a simulated run is reproduced exactly; the first
// call that differs is reported with its record, byte offset and cycle.
#include <chrono>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/json_writer.hpp"
#include "app/learning_run.hpp"
#include "app/log_survey.hpp"
#include "app/record_messages.hpp"
#include "app/replay_hook.hpp"
#include "app/run_output.hpp"
#include "app/run_telemetry.hpp"
#include "app/state_line.hpp"
#include "log/replay_robot.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

namespace hl = hal_log;

constexpr const char* kHelp =
    R"(usage: autochroma replay FILE [--run N] [--out DIR]
                         [--telemetry URL [--telemetry-baud N] [--key-file F]]

Replays a sensor log written by `autochroma run --record FILE`: the same
firmware loop runs again, each HAL input (camera frames, odometry, joint
status, head angles, range scans, clock reads) is served from the log in the
order it was read, each output (walk, setHead, stop, the end of each cycle)
is checked against the log, and operator commands are applied where they
arrived. The world, model, seed, time limit and learning parameters come
from the log. Prints the state changes as `run` does, then whether the run
ended as recorded: its time, frames, final state and the colour map's
SHA-256. The first difference stops the replay with an error naming the
record, its chunk's byte offset and the cycle (exit code 1).

A log cut by a crash replays up to its last whole control cycle. A log may
hold several runs (run --record appends); --run picks one.

Writes into DIR (default out/replay): colormap.bin, models.textproto,
colormap-slices.png and report.json (the replay's outcome and both hashes).

  --run N       which run of the log (default 1)
  --telemetry URL  stream the replay to a ground station as `run` streams a live
                run (docs/telemetry.md); commands sent to a replay are refused
  --telemetry-baud N, --key-file F  as for `run`
)";

// A link that takes every byte and delivers none: telemetry with nowhere to
// go still applies recorded commands as the live run's did.
class DiscardLink final : public hal::ByteLink {
 public:
  size_t write(std::span<const uint8_t> bytes) override { return bytes.size(); }
  size_t read(std::span<uint8_t>) override { return 0; }
  bool isOpen() const override { return true; }
};

std::string seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", s);
  return text;
}

std::string surveyLine(const std::string& path, const LogSurvey& s) {
  char size[32];
  std::snprintf(size, sizeof size, "%.1f MB", static_cast<double>(s.bytes) / 1e6);
  std::string line = "replay: " + path + ": " + std::to_string(s.runs.size()) + " run" +
                     (s.runs.size() == 1 ? "" : "s") + ", " + std::to_string(s.records) +
                     " records in " + std::to_string(s.chunks) + " chunks (" + size + ")";
  return line + (s.stop_message.empty() ? ", ends cleanly" : "; stops at " + s.stop_message);
}

std::string reportJson(const std::string& path, int run_number, const RecordedRun& recorded,
                       const RunResult& run, uint64_t cycles, uint64_t records, uint64_t commands,
                       const std::string& sha, bool cut) {
  JsonWriter j;
  j.beginObject();
  j.key("log").value(path);
  j.key("run").value(static_cast<long long>(run_number));
  j.key("world").value(recorded.header.world_path());
  j.key("model").value(recorded.header.model());
  j.key("seed").value(static_cast<long long>(recorded.header.seed()));
  j.key("recorded_by").value(recorded.header.firmware_version());
  j.key("replayed_by").value(firmwareVersion());
  j.key("recording_cut").value(cut);
  j.key("cycles").value(static_cast<long long>(cycles));
  j.key("records").value(static_cast<long long>(records));
  j.key("commands").value(static_cast<long long>(commands));
  j.key("frames").value(static_cast<long long>(run.frames));
  j.key("finished").value(run.finished);
  j.key("sim_time_s").value(run.sim_time_s);
  j.key("wall_time_s").value(run.wall_time_s);
  int learnt = 0;
  for (const ColorOutcome& c : run.colors)
    learnt += c.valid ? 1 : 0;
  j.key("colors_learnt").value(static_cast<long long>(learnt));
  j.key("colormap_sha256").value(sha);
  j.key("recorded_colormap_sha256").value(recorded.has_end ? recorded.end.colormap_sha256() : "");
  j.key("identical").value(recorded.has_end && recorded.end.colormap_sha256() == sha);
  j.endObject();
  return j.str() + "\n";
}

}  // namespace

int replayCommand(int argc, char** argv) {
  const CommandLine cli("autochroma replay", kHelp);
  const ArgSpec spec{{"run", "out", "telemetry", "telemetry-baud", "key-file"}, {}};
  int exit_code = 0;
  const auto parsed = cli.parse(argc, argv, spec, &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.positional.size() != 1) return cli.fail("needs one FILE, the log (see --help)", 2);
  const std::string path = args.positional[0];
  const auto run_number = cli.intIn(args, "run", 1, 1, std::numeric_limits<int>::max());
  if (!run_number) return cli.fail(run_number.error(), 2);

  const auto survey = surveyLog(path);
  if (!survey) return cli.fail(survey.error());
  std::printf("%s\n", surveyLine(path, survey.value()).c_str());
  const auto& runs = survey.value().runs;
  if (runs.empty()) return cli.fail(path + ": holds no run");
  if (static_cast<size_t>(run_number.value()) > runs.size())
    return cli.fail("--run " + std::to_string(run_number.value()) + ": " + path + " holds " +
                        std::to_string(runs.size()) + " run(s)",
                    2);
  const RecordedRun& recorded = runs[static_cast<size_t>(run_number.value() - 1)];
  const record::RecordHeader& header = recorded.header;

  const auto world = planning::parseWorld(header.world_text(), path + ": the recorded world");
  if (!world) return cli.fail(world.error());
  const auto policy = learning::parseModelPolicy(header.model());
  if (!policy) return cli.fail(path + ": the recorded model: " + policy.error());
  const bool cut = !recorded.has_end;
  if (cut && recorded.cycles == 0)
    return cli.fail(path + ": run " + std::to_string(run_number.value()) +
                    " was cut before its first whole cycle: nothing to replay");
  const auto out_dir = cli.outDir(args, "out/replay");
  if (!out_dir) return cli.fail(out_dir.error());
  const std::string& out = out_dir.value();

  std::printf(
      "replay: run %lld: world %s, model %s, seed %llu, limit %s, recorded by autochroma %s"
      " on %s%s\n",
      run_number.value(), world.value().name().c_str(), header.model().c_str(),
      static_cast<unsigned long long>(header.seed()), seconds(header.max_time_s()).c_str(),
      header.firmware_version().c_str(), header.hal().c_str(),
      header.firmware_version() == firmwareVersion()
          ? ""
          : (std::string(" (this is ") + firmwareVersion() + ": it may diverge)").c_str());
  if (cut) {
    std::printf(
        "replay: run %lld has no end record (the recording was cut): replaying it to the end of "
        "its last whole cycle, %llu, and stopping there as a signal would\n",
        run_number.value(), static_cast<unsigned long long>(recorded.cycles));
  }

  // The log again, from just after the run's header.
  auto reader = hl::LogReader::open(path);
  if (!reader) return cli.fail(reader.error());
  hl::RecordPlace place;
  while (reader.value().next(&place) != nullptr && place.index < recorded.header_index) {
  }
  // A cut recording is served to the end of its last whole cycle.
  hl::ReplaySource source(std::move(reader).value(),
                          cut ? recorded.whole_cycles_end : recorded.end_index);
  RunOptions options;
  options.policy = policy.value();
  options.seed = header.seed();
  options.max_sim_time_s = header.max_time_s();
  if (const auto st = takeRestored(header, options); !st)
    return cli.fail(path + ": the recorded run's restored colours: " + st.error());
  if (!options.restored.empty())
    std::printf(
        "replay: run %lld resumed with %zu colours a state directory gave it, as recorded\n",
        run_number.value(), options.restored.size());
  // The recording's stop request, a divergence, or a cut recording's end
  // stop the loop as a signal would.
  options.stop = source.stopFlag();
  if (cut) source.endLikeAStop();
  hl::ReplayRobotHal robot(
      source, {header.has_camera(), header.has_range_sensor(), header.has_omni_camera()});

  std::unique_ptr<RunTelemetry> telemetry;
  if (!args.get("telemetry").empty()) {
    auto opened = RunTelemetry::open(args.get("telemetry"), args.get("telemetry-baud"),
                                     args.get("key-file"), out);
    if (!opened) return cli.fail(opened.error(), 2);
    telemetry = std::move(opened).value();
    std::printf("%s\n", telemetry->banner().c_str());
  } else if (recorded.commands > 0) {
    RunTelemetrySettings settings;
    settings.out_dir = out;
    auto opened = RunTelemetry::over(std::make_unique<DiscardLink>(), std::move(settings));
    if (!opened) return cli.fail(opened.error());
    telemetry = std::move(opened).value();
  }
  ReplayHook hook(source, robot.passiveClock(), telemetry.get(), recorded.has_end);
  options.hook = &hook;
  if (header.state_observer()) {
    options.on_state_change = [&source](const StateChange& s) {
      if (source.diverged()) return;  // what follows a divergence is not the run
      std::printf("%s\n", stateLine(s).c_str());
      std::fflush(stdout);
    };
  }
  if (header.frame_observer()) options.on_frame = [](const FrameTrace&) {};

  const planning::WorldModel model = planning::toWorldModel(world.value());
  const hal::Pose2D start{header.start_x_m(), header.start_y_m(), header.start_theta_rad()};
  const auto ran =
      runLearning(robot, model, start, learningParams(world.value(), options.policy), options);
  if (!ran) return cli.fail(path + ": " + ran.error());
  if (telemetry && !args.get("telemetry").empty())
    std::printf("%s\n", telemetry->summary().c_str());
  if (source.diverged()) return cli.fail(path + ": diverged at " + source.divergence());
  const RunResult& run = ran.value();

  auto written = writeRunOutputs(out, world.value().name(), header.model(), header.seed(), run);
  if (!written) return cli.fail(written.error());
  const std::string sha = colorMapSha256(*run.map);
  const std::string report =
      reportJson(path, static_cast<int>(run_number.value()), recorded, run, source.cycles(),
                 source.taken(), hook.commandsApplied(), sha, cut);
  if (const auto st = writeText(out + "/report.json", report); !st) return cli.fail(st.error());

  int learnt = 0;
  for (const ColorOutcome& c : run.colors)
    learnt += c.valid ? 1 : 0;
  std::printf(
      "replay: reproduced %llu cycles (%llu records, %llu commands); %s %d/%zu colours in "
      "%s robot time (%s wall)\n",
      static_cast<unsigned long long>(source.cycles()),
      static_cast<unsigned long long>(source.taken()),
      static_cast<unsigned long long>(hook.commandsApplied()),
      run.finished ? "learnt" : "stopped at", learnt, run.colors.size(),
      seconds(run.sim_time_s).c_str(), seconds(run.wall_time_s).c_str());
  if (cut) {
    std::printf("replay: colour map sha256 %s (the recording was cut, so it has none to match)\n",
                sha.c_str());
  } else {
    std::printf("replay: colour map sha256 %s, identical to the recording's\n", sha.c_str());
  }
  std::string names;
  for (const std::string& n : written.value())
    names += n + ",";
  std::printf("wrote %s/{%sreport.json}\n", out.c_str(), names.c_str());
  return 0;
}

}  // namespace autochroma::app
