#include "app/sim/freespace_constancy.hpp"

#include <cstdio>
#include <mutex>
#include <vector>

#include "app/sim/freespace_constancy_tables.hpp"
#include "app/sim/freespace_constancy_trial.hpp"
#include "vision/image_io.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr uint64_t kFirstSeed = 101;

}  // namespace

int freeSpaceConstancyExperiment(const ExperimentSetup& setup) {
  world::World worlds[2];
  const char* names[2] = {"maze-normal-lamp-colour", "maze-normal"};
  for (int i = 0; i < 2; ++i) {
    auto w = planning::loadWorld(setup.worlds + "/" + names[i] + ".textproto");
    if (!w) {
      std::fprintf(stderr, "autochroma-lab experiment freespace-constancy: %s\n",
                   w.error().c_str());
      return 1;
    }
    worlds[i] = std::move(w).value();
  }
  std::vector<ConstancyTrial> trials(static_cast<size_t>(setup.trials));
  std::mutex print;
  parallelFor(trials.size(), setup.jobs, [&](size_t i) {
    const uint64_t seed = kFirstSeed + i;
    trials[i] = runConstancyTrial(worlds[0], worlds[1], seed, i == 0);
    const ConstancyTrial& t = trials[i];
    const std::lock_guard<std::mutex> lock(print);
    if (t.changed.ok && t.control.ok) {
      std::printf(
          "[%zu/%zu] seed %llu: %d of %d training views as the control's, %d of %d test "
          "views changed\n",
          i + 1, trials.size(), static_cast<unsigned long long>(seed), t.train_same, t.train_total,
          t.test_changed, t.test_total);
    } else {
      std::printf("[%zu/%zu] seed %llu: error: %s\n", i + 1, trials.size(),
                  static_cast<unsigned long long>(seed),
                  (!t.changed.ok ? t.changed.error : t.control.error).c_str());
    }
    std::fflush(stdout);
  });
  size_t ok = 0;
  for (const ConstancyTrial& t : trials)
    ok += t.changed.ok && t.control.ok ? 1 : 0;
  if (ok == 0) {
    std::fprintf(stderr, "autochroma-lab experiment freespace-constancy: every trial failed\n");
    return 1;
  }
  const ConstancyTables tables = constancyTables(constancySettings(), trials);
  const std::string base = setup.out + "/freespace-constancy";
  if (!writeAll({{base + ".md", tables.md}, {base + ".csv", tables.csv}})) return 1;
  for (const ConstancyTrial& t : trials) {
    if (!t.picture) continue;
    if (auto s = vision::writePng(*t.picture, base + ".png"); !s) {
      std::fprintf(stderr, "autochroma-lab experiment freespace-constancy: %s\n",
                   s.error().c_str());
      return 1;
    }
  }
  std::fputs(tables.md.c_str(), stdout);
  std::printf("wrote %s.md, .csv and .png\n", base.c_str());
  return ok == trials.size() ? 0 : 1;
}

}  // namespace autochroma::app
