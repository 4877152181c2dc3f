// `autochroma-lab experiment freespace-drive` (issue 28, item 5): in the
// normal maze, over seeds 1..N, the laser robot learns free space and hands
// its model to a camera-only robot through the signed model protocol (over
// an in-memory link here; `freespace-share` and `freespace-drive` run it
// between two processes). Then every route of the tour is driven by three
// robots with the same base and planner:
//   camera  the received model on the omni camera, no laser;
//   laser   the laser's occupancy grid;
//   blind   no map: by odometry, stopped and turned by bumps.
// Writes freespace-drive.md, freespace-drive.csv (per robot),
// freespace-drive-trials.csv (per trial), freespace-drive-timings.csv (each
// trial's wall-clock time) and freespace-drive-seed1.png (every route of
// seed 1, one row a route, one column a robot). With --shard, the shard file
// and seed 1's panels beside it (freespace_drive_shard.hpp); `experiment
// merge` then writes the same files.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "app/memory_link.hpp"
#include "app/model_link.hpp"
#include "app/sim/experiment_row_plan.hpp"
#include "app/sim/experiment_runs.hpp"
#include "app/sim/freespace_constancy_shard.hpp"
#include "app/sim/freespace_drive_commands.hpp"
#include "app/sim/freespace_drive_picture.hpp"
#include "app/sim/freespace_drive_report.hpp"
#include "app/sim/freespace_drive_shard.hpp"
#include "app/sim/plot_canvas.hpp"
#include "app/sim/sim_freespace_drive.hpp"
#include "app/sim/sim_freespace_run.hpp"
#include "base/atomic_file.hpp"
#include "sim/scene.hpp"
#include "vision/image_io.hpp"
#include "world/parse.hpp"

