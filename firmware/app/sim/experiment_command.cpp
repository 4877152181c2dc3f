// `autochroma-lab experiment table1|table2`: the paper's two tables, reproduced in
// the simulator (seed 000, Experimental Setup and Results).
//   table1: accuracy (mean ± sd over seeds) and storage of AllGauss, AllHist
//           and GaussHist in the lab and the two corridors.
//   table2: planning success and localisation error with the learnt map over
//           every planning configuration (worlds/configs) x trials: worst,
//           best and average rows.
//   camera-ablation, generalisation: camera_ablation_experiment.cpp and
//           generalisation_experiment.cpp.
// Runs are independent, so --jobs runs them on that many threads; each writes
// its own row, and the tables are put together at the end in a fixed order.
// --shard I/N runs one shard of the trials, and `experiment merge` builds the
// tables from the shards (experiment_shard.hpp, docs/experiments.md).
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <optional>
#include <string>
#include <vector>

#include "app/cli_args.hpp"
#include "app/commands.hpp"
#include "app/data_path.hpp"
#include "app/sim/experiment_runs.hpp"
#include "app/sim/experiment_tables.hpp"
#include "app/sim/freespace_constancy.hpp"
#include "app/sim/freespace_drive_commands.hpp"
#include "app/sim/freespace_experiment.hpp"

namespace autochroma::app {
namespace {

constexpr const char* kHelp =
    R"(usage: autochroma-lab experiment table1|table2|freespace|camera-ablation|generalisation|
                                  illumination|freespace-drive|freespace-constancy
           [--out DIR] [--trials N] [--jobs N] [--worlds DIR] [--only-worlds A,B]
           [--variants A,B] [--models A,B] [--max-time S] [--watch S] [--constant-watch S]
           [--shard I/N]
       autochroma-lab experiment merge DIR|FILE... [--out DIR]

table1  AllGauss, AllHist and GaussHist in lab, corridor1 and corridor2:
        accuracy as mean ± sd over N seeds (default 5), and storage.
table2  GaussHist over every planning configuration in DIR/configs (default
        worlds/configs) x N trials (default 10): planning success and
        localisation error with the learnt map; worst, best and average.
freespace  seed 001 in maze-normal and maze-colored x N runs (default 20),
        each with 14 training and 14 test views: both classifiers in RGB,
        normalised RGB and hue-saturation, swept over bins or components and
        log Θ; the paper's Tables 1 and 2 and heat maps of F.
camera-ablation  GaussHist in lab, corridor1 and corridor2 with the camera's
        defects all off, each alone and all on x N trials (default 5): the
        learnt and the ground-truth map's accuracy, colours learnt, planning
        success, and the difference to all off.
generalisation  AllGauss, AllHist and GaussHist in lab, corridor1 and
        corridor2 x N trials (default 5), learnt under the world's light and
        scored under it, dimmer (x0.6), warmer (4000 K against a camera
        balanced for ~5000 K) and both; the ground-truth map beside.
illumination  issue 27: learn under the world's light, work on, and start the
        world's lighting schedule 30 s after learning ends: lab-lamp-off,
        lab-dusk, lab-warm, lab-dim-slight, corridor1-lamp-off x N seeds
        (default 3); detection delay, accuracy before, just after and
        recovered against a ground-truth map under the new light, time to
        recover, colours relearnt against those that needed it, and the
        localisation error through the change. And lab, corridor1, corridor2
        under constant light for --constant-watch S (default 600) after
        learning: false alarms per hour. --watch S (default 180): work after
        the change ends. Also writes illumination.png (accuracy over time).
freespace-drive  issue 28: the laser robot learns free space in maze-normal
        and hands the model to a camera-only robot over the signed model
        link; every route of the tour is then driven by that robot, by the
        same robot with the laser, and blind (bumps only) x N seeds (default
        5): collisions, route completion, clearance from the walls, time.
        Also writes freespace-drive-seed1.png (paths and maps). A shard
        learns the seeds of its camera trials itself.
freespace-constancy  issue 28: maze-normal-lamp-colour (the lamps turn warmer
        half way round) and maze-normal x N seeds (101 on, default 5); trained
        on the first half, scored on the second: RGB, nRGB, HS, gray-world and
        white-patch (then RGB or nRGB), both classifiers, automatic and
        oracle. Also writes freespace-constancy.png.
Writes DIR (default out/experiments)/<experiment>.{md,csv} (freespace also
freespace-*.png) and <experiment>-runs.csv with one row per run.
--only-worlds, --variants (all_off, chroma_422, noise, shading, blur,
distortion, exposure, all_on) and --models (allgauss, allhist, gausshist)
keep only those; --max-time stops each learning run (freespace-drive: each
route's drive) after S robot seconds (default 900). Both are for cheaper
runs, such as tests. --only-worlds also filters table1's worlds and table2's
configurations, --models table1's models.
--shard I/N (every experiment): run the trials whose index modulo N is
I - 1, and write DIR/<experiment>.shard-I-of-N.txt instead of the tables
(freespace-constancy and freespace-drive also write their pictures' parts
beside it: keep them with the shard file). `merge` reads every shard file in
the DIRs (or the FILEs), checks that they are the N shards of one run, and
writes the tables and pictures, byte for byte those of the unsharded run;
wall-clock times go to <experiment>-timings.csv.
)";

// "a,b,c" as {"a", "b", "c"}; "" as none.
std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  size_t at = 0;
  while (at <= text.size() && !text.empty()) {
    const size_t comma = std::min(text.find(',', at), text.size());
    if (comma > at) items.push_back(text.substr(at, comma - at));
    at = comma + 1;
  }
  return items;
}

}  // namespace

