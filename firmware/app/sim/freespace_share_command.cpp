// `autochroma freespace-share --world W --share-model URL`: the laser robot
// of issue 28, item 5. It learns free space as `autochroma freespace` does
// (or loads a model learnt before), and serves the model over a signed
// MAVLink link to camera-only robots that ask for it (app/model_link.hpp):
// while it is still learning it answers "not yet".
#include <cstdio>
#include <limits>
#include <optional>
#include <string>

#include "app/cli_args.hpp"
#include "app/data_path.hpp"
#include "app/model_link.hpp"
#include "app/sim/freespace_drive_commands.hpp"
#include "app/sim/model_wait.hpp"
#include "app/sim/sim_freespace_drive.hpp"
#include "app/sim/sim_freespace_run.hpp"
#include "app/stop_signal.hpp"
#include "freespace/model_file.hpp"
#include "world/parse.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma freespace-share --world FILE --share-model URL --signing-key FILE
                            [--load-model FILE] [--seed N] [--serve-for S] [--serve-count N]
                            [--out DIR]

Issue 28: the robot with the laser learns free space in the maze as
`autochroma freespace` does by default (every setting chosen by
cross-validation over its training views), and hands the model to camera-only
robots over MAVLink v2, every frame signed with the shared key.
A robot asks with COMMAND_LONG MAV_CMD_REQUEST_MESSAGE (512, param1 385);
it is answered COMMAND_ACK and the FreeSpaceModel as a telemetry Envelope in
TUNNEL chunks. Unsigned requests are DENIED; requests before the model is
learnt are TEMPORARILY_REJECTED.

  --share-model URL  where to serve: udp-listen://127.0.0.1:PORT (camera robots
                send to that port), or any link URL of --telemetry
  --signing-key FILE  the link's 32-byte key
  --load-model FILE  serve this model (freespace_model.bin) instead of learning
  --seed N      the learning run's seed (default 1)
  --serve-for S  stop serving after S seconds, wall clock (default 300)
  --serve-count N  stop after sending the model N times (default 0: no limit)
  --out DIR     where the learnt model is saved (default out/freespace-share)
)";

// Serves requests while the learning run drives: every control cycle.
class ServingHook final : public FreeSpaceRunHook {
 public:
  explicit ServingHook(ModelServer& server) : server_(server) {}
  void onStart(const hal::Clock& /*clock*/) override {}
  hsm::Observer* observer() override { return nullptr; }
  void onStep(const std::string& /*path*/, uint32_t /*id*/) override {
    server_.poll(link::systemClockUnixUs());
  }
  void onPublish(const freespace::FreeSpaceClassifier& /*c*/,
                 const std::vector<freespace::LabelledView>& /*views*/, const cv::Mat& /*valid*/,
                 double /*mpp*/) override {}
  void onEnd(const FreeSpaceRun& /*run*/) override {}

 private:
  ModelServer& server_;
};

}  // namespace

int freespaceShareCommand(int argc, char** argv) {
  const CommandLine cli("autochroma freespace-share", kHelp);
  int exit_code = 0;
  const auto parsed = cli.parse(argc, argv,
                                {{"world", "share-model", "signing-key", "load-model", "seed",
                                  "serve-for", "serve-count", "out"},
                                 {}},
                                &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.get("share-model").empty()) return cli.fail("needs --share-model URL (see --help)", 2);
  constexpr long long kNoLimit = std::numeric_limits<long long>::max();
  const auto seed = cli.intIn(args, "seed", 1, 0, kNoLimit);
  const auto serve_for = cli.intIn(args, "serve-for", 300, 1, 86400 * 365);
  const auto serve_count = cli.intIn(args, "serve-count", 0, 0, kNoLimit);
  for (const auto* v : {&seed, &serve_for, &serve_count})
    if (!*v) return cli.fail(v->error(), 2);
  const std::string file = args.get("load-model");
  if (file.empty() && args.get("world").empty())
    return cli.fail("needs --world FILE to learn in, or --load-model FILE", 2);
  auto opened = openSignedLink("--share-model", args.get("share-model"), args.get("signing-key"));
  if (!opened) return cli.fail(opened.error(), 2);
  const auto log = [](const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
  };
  ModelServer server(*opened.value().link, opened.value().key, log);
  log("serving the free-space model on " + args.get("share-model") +
      (opened.value().local_port != 0
           ? " (local port " + std::to_string(opened.value().local_port) + ")"
           : std::string()));

  models::FreeSpaceModel message;
  if (!file.empty()) {
    auto loaded = freespace::loadModel(file);
    if (!loaded) return cli.fail(loaded.error());
    message = loaded.value().toMessage();
  } else {
    const auto world = planning::loadWorld(findDataFile(args.get("world")));
    if (!world) return cli.fail(world.error());
    const auto out_dir = cli.outDir(args, "out/freespace-share");
    if (!out_dir) return cli.fail(out_dir.error());
    FreeSpaceRunOptions options;
    options.trainer = freespace::everythingChosen();
    options.seed = static_cast<uint64_t>(seed.value());
    ServingHook hook(server);
    options.hook = &hook;
    log("learning free space in " + world.value().name() + " with the laser");
    auto run = runFreeSpace(world.value(), options);
    if (!run) return cli.fail(run.error());
    if (!run.value().ok) return cli.fail("learning failed: " + run.value().error);
    message = run.value().classifier.toMessage();
    message.set_world(run.value().world);
    message.set_seed(options.seed);
    message.set_precision(run.value().test_scores.laser.precision());
    message.set_recall(run.value().test_scores.laser.recall());
    message.set_f_measure(run.value().test_scores.laser.f());
    if (auto saved = freespace::saveModel(message, out_dir.value() + "/freespace_model.bin");
        !saved)
      return cli.fail(saved.error());
    char line[160];
    std::snprintf(line, sizeof line,
                  "learnt: F %.3f against the laser on the test views (%.1f s wall)",
                  message.f_measure(), run.value().wall_time_s);
    log(line);
  }
  server.setModel(message);
  const uint64_t count = static_cast<uint64_t>(serve_count.value());
  pollUntil(
      [&](int64_t now_us) {
        server.poll(now_us);
        return count > 0 && server.stats().requests >= count;
      },
      static_cast<double>(serve_for.value()));
  log(server.summary());
  return 0;
}

}  // namespace autochroma::app
