// `autochroma freespace-drive --world W`: a wheeled robot drives one route
// of the maze (issue 28, item 5). With --sensing camera it has no laser: it
// drives on what its omnidirectional camera sees through a free-space model
// that the laser robot sends it over a signed MAVLink link (--model-from), or
// that a file holds (--load-model). --sensing laser drives the same planner
// on the laser's grid; --sensing blind only has bumps.
#include <cstdio>
#include <limits>
#include <memory>
#include <optional>
#include <string>

#include "app/cli_args.hpp"
#include "app/data_path.hpp"
#include "app/fused_map_message.hpp"
#include "app/model_link.hpp"
#include "app/sim/freespace_drive_commands.hpp"
#include "app/sim/freespace_drive_picture.hpp"
#include "app/sim/freespace_drive_report.hpp"
#include "app/sim/model_wait.hpp"
#include "app/sim/plot_canvas.hpp"
#include "app/sim/sim_freespace_drive.hpp"
#include "app/stop_signal.hpp"
#include "base/atomic_file.hpp"
#include "freespace/model_file.hpp"
#include "linux/link_url.hpp"
#include "sim/scene.hpp"
#include "telemetry/streamer.hpp"
#include "vision/image_io.hpp"
#include "world/parse.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma freespace-drive --world FILE [--sensing camera|laser|blind]
                            [--model-from URL --signing-key FILE] [--load-model FILE]
                            [--model-timeout S] [--route N] [--legs N] [--seed N]
                            [--max-time S] [--telemetry URL] [--out DIR]

Issue 28: a wheeled robot drives one route of the maze's tour in its own
dead-reckoning frame, avoiding obstacles with a local planner (dynamic window
over a navigation function) on the map it builds as it goes. It never sees
its true pose or the world; the simulator counts its collisions and its
distance from the walls for the report.

  --sensing camera  (default) no laser: each omni frame's bird-eye view is
                classified by the free-space model and fused into a map
  --sensing laser   the same planner on the laser's occupancy grid
  --sensing blind   no map: straight at each waypoint by odometry, turned by bumps
  --model-from URL  receive the model from the laser robot (`autochroma
                freespace-share`) over MAVLink v2, e.g. udp://127.0.0.1:14600:
                the robot asks (COMMAND_LONG 512, signed) until it arrives as a
                signed FreeSpaceModel envelope; unsigned or badly signed frames
                are refused, a malformed model stops the run
  --signing-key FILE  the link's 32-byte key (both robots share it)
  --load-model FILE  the model from a file (freespace_model.bin) instead
  --model-timeout S  how long to wait for the model (default 120 s, wall)
  --route N     which route of the tour (default 0; see --legs)
  --legs N      legs per route when the tour is split (default 7)
  --seed N      the simulator's seed (default 1)
  --max-time S  robot seconds before giving up (default 400)
  --telemetry URL  stream the drive as MAVLink v2 (udp://HOST:PORT, file:PATH.tlog,
                ...): HEARTBEAT, and every 5 s of robot time the robot's fused
                map (FreeSpaceMap, odometry frame, with its pose) for autochroma-gs

Writes into DIR (default out/freespace-drive): report.json, report.md and
drive.png (the true and believed paths over the maze and the robot's map).
Exit status: 0 the route completed without a collision, 3 it did not (the
report says why), 1 an error, 2 a bad command line.
)";

}  // namespace