int experimentCommand(int argc, char** argv) {
  const CommandLine cli("autochroma-lab experiment", kHelp);
  int exit_code = 0;
  const auto parsed = cli.parse(argc, argv,
                                {{"out", "trials", "jobs", "worlds", "only-worlds", "variants",
                                  "models", "max-time", "watch", "constant-watch", "shard"},
                                 {}},
                                &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.positional.empty()) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  const std::string table = args.positional[0];
  if (table == "merge") {
    for (const auto& [option, value] : args.options) {
      if (option == "out") continue;
      std::fprintf(stderr,
                   "autochroma-lab experiment merge: --%s: merge takes --out only (the shards "
                   "carry the rest)\n",
                   option.c_str());
      return 2;
    }
    if (args.positional.size() < 2) {
      std::fputs("autochroma-lab experiment merge: name the shard directories or files\n", stderr);
      return 2;
    }
    const auto out_dir = cli.outDir(args, "out/experiments");
    if (!out_dir) return cli.fail(out_dir.error());
    return mergeExperiment({args.positional.begin() + 1, args.positional.end()}, out_dir.value());
  }
  if (args.positional.size() > 1) {
    std::fprintf(stderr, "autochroma-lab experiment: one experiment at a time, not '%s'\n",
                 args.positional[1].c_str());
    return 2;
  }
  const std::string known[] = {
      "table1",         "table2",       "freespace",       "camera-ablation",
      "generalisation", "illumination", "freespace-drive", "freespace-constancy"};
  if (std::find(std::begin(known), std::end(known), table) == std::end(known)) {
    std::fprintf(stderr,
                 "autochroma-lab experiment: '%s' is not table1, table2, freespace, "
                 "camera-ablation, generalisation, illumination, freespace-drive or "
                 "freespace-constancy\n",
                 table.c_str());
    return 2;
  }
  const auto trials = args.getInt("trials", table == "table2"         ? 10
                                            : table == "freespace"    ? 20
                                            : table == "illumination" ? 3
                                                                      : 5);
  const auto jobs = args.getInt("jobs", 1);
  const auto max_time = args.getInt("max-time", 900);
  const auto watch = args.getInt("watch", 0);
  const auto constant_watch = args.getInt("constant-watch", 0);
  if (!watch || !constant_watch || watch.value() < 0 || constant_watch.value() < 0) {
    std::fprintf(stderr,
                 "autochroma-lab experiment: --watch and --constant-watch must be whole "
                 "seconds\n");
    return 2;
  }
  if (!trials || !jobs || trials.value() < 1 || trials.value() > 1000 || jobs.value() < 1 ||
      jobs.value() > 64) {
    std::fprintf(stderr, "autochroma-lab experiment: --trials must be 1..1000 and --jobs 1..64\n");
    return 2;
  }
  if (!max_time || max_time.value() < 1) {
    std::fprintf(stderr, "autochroma-lab experiment: --max-time must be a positive integer\n");
    return 2;
  }
  std::optional<ShardSpec> shard;
  if (args.options.count("shard") != 0) {
    const auto spec = parseShardSpec(args.get("shard"));
    if (!spec) {
      std::fprintf(stderr, "autochroma-lab experiment: --shard: %s\n", spec.error().c_str());
      return 2;
    }
    // Never silently the whole experiment on every machine.
    if (table != "table1" && table != "table2" && table != "camera-ablation" &&
        table != "generalisation" && table != "illumination" && table != "freespace" &&
        table != "freespace-constancy" && table != "freespace-drive") {
      std::fprintf(stderr,
                   "autochroma-lab experiment %s: --shard: this experiment cannot be sharded "
                   "yet\n",
                   table.c_str());
      return 2;
    }
    shard = spec.value();
  }
  const auto out_dir = cli.outDir(args, "out/experiments");
  if (!out_dir) return cli.fail(out_dir.error());
  ExperimentSetup setup;
  setup.shard = shard;
  setup.out = out_dir.value();
  setup.worlds = findDataFile(args.get("worlds", "worlds"));
  setup.trials = static_cast<int>(trials.value());
  setup.jobs = static_cast<int>(jobs.value());
  setup.only_worlds = splitList(args.get("only-worlds"));
  setup.variants = splitList(args.get("variants"));
  setup.models = splitList(args.get("models"));
  setup.max_sim_time_s = static_cast<double>(max_time.value());
  setup.watch_s = static_cast<double>(watch.value());
  setup.constant_watch_s = static_cast<double>(constant_watch.value());
  if (table == "illumination") return illuminationExperiment(setup);
  if (table == "freespace-drive") return freespaceDriveExperiment(setup);
  if (table == "freespace-constancy") return freeSpaceConstancyExperiment(setup);
  if (table == "freespace")
    return freeSpaceExperiment(setup.worlds, setup.out, setup.trials, setup.jobs, setup.shard);
  if (table == "camera-ablation") return cameraAblationExperiment(setup);
  if (table == "generalisation") return generalisationExperiment(setup);
  return rowExperiment(table, setup);
}

}  // namespace autochroma::app
