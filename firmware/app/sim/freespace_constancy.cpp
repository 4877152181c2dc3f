#include "app/sim/freespace_constancy.hpp"

#include <cstdio>
#include <filesystem>
#include <mutex>
#include <span>
#include <vector>

#include "app/sim/experiment_row_plan.hpp"
#include "app/sim/freespace_constancy_shard.hpp"
#include "app/sim/freespace_constancy_tables.hpp"
#include "app/sim/freespace_constancy_trial.hpp"
#include "app/sim/freespace_shard.hpp"
#include "base/atomic_file.hpp"
#include "vision/image_io.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

constexpr uint64_t kFirstSeed = 101;
const std::vector<std::string> kWorldNames = {"maze-normal-lamp-colour", "maze-normal"};

// The tables and the picture from every trial of the plan, in order: the
// unsharded run and the merge both end here. `png`: the picture's bytes as a
// shard wrote them; else the trials' own picture is written.
int constancyOutputs(const std::vector<ConstancyTrial>& trials, const std::string& out,
                     const std::string* png) {
  size_t ok = 0;
  for (const ConstancyTrial& t : trials)
    ok += t.changed.ok && t.control.ok ? 1 : 0;
  if (ok == 0) {
    std::fprintf(stderr, "autochroma-lab experiment freespace-constancy: every trial failed\n");
    return 1;
  }
  const ConstancyTables tables = constancyTables(constancySettings(), trials);
  const std::string base = out + "/freespace-constancy";
  if (!writeAll({{base + ".md", tables.md}, {base + ".csv", tables.csv}})) return 1;
  if (png != nullptr) {
    if (auto s = base::writeFileAtomically(
            base + ".png",
            std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(png->data()), png->size()));
        !s) {
      std::fprintf(stderr, "autochroma-lab experiment freespace-constancy: %s\n",
                   s.error().c_str());
      return 1;
    }
  }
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

}  // namespace

int freeSpaceConstancyExperiment(const ExperimentSetup& setup) {
  world::World worlds[2];
  for (int i = 0; i < 2; ++i) {
    auto w = planning::loadWorld(setup.worlds + "/" + kWorldNames[static_cast<size_t>(i)] +
                                 ".textproto");
    if (!w) {
      std::fprintf(stderr, "autochroma-lab experiment freespace-constancy: %s\n",
                   w.error().c_str());
      return 1;
    }
    worlds[i] = std::move(w).value();
  }
  // Trial i is seed kFirstSeed + i; a shard runs those of its index modulo N.
  const auto planned = static_cast<size_t>(setup.trials);
  std::vector<size_t> chosen;
  for (size_t i = 0; i < planned; ++i)
    if (!setup.shard || inShard(i, *setup.shard)) chosen.push_back(i);
  std::vector<ConstancyTrial> trials(chosen.size());
  std::mutex print;
  parallelFor(trials.size(), setup.jobs, [&](size_t k) {
    const size_t i = chosen[k];
    const uint64_t seed = kFirstSeed + i;
    trials[k] = runConstancyTrial(worlds[0], worlds[1], seed, i == 0);
    const ConstancyTrial& t = trials[k];
    const std::lock_guard<std::mutex> lock(print);
    if (t.changed.ok && t.control.ok) {
      std::printf(
          "[%zu/%zu] seed %llu: %d of %d training views as the control's, %d of %d test "
          "views changed\n",
          k + 1, trials.size(), static_cast<unsigned long long>(seed), t.train_same, t.train_total,
          t.test_changed, t.test_total);
    } else {
      std::printf("[%zu/%zu] seed %llu: error: %s\n", k + 1, trials.size(),
                  static_cast<unsigned long long>(seed),
                  (!t.changed.ok ? t.changed.error : t.control.error).c_str());
    }
    std::fflush(stdout);
  });
  if (!setup.shard) return constancyOutputs(trials, setup.out, nullptr);

  const ShardSpec& shard = *setup.shard;
  std::vector<std::pair<size_t, std::string>> records;
  size_t ok = 0;
  for (size_t k = 0; k < trials.size(); ++k) {
    const ConstancyTrial& t = trials[k];
    ok += t.changed.ok && t.control.ok ? 1 : 0;
    std::string picture;
    if (t.picture) {
      // A side file beside the shard file: merge checks its size and CRC.
      std::string name = shardFileName("freespace-constancy", shard);
      name = name.substr(0, name.size() - 4) + ".png";
      const std::string path = setup.out + "/" + name;
      const auto written = vision::writePng(*t.picture, path);
      const auto bytes = written ? base::readFile(path)
                                 : base::Expected<std::string>(base::Error{written.error()});
      if (!bytes) {
        std::fprintf(stderr, "autochroma-lab experiment freespace-constancy: %s\n",
                     bytes.error().c_str());
        return 1;
      }
      picture = sideFileDescription(name, bytes.value());
    }
    records.emplace_back(chosen[k], constancyRecord(t, picture));
  }
  std::vector<std::string> digests;
  for (const std::string& w : kWorldNames)
    digests.push_back(worldDigest(setup.worlds + "/" + w + ".textproto"));
  const std::string path = setup.out + "/" + shardFileName("freespace-constancy", shard);
  if (!writeAll(
          {{path, shardFileText("freespace-constancy",
                                freeSpaceSettings(setup.trials, kFirstSeed, kWorldNames, digests),
                                shard, planned, records)}}))
    return 1;
  std::printf("wrote %s: %zu of the plan's %zu trials (shard %d/%d)\n", path.c_str(), trials.size(),
              planned, shard.index, shard.count);
  return ok == trials.size() ? 0 : 1;
}

int freeSpaceConstancyMerge(const MergedShards& merged, const std::string& out) {
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "autochroma-lab experiment merge: %s\n", message.c_str());
    return 1;
  };
  const auto planned = freeSpaceTrialsFromSettings(merged.settings, kFirstSeed, kWorldNames);
  if (!planned) return fail(planned.error());
  if (merged.trials != static_cast<size_t>(planned.value()))
    return fail("the settings plan " + std::to_string(planned.value()) +
                " trials, the shards' header says " + std::to_string(merged.trials));
  std::vector<ConstancyTrial> trials;
  std::string png;
  bool have_png = false;
  for (const ShardRecord& r : merged.records) {
    const std::string where = r.path + ":" + std::to_string(r.line) + ": ";
    auto record = parseConstancyRecord(r.fields);
    if (!record) return fail(where + record.error());
    if (record.value().trial.seed != kFirstSeed + r.trial)
      return fail(where + "trial " + std::to_string(r.trial) + " is seed " +
                  std::to_string(kFirstSeed + r.trial) + " in the plan, but the record is seed " +
                  std::to_string(record.value().trial.seed));
    if (!record.value().picture.empty()) {
      const std::string dir = std::filesystem::path(r.path).parent_path().string();
      auto bytes = readSideFile(dir.empty() ? "." : dir, record.value().picture);
      if (!bytes) return fail(where + bytes.error());
      png = std::move(bytes).value();
      have_png = true;
    }
    trials.push_back(std::move(record).value().trial);
  }
  std::printf("merged the shards of freespace-constancy: %zu trials\n", trials.size());
  return constancyOutputs(trials, out, have_png ? &png : nullptr);
}

}  // namespace autochroma::app