int freespaceDriveCommand(int argc, char** argv) {
  const CommandLine cli("autochroma freespace-drive", kHelp);
  int exit_code = 0;
  const auto parsed =
      cli.parse(argc, argv,
                {{"world", "sensing", "model-from", "signing-key", "load-model", "model-timeout",
                  "route", "legs", "seed", "max-time", "out", "telemetry"},
                 {}},
                &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.get("world").empty()) return cli.fail("needs --world FILE (see --help)", 2);
  const auto sensing = freespace::drive::parseSensing(args.get("sensing", "camera"));
  if (!sensing) return cli.fail("--sensing: " + sensing.error(), 2);
  constexpr long long kNoLimit = std::numeric_limits<long long>::max();
  const auto seed = cli.intIn(args, "seed", 1, 0, kNoLimit);
  const auto route_index = cli.intIn(args, "route", 0, 0, 1000);
  const auto legs = cli.intIn(args, "legs", 7, 1, 1000);
  const auto max_time = cli.intIn(args, "max-time", 400, 1, kNoLimit);
  const auto timeout = cli.intIn(args, "model-timeout", 120, 1, 86400);
  for (const auto* v : {&seed, &route_index, &legs, &max_time, &timeout})
    if (!*v) return cli.fail(v->error(), 2);
  const bool camera = sensing.value() == freespace::drive::Sensing::kCamera;
  const std::string from = args.get("model-from");
  const std::string file = args.get("load-model");
  if (camera && from.empty() == file.empty())
    return cli.fail("--sensing camera needs one of --model-from URL or --load-model FILE", 2);
  if (!camera && (!from.empty() || !file.empty()))
    return cli.fail(
        std::string("--sensing ") + freespace::drive::toString(sensing.value()) + " takes no model",
        2);
  const auto world = planning::loadWorld(findDataFile(args.get("world")));
  if (!world) return cli.fail(world.error());
  const auto routes = mazeRoutes(world.value(), static_cast<int>(legs.value()));
  if (!routes) return cli.fail(routes.error());
  if (route_index.value() >= static_cast<long long>(routes.value().size()))
    return cli.fail("--route " + std::to_string(route_index.value()) + ": the tour has only " +
                        std::to_string(routes.value().size()) + " routes of " +
                        std::to_string(legs.value()) + " legs",
                    2);
  const auto out_dir = cli.outDir(args, "out/freespace-drive");
  if (!out_dir) return cli.fail(out_dir.error());
  const auto log = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };

  // The model: from the laser robot over the signed link, or from a file.
  std::optional<freespace::FreeSpaceClassifier> model;
  std::string model_source;
  if (!file.empty()) {
    auto loaded = freespace::loadModel(file);
    if (!loaded) return cli.fail(loaded.error());
    model = std::move(loaded).value();
    model_source = file;
  } else if (camera) {
    auto opened = openSignedLink("--model-from", from, args.get("signing-key"));
    if (!opened) return cli.fail(opened.error(), 2);
    ModelClient client(*opened.value().link, opened.value().key, log);
    log("waiting for the free-space model from " + from);
    const bool got = pollUntil([&](int64_t now_us) { return client.poll(now_us); },
                               static_cast<double>(timeout.value()));
    log(client.summary());
    if (!got)
      return cli.fail("no signed free-space model from " + from + " within " +
                      std::to_string(timeout.value()) + " s");
    auto built = freespace::FreeSpaceClassifier::fromMessage(*client.model());
    if (!built) return cli.fail("refused the model from " + from + ": " + built.error());
    model = std::move(built).value();
    model_source = from + " (signed)";
    log("model loaded: it came from " + client.model()->world() + ", seed " +
        std::to_string(client.model()->seed()) + ", F " +
        std::to_string(client.model()->f_measure()));
  }

  DriveTrialSpec spec;
  spec.sensing = sensing.value();
  spec.seed = static_cast<uint64_t>(seed.value());
  spec.route = routes.value()[static_cast<size_t>(route_index.value())];
  spec.model = model ? &*model : nullptr;
  spec.max_time_s = static_cast<double>(max_time.value());
  spec.log = log;
  StopSignal::install();
  spec.should_stop = [] { return StopSignal::flag().load(); };
  // The camera robot's fused map for the ground station, every 5 s.
  // Telemetry keeps its own clock, set to the robot's each cycle: the
  // simulated robot (and its clock) is gone before the last flush.
  std::unique_ptr<hal::ByteLink> telemetry_link;
  hal::ManualClock telemetry_clock;
  std::unique_ptr<telemetry::Telemetry> telemetry;
  double next_map_s = 0.0;
  if (!args.get("telemetry").empty()) {
    auto opened = hal::linux_links::openByteLink(args.get("telemetry"));
    if (!opened) return cli.fail("--telemetry " + args.get("telemetry") + ": " + opened.error(), 2);
    telemetry_link = std::move(opened).value();
    telemetry = std::make_unique<telemetry::Telemetry>(*telemetry_link, telemetry_clock,
                                                       telemetry::TelemetryConfig{});
    spec.watch = [&](const freespace::drive::FreeSpaceDriver& d, const hal::Clock& clock) {
      telemetry_clock.advanceUs(clock.nowUs() - telemetry_clock.nowUs());
      const double now_s = clock.nowUs() * 1e-6;
      if (camera && d.stats().views_fused > 0 && now_s >= next_map_s) {
        next_map_s = now_s + 5.0;
        telemetry->publishFreeSpaceMap(wire::freeSpaceMapMessage(
            fusedMapGrid(d.fusedMap(), d.pose().x_m, d.pose().y_m, 160, 0.05, d.pose(),
                         static_cast<uint32_t>(d.stats().views_fused))));
      }
      telemetry->poll();
    };
  }
  auto trial = runDriveTrial(world.value(), spec);
  if (!trial) return cli.fail(trial.error());
  const DriveTrial& t = trial.value();
  const std::string& out = out_dir.value();
  const auto write = [](const std::string& path, const std::string& text) {
    return base::writeFileAtomically(
        path, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
  };
  if (auto s = write(out + "/report.json", driveTrialJson(t, model_source)); !s)
    return cli.fail(s.error());
  if (auto s = write(out + "/report.md", driveTrialMarkdown(t, model_source)); !s)
    return cli.fail(s.error());
  const auto scene = sim::buildScene(world.value());
  if (!scene) return cli.fail(scene.error());
  if (auto s = vision::writePng(drivePage(drivePicture(scene.value(), t, spec.route),
                                          "Drive trial in the world frame, 60 px a metre"),
                                out + "/drive.png");
      !s)
    return cli.fail(s.error());
  if (telemetry) {
    // The last map, then what is queued.
    if (camera && t.run.driver) {
      const auto& d = *t.run.driver;
      telemetry->publishFreeSpaceMap(wire::freeSpaceMapMessage(
          fusedMapGrid(d.fusedMap(), d.pose().x_m, d.pose().y_m, 160, 0.05, d.pose(),
                       static_cast<uint32_t>(d.stats().views_fused))));
    }
    telemetry->sendHeartbeatNow();
    for (int i = 0; i < 10000 && !telemetry->idle(); ++i)
      telemetry->poll();
  }
  log(driveTrialSummary(t));
  log("wrote " + out + "/report.json, report.md, drive.png");
  if (t.run.stopped) return 0;
  return t.run.completed && t.collisions == 0 ? 0 : 3;
}

}  // namespace autochroma::app