namespace autochroma::app {
namespace {

using freespace::drive::Sensing;

constexpr Sensing kRobots[] = {Sensing::kCamera, Sensing::kLaser, Sensing::kBlind};
constexpr int kLegsPerRoute = 7;

// The key of the in-process link; two processes share a key file instead.
link::SecretKey experimentKey() {
  return link::keyFromPassphrase("autochroma experiment freespace-drive");
}

// The learnt model as the camera robot receives it: served, requested,
// verified and reassembled through the same protocol as between processes.
base::Expected<freespace::FreeSpaceClassifier> handOver(const models::FreeSpaceModel& model) {
  MemoryLinkPair pair;
  const link::SecretKey key = experimentKey();
  ModelServer server(pair.a(), key, nullptr);
  ModelClient client(pair.b(), key, nullptr);
  server.setModel(model);
  for (int i = 0; i < 16 && !client.poll(link::systemClockUnixUs()); ++i)
    server.poll(link::systemClockUnixUs());
  if (!client.model()) return base::Error{"the model did not come through the link"};
  return freespace::FreeSpaceClassifier::fromMessage(*client.model());
}

double routeMetres(const std::vector<MazeRoute>& routes) {
  double m = 0.0;
  for (const MazeRoute& r : routes)
    m += r.length_m;
  return m;
}

struct Learnt {
  std::optional<freespace::FreeSpaceClassifier> model;
  double f = 0.0;
  std::string error;
};

// Trial i of the plan: seeds x routes x kRobots, the robot fastest.
struct Job {
  size_t seed_index;
  size_t route;
  Sensing sensing;
};

std::vector<Job> planJobs(size_t seeds, size_t routes) {
  std::vector<Job> jobs;
  for (size_t s = 0; s < seeds; ++s)
    for (size_t r = 0; r < routes; ++r)
      for (Sensing k : kRobots)
        jobs.push_back({s, r, k});
  return jobs;
}

// The tables, the timings and the picture from every trial of the plan, in
// order: the unsharded run and the merge both end here. `panels[i]`: trial
// i's panel of the seed-1 picture, or empty.
int driveOutputs(const DrivePlan& plan, std::vector<DriveRecord>& records,
                 const std::vector<cv::Mat>& panels, const std::string& out) {
  std::vector<DriveTrial> trials;
  std::vector<std::vector<cv::Mat>> rows(static_cast<size_t>(plan.routes));
  size_t failed = 0;
  bool any_panel = false;
  // Each seed's learning as its first camera trial reports it.
  std::vector<int> learnt(static_cast<size_t>(plan.seeds), -1);
  std::vector<double> learnt_f(static_cast<size_t>(plan.seeds), 0.0);
  for (size_t i = 0; i < records.size(); ++i) {
    DriveRecord& r = records[i];
    const size_t s = static_cast<size_t>(r.trial.seed) - 1;
    if (r.trial.sensing == Sensing::kCamera && s < learnt.size() && learnt[s] < 0) {
      learnt[s] = r.learnt ? 1 : 0;
      learnt_f[s] = r.learnt_f;
    }
    if (!r.ok) {
      ++failed;
      continue;
    }
    if (!panels[i].empty()) {
      rows[static_cast<size_t>(r.trial.route)].push_back(panels[i]);
      any_panel = true;
    }
    trials.push_back(std::move(r.trial));
  }
  std::vector<DriveSummary> summaries;
  for (Sensing k : kRobots) {
    std::vector<const DriveTrial*> of;
    for (const DriveTrial& t : trials)
      if (t.sensing == k) of.push_back(&t);
    summaries.push_back(summarise(k, of));
  }
  double mean_f = 0.0;
  int models = 0;
  for (size_t s = 0; s < learnt.size(); ++s)
    if (learnt[s] == 1) {
      mean_f += learnt_f[s];
      ++models;
    }
  char notes[2048];
  std::snprintf(
      notes, sizeof notes,
      "%s, seeds 1..%d, %d routes: the tour in parts of about %d legs (%.0f m of route in "
      "all). The robot starts at the route's first point, facing the next, and is given the rest "
      "in its own dead-reckoning frame; "
      "three robots on the same base and planner. camera: no laser; the model the laser robot "
      "learnt (mean F against the laser %.3f over %d seeds) received through the signed model "
      "protocol, each omni frame classified and fused into a 4 cm grid. laser: the same planner on "
      "the laser's occupancy grid. blind: straight at each waypoint by odometry, backed off and "
      "turned by bumps. A route is completed when every waypoint is reached (within 0.3 m, by "
      "the robot's own odometry, or within 0.6 m where its own map says the body does not fit "
      "there: the number in brackets) before its time budget runs out. Visited is the truth: "
      "the true path passed within 0.5 m of the waypoint. A collision is a contact begun "
      "(the body stopped by a wall or crate). Clearance is the body's edge to the nearest wall or "
      "crate, from the simulator's truth, sampled every 50 ms. Time is robot time per route; "
      "wall-clock times are in freespace-drive-timings.csv.%s\n",
      plan.world.c_str(), plan.seeds, plan.routes, plan.legs_per_route, plan.route_m,
      models > 0 ? mean_f / models : 0.0, models,
      failed > 0 ? (" " + std::to_string(failed) + " trials failed to run.").c_str() : "");
  const DriveTables tables = driveTables(summaries, trials, notes);
  if (!writeAll({{out + "/freespace-drive.md", tables.markdown},
                 {out + "/freespace-drive.csv", tables.summary_csv},
                 {out + "/freespace-drive-trials.csv", tables.trials_csv},
                 {out + "/freespace-drive-timings.csv", driveTimingsCsv(trials)}}))
    return 1;
  // Seed 1's routes: a row a route, a column a robot.
  if (any_panel) {
    if (auto s = vision::writePng(drivePage(tilePictures(rows), kSeedPictureTitle),
                                  out + "/freespace-drive-seed1.png");
        !s)
      std::fprintf(stderr, "%s\n", s.error().c_str());
  }
  std::fputs(tables.markdown.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

}  // namespace

int freespaceDriveExperiment(const ExperimentSetup& setup) {
  std::vector<std::string> worlds = setup.only_worlds;
  if (worlds.empty()) worlds = {"maze-normal"};
  if (worlds.size() != 1) {
    std::fprintf(stderr,
                 "autochroma-lab experiment freespace-drive: --only-worlds takes one maze\n");
    return 2;
  }
  const std::string world_path = setup.worlds + "/" + worlds.front() + ".textproto";
  const auto world = planning::loadWorld(world_path);
  if (!world) {
    std::fprintf(stderr, "autochroma-lab experiment freespace-drive: %s\n", world.error().c_str());
    return 1;
  }
  const auto routes = mazeRoutes(world.value(), kLegsPerRoute);
  if (!routes) {
    std::fprintf(stderr, "autochroma-lab experiment freespace-drive: %s\n", routes.error().c_str());
    return 1;
  }
  DrivePlan plan;
  plan.seeds = setup.trials;
  plan.world = world.value().name();
  plan.max_time_s = setup.max_sim_time_s;
  plan.legs_per_route = kLegsPerRoute;
  plan.routes = static_cast<int>(routes.value().size());
  plan.route_m = routeMetres(routes.value());
  const auto seeds = static_cast<size_t>(setup.trials);
  const std::vector<Job> all = planJobs(seeds, routes.value().size());
  std::vector<size_t> chosen;
  for (size_t i = 0; i < all.size(); ++i)
    if (!setup.shard || inShard(i, *setup.shard)) chosen.push_back(i);
  std::mutex print;

  // The laser robot learns, once a seed, the seeds this run's camera trials
  // need (every seed unsharded).
  std::vector<bool> needed(seeds, false);
  bool draws = false;
  for (size_t i : chosen) {
    if (all[i].sensing == Sensing::kCamera) needed[all[i].seed_index] = true;
    if (all[i].seed_index == 0) draws = true;
  }
  std::vector<size_t> to_learn;
  for (size_t s = 0; s < seeds; ++s)
    if (needed[s]) to_learn.push_back(s);
  std::vector<Learnt> learnt(seeds);
  parallelFor(to_learn.size(), setup.jobs, [&](size_t k) {
    const size_t i = to_learn[k];
    FreeSpaceRunOptions options;
    options.trainer = freespace::everythingChosen();
    options.seed = i + 1;
    auto run = runFreeSpace(world.value(), options);
    Learnt& l = learnt[i];
    if (!run || !run.value().ok) {
      l.error = run ? run.value().error : run.error();
    } else {
      l.f = run.value().test_scores.laser.f();
      models::FreeSpaceModel message = run.value().classifier.toMessage();
      message.set_world(world.value().name());
      message.set_seed(options.seed);
      message.set_f_measure(l.f);
      auto received = handOver(message);
      if (received)
        l.model = std::move(received).value();
      else
        l.error = received.error();
    }
    const std::lock_guard<std::mutex> lock(print);
    std::printf("seed %zu: %s\n", i + 1,
                l.model
                    ? ("model learnt (F " + std::to_string(l.f) + ") and received, signed").c_str()
                    : ("no model: " + l.error).c_str());
    std::fflush(stdout);
  });

  // The picture's panels are drawn as each of seed 1's trials ends, so no
  // trial keeps its driver past its own end.
  std::optional<sim::Scene> scene;
  if (draws) {
    auto built = sim::buildScene(world.value());
    if (built) scene = std::move(built).value();
  }
  std::vector<DriveRecord> records(chosen.size());
  std::vector<cv::Mat> panels(chosen.size());
  parallelFor(chosen.size(), setup.jobs, [&](size_t k) {
    const Job& job = all[chosen[k]];
    const Learnt& l = learnt[job.seed_index];
    DriveRecord& record = records[k];
    record.trial.sensing = job.sensing;
    record.trial.seed = job.seed_index + 1;
    record.trial.route = static_cast<int>(job.route);
    if (job.sensing == Sensing::kCamera) {
      record.learnt = l.model.has_value();
      record.learnt_f = l.f;
      if (!l.model) {
        record.error = "no model for seed " + std::to_string(job.seed_index + 1);
        return;
      }
    }
    DriveTrialSpec spec;
    spec.sensing = job.sensing;
    spec.seed = job.seed_index + 1;
    spec.route = routes.value()[job.route];
    spec.model = job.sensing == Sensing::kCamera ? &*l.model : nullptr;
    spec.max_time_s =
        std::min(setup.max_sim_time_s, 40.0 * static_cast<double>(spec.route.waypoints.size()));
    auto trial = runDriveTrial(world.value(), spec);
    if (trial && scene && job.seed_index == 0 && trial.value().run.driver)
      panels[k] = drivePicture(*scene, trial.value(), spec.route, 50.0);
    const std::lock_guard<std::mutex> lock(print);
    if (!trial) {
      record.error = trial.error();
      std::printf("[%zu/%zu] error: %s\n", k + 1, chosen.size(), record.error.c_str());
    } else {
      trial.value().run.driver.reset();
      trial.value().true_path.clear();
      trial.value().true_path.shrink_to_fit();
      std::printf("[%zu/%zu] %s\n", k + 1, chosen.size(), driveTrialSummary(trial.value()).c_str());
      record.ok = true;
      record.trial = std::move(trial).value();
    }
    std::fflush(stdout);
  });
  if (!setup.shard) return driveOutputs(plan, records, panels, setup.out);

  // A shard: the records, and seed 1's panels beside them.
  const ShardSpec& shard = *setup.shard;
  const std::string name = shardFileName("freespace-drive", shard);
  size_t failed = 0;
  std::vector<std::pair<size_t, std::string>> lines;
  for (size_t k = 0; k < records.size(); ++k) {
    if (!records[k].ok) ++failed;
    if (!panels[k].empty()) {
      const std::string side =
          name.substr(0, name.size() - 4) + ".trial-" + std::to_string(chosen[k]) + ".ppm";
      const std::string bytes = panelPpm(panels[k]);
      if (auto s = base::writeFileAtomically(
              setup.out + "/" + side,
              std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()),
                                       bytes.size()));
          !s) {
        std::fprintf(stderr, "autochroma-lab experiment freespace-drive: %s\n", s.error().c_str());
        return 1;
      }
      records[k].picture = sideFileDescription(side, bytes);
    }
    lines.emplace_back(chosen[k], driveRecord(records[k]));
  }
  plan.world_digest = worldDigest(world_path);
  const std::string path = setup.out + "/" + name;
  if (!writeAll({{path, shardFileText("freespace-drive", drivePlanSettings(plan), shard, all.size(),
                                      lines)}}))
    return 1;
  std::printf("wrote %s: %zu of the plan's %zu trials (shard %d/%d)\n", path.c_str(),
              records.size(), all.size(), shard.index, shard.count);
  return failed > 0 ? 1 : 0;
}

int freespaceDriveMerge(const MergedShards& merged, const std::string& out) {
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "autochroma-lab experiment merge: %s\n", message.c_str());
    return 1;
  };
  const auto plan = drivePlanFromSettings(merged.settings);
  if (!plan) return fail(plan.error());
  if (merged.trials != plan.value().trials())
    return fail("the settings plan " + std::to_string(plan.value().trials()) +
                " trials, the shards' header says " + std::to_string(merged.trials));
  const std::vector<Job> jobs =
      planJobs(static_cast<size_t>(plan.value().seeds), static_cast<size_t>(plan.value().routes));
  std::vector<DriveRecord> records;
  std::vector<cv::Mat> panels;
  for (const ShardRecord& r : merged.records) {
    const std::string where = r.path + ":" + std::to_string(r.line) + ": ";
    auto record = parseDriveRecord(r.fields);
    if (!record) return fail(where + record.error());
    const Job& job = jobs[r.trial];
    const DriveTrial& got = record.value().trial;
    if (got.sensing != job.sensing || got.seed != job.seed_index + 1 ||
        got.route != static_cast<int>(job.route))
      return fail(where + "trial " + std::to_string(r.trial) + " is " +
                  freespace::drive::toString(job.sensing) + " seed " +
                  std::to_string(job.seed_index + 1) + " route " + std::to_string(job.route) +
                  " in the plan, but the record is " + freespace::drive::toString(got.sensing) +
                  " seed " + std::to_string(got.seed) + " route " + std::to_string(got.route));
    cv::Mat panel;
    if (!record.value().picture.empty()) {
      const std::string dir = std::filesystem::path(r.path).parent_path().string();
      const auto bytes = readSideFile(dir.empty() ? "." : dir, record.value().picture);
      if (!bytes) return fail(where + bytes.error());
      auto decoded = parsePanelPpm(bytes.value());
      if (!decoded) return fail(where + decoded.error());
      panel = std::move(decoded).value();
    }
    records.push_back(std::move(record).value());
    panels.push_back(std::move(panel));
  }
  std::printf("merged the shards of freespace-drive: %zu trials\n", records.size());
  return driveOutputs(plan.value(), records, panels, out);
}

}  // namespace autochroma::app
