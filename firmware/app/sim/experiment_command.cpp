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
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iterator>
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
        Also writes freespace-drive-seed1.png (paths and maps).
freespace-constancy  issue 28: maze-normal-lamp-colour (the lamps turn warmer
        half way round) and maze-normal x N seeds (101 on, default 5); trained
        on the first half, scored on the second: RGB, nRGB, HS, gray-world and
        white-patch (then RGB or nRGB), both classifiers, automatic and
        oracle. Also writes freespace-constancy.png.
Writes DIR (default out/experiments)/<experiment>.{md,csv} (freespace also
freespace-*.png) and <experiment>-runs.csv with one row per run.
--only-worlds, --variants (all_off, chroma_422, noise, shading, blur,
distortion, exposure, all_on) and --models (allgauss, allhist, gausshist)
keep only those; --max-time stops each learning run after S robot seconds
(default 900). Both are for cheaper runs, such as tests.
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

int table1(const ExperimentSetup& setup) {
  const std::string& worlds = setup.worlds;
  const std::string& out = setup.out;
  const int trials = setup.trials;
  std::vector<ExperimentJob> list;
  const char* names[] = {"lab", "corridor1", "corridor2"};
  const learning::ModelPolicy policies[] = {learning::ModelPolicy::kAllGauss,
                                            learning::ModelPolicy::kAllHist,
                                            learning::ModelPolicy::kGaussHist};
  for (const char* w : names) {
    for (learning::ModelPolicy p : policies) {
      for (int s = 1; s <= trials; ++s)
        list.push_back({.world_path = worlds + "/" + w + ".textproto",
                        .label = w,
                        .policy = p,
                        .seed = static_cast<uint64_t>(s),
                        .max_sim_time_s = setup.max_sim_time_s});
    }
  }
  const std::vector<ExperimentRow> rows = runAll(list, setup.jobs);
  const size_t failed = reportFailures(rows);
  if (failed == rows.size()) return 1;
  const auto [md, csv] = table1Tables({std::begin(names), std::end(names)},
                                      {std::begin(policies), std::end(policies)}, rows, trials);
  if (!writeAll({{out + "/table1.md", md},
                 {out + "/table1.csv", csv},
                 {out + "/table1-runs.csv", runsCsv(rows)}}))
    return 1;
  std::fputs(md.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

int table2(const ExperimentSetup& setup) {
  const std::string& worlds = setup.worlds;
  const std::string& out = setup.out;
  const int trials = setup.trials;
  std::vector<std::string> configs;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(worlds + "/configs", ec)) {
    if (e.path().extension() == ".textproto") configs.push_back(e.path().string());
  }
  if (ec || configs.empty()) {
    std::fprintf(stderr, "autochroma-lab experiment: %s/configs: no configurations found\n",
                 worlds.c_str());
    return 1;
  }
  std::sort(configs.begin(), configs.end());
  std::vector<ExperimentJob> list;
  for (const std::string& c : configs) {
    for (int s = 1; s <= trials; ++s) {
      list.push_back({.world_path = c,
                      .label = std::filesystem::path(c).stem().string(),
                      .policy = learning::ModelPolicy::kGaussHist,
                      .seed = static_cast<uint64_t>(s),
                      .localize = true,
                      .max_sim_time_s = setup.max_sim_time_s});
    }
  }
  const std::vector<ExperimentRow> rows = runAll(list, setup.jobs);
  const size_t failed = reportFailures(rows);
  if (failed == rows.size()) return 1;
  std::vector<std::string> names;
  for (const std::string& c : configs)
    names.push_back(std::filesystem::path(c).stem().string());
  const auto [md, csv] = table2Tables(names, rows, trials);
  if (!writeAll({{out + "/table2.md", md},
                 {out + "/table2.csv", csv},
                 {out + "/table2-runs.csv", runsCsv(rows)}}))
    return 1;
  std::fputs(md.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

}  // namespace

int experimentCommand(int argc, char** argv) {
  const CommandLine cli("autochroma-lab experiment", kHelp);
  int exit_code = 0;
  const auto parsed = cli.parse(argc, argv,
                                {{"out", "trials", "jobs", "worlds", "only-worlds", "variants",
                                  "models", "max-time", "watch", "constant-watch"},
                                 {}},
                                &exit_code);
  if (!parsed) return exit_code;
  const Args& args = *parsed;
  if (args.positional.empty()) {
    std::fputs(kHelp, stderr);
    return 2;
  }
  const std::string table = args.positional[0];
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
  const auto out_dir = cli.outDir(args, "out/experiments");
  if (!out_dir) return cli.fail(out_dir.error());
  ExperimentSetup setup;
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
    return freeSpaceExperiment(setup.worlds, setup.out, setup.trials, setup.jobs);
  if (table == "camera-ablation") return cameraAblationExperiment(setup);
  if (table == "generalisation") return generalisationExperiment(setup);
  return table == "table1" ? table1(setup) : table2(setup);
}

}  // namespace autochroma::app
