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
// freespace-drive-trials.csv (per trial) and freespace-drive-seed1.png (every
// route of seed 1, one row a route, one column a robot).
#include <algorithm>
#include <cstdio>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "app/memory_link.hpp"
#include "app/model_link.hpp"
#include "app/sim/experiment_runs.hpp"
#include "app/sim/freespace_drive_commands.hpp"
#include "app/sim/freespace_drive_picture.hpp"
#include "app/sim/freespace_drive_report.hpp"
#include "app/sim/plot_canvas.hpp"
#include "app/sim/sim_freespace_drive.hpp"
#include "app/sim/sim_freespace_run.hpp"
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

}  // namespace

int freespaceDriveExperiment(const ExperimentSetup& setup) {
  std::vector<std::string> worlds = setup.only_worlds;
  if (worlds.empty()) worlds = {"maze-normal"};
  if (worlds.size() != 1) {
    std::fprintf(stderr,
                 "autochroma-lab experiment freespace-drive: --only-worlds takes one maze\n");
    return 2;
  }
  const auto world = planning::loadWorld(setup.worlds + "/" + worlds.front() + ".textproto");
  if (!world) {
    std::fprintf(stderr, "autochroma-lab experiment freespace-drive: %s\n", world.error().c_str());
    return 1;
  }
  const auto routes = mazeRoutes(world.value(), kLegsPerRoute);
  if (!routes) {
    std::fprintf(stderr, "autochroma-lab experiment freespace-drive: %s\n", routes.error().c_str());
    return 1;
  }
  const auto seeds = static_cast<size_t>(setup.trials);
  std::mutex print;

  // The laser robot learns, once a seed.
  std::vector<Learnt> learnt(seeds);
  parallelFor(seeds, setup.jobs, [&](size_t i) {
    FreeSpaceRunOptions options;
    options.trainer = automaticTrainerSettings();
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

  // Every route by every robot, every seed.
  struct Job {
    size_t seed_index;
    size_t route;
    Sensing sensing;
  };
  std::vector<Job> jobs;
  for (size_t s = 0; s < seeds; ++s)
    for (size_t r = 0; r < routes.value().size(); ++r)
      for (Sensing k : kRobots)
        jobs.push_back({s, r, k});
  std::vector<std::optional<DriveTrial>> results(jobs.size());
  std::vector<std::string> errors(jobs.size());
  parallelFor(jobs.size(), setup.jobs, [&](size_t i) {
    const Job& job = jobs[i];
    const Learnt& l = learnt[job.seed_index];
    if (job.sensing == Sensing::kCamera && !l.model) {
      errors[i] = "no model for seed " + std::to_string(job.seed_index + 1);
      return;
    }
    DriveTrialSpec spec;
    spec.sensing = job.sensing;
    spec.seed = job.seed_index + 1;
    spec.route = routes.value()[job.route];
    spec.model = l.model ? &*l.model : nullptr;
    spec.max_time_s =
        std::min(setup.max_sim_time_s, 40.0 * static_cast<double>(spec.route.waypoints.size()));
    auto trial = runDriveTrial(world.value(), spec);
    const std::lock_guard<std::mutex> lock(print);
    if (!trial) {
      errors[i] = trial.error();
      std::printf("[%zu/%zu] error: %s\n", i + 1, jobs.size(), errors[i].c_str());
    } else {
      // Only seed 1's maps are drawn: the rest need not be kept.
      if (job.seed_index != 0) trial.value().run.driver.reset();
      std::printf("[%zu/%zu] %s\n", i + 1, jobs.size(), driveTrialSummary(trial.value()).c_str());
      results[i] = std::move(trial).value();
    }
    std::fflush(stdout);
  });

  std::vector<DriveTrial> trials;
  size_t failed = 0;
  for (size_t i = 0; i < jobs.size(); ++i) {
    if (results[i])
      trials.push_back(std::move(*results[i]));
    else
      ++failed;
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
  for (const Learnt& l : learnt)
    if (l.model) {
      mean_f += l.f;
      ++models;
    }
  char notes[2048];
  std::snprintf(
      notes, sizeof notes,
      "%s, seeds 1..%zu, %zu routes: the tour in parts of about %d legs (%.0f m of route in "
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
      "crate, from the simulator's truth, sampled every 50 ms. Time is robot time per route.%s\n",
      world.value().name().c_str(), seeds, routes.value().size(), kLegsPerRoute,
      routeMetres(routes.value()), models > 0 ? mean_f / models : 0.0, models,
      failed > 0 ? (" " + std::to_string(failed) + " trials failed to run.").c_str() : "");
  const DriveTables tables = driveTables(summaries, trials, notes);
  if (!writeAll({{setup.out + "/freespace-drive.md", tables.markdown},
                 {setup.out + "/freespace-drive.csv", tables.summary_csv},
                 {setup.out + "/freespace-drive-trials.csv", tables.trials_csv}}))
    return 1;

  // Seed 1's routes: a row a route, a column a robot.
  const auto scene = sim::buildScene(world.value());
  if (scene) {
    std::vector<std::vector<cv::Mat>> rows(routes.value().size());
    for (const DriveTrial& t : trials)
      if (t.seed == 1 && t.run.driver)
        rows[static_cast<size_t>(t.route)].push_back(
            drivePicture(scene.value(), t, routes.value()[static_cast<size_t>(t.route)], 50.0));
    if (auto s = vision::writePng(drivePage(tilePictures(rows), kSeedPictureTitle),
                                  setup.out + "/freespace-drive-seed1.png");
        !s)
      std::fprintf(stderr, "%s\n", s.error().c_str());
  }
  std::fputs(tables.markdown.c_str(), stdout);
  return failed > 0 ? 1 : 0;
}

}  // namespace autochroma::app
