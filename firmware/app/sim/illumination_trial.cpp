#include "app/sim/illumination_trial.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <memory>
#include <optional>

#include "app/learning_run.hpp"
#include "app/sim/evaluation.hpp"
#include "app/sim/sim_learning_run.hpp"
#include "color_learning/color_learning_machine.hpp"
#include "sim/lighting_schedule.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

// Scores maps on the world's test views under the light of any moment, with
// one scene: the renderer is relit, not rebuilt.
class LitScorer {
 public:
  LitScorer(const world::World& world, const sim::Scene& scene)
      : world_(world),
        renderer_(scene, planning::cameraIntrinsics(world)),
        views_(testViews(world)),
        lens_m_(planning::cameraHeight(world)) {}

  std::vector<AccuracyResult> score(std::span<const vision::ColorMap* const> maps, double t_s,
                                    uint64_t seed) {
    renderer_.setLighting(sim::lightingStateAt(world_, t_s));
    return segmentationAccuracies(maps, renderer_, views_, lens_m_, seed);
  }
  // The hand-labelled baseline built and scored under the light at t_s.
  double groundTruth(double t_s, uint64_t seed) {
    renderer_.setLighting(sim::lightingStateAt(world_, t_s));
    const auto map = groundTruthMap(world_, renderer_, seed + 2000);
    return segmentationAccuracy(*map, renderer_, views_, lens_m_, seed).accuracy;
  }

 private:
  const world::World& world_;
  sim::Renderer renderer_;
  std::vector<hal::Pose2D> views_;
  double lens_m_;
};

// When the last change of the schedule is over, its ramp included.
double scheduleEnd(const world::World& w) {
  double end = 0.0;
  for (const world::LightingEvent& e : w.sim().lighting_schedule())
    end = std::max(end, e.at_s() + e.ramp_s());
  return end;
}

std::vector<double> recalls(const AccuracyResult& r, size_t colors) {
  std::vector<double> out;
  for (size_t c = 0; c < colors; ++c)
    out.push_back(r.truthPixels(static_cast<int>(c)) > 0 ? r.recall(static_cast<int>(c)) : -1.0);
  return out;
}

}  // namespace

IlluminationTrial runIlluminationTrial(const IlluminationJob& job) {
  const auto wall_start = std::chrono::steady_clock::now();
  IlluminationTrial trial;
  trial.job = job;
  const auto loaded = planning::loadWorldOrConfig(job.world_path);
  if (!loaded) {
    trial.error = loaded.error();
    return trial;
  }
  // The robot learns under the world's own light: the schedule starts later.
  world::World base = loaded.value();
  base.mutable_sim()->clear_lighting_schedule();
  world::World lit = job.changing ? loaded.value() : base;
  const bool changing = job.changing && lit.sim().lighting_schedule_size() > 0;
  trial.colors.assign(base.colors().begin(), base.colors().end());
  const auto scene = sim::buildScene(base);
  if (!scene) {
    trial.error = scene.error();
    return trial;
  }
  auto built = buildSimRobot(base, job.seed);
  if (!built) {
    trial.error = built.error();
    return trial;
  }
  sim::LeggedRobotHal& robot = *built.value();
  std::optional<LitScorer> scorer;  // over `lit`, once its schedule is placed

  std::atomic<bool> stop{false};
  std::unique_ptr<vision::ColorMap> frozen;
  double next_sample_s = 0.0;
  double next_pose_s = 0.0;
  double end_s = -1.0;
  int relearns_seen = 0;
  bool global_seen = false;
  std::vector<learning::ColorHealthState> states(trial.colors.size(),
                                                 learning::ColorHealthState::kUnknown);
  RunOptions options;
  options.seed = job.seed;
  options.operate = true;
  options.max_sim_time_s = job.max_learning_s + job.constant_watch_s + job.watch_s + 3600.0;
  options.stop = &stop;
  options.on_frame = [&](const FrameTrace& f) {
    const double t = f.sim_time_s;
    if (trial.learning_done_s < 0) {
      if (f.path.find("Operating") == std::string::npos) {
        if (t >= job.max_learning_s) stop = true;
        return;
      }
      trial.learning_done_s = t;
      frozen = std::make_unique<vision::ColorMap>(f.map);
      if (changing) {
        // The schedule's first event comes change_after_s after learning.
        lit = sim::withScheduleStartingAt(lit, t + job.change_after_s);
        trial.change_s = t + job.change_after_s;
        trial.change_end_s = scheduleEnd(lit);
        robot.setLightingSchedule(sim::LightingSchedule(lit));
        end_s = trial.change_end_s + job.watch_s;
      } else {
        end_s = t + job.constant_watch_s;
      }
      scorer.emplace(lit, scene.value());
      next_sample_s = t;
      next_pose_s = t;
    }
    // The map just before the light changes is the one a robot that did not
    // watch would keep.
    if (changing && t < trial.change_s) frozen = std::make_unique<vision::ColorMap>(f.map);
    const learning::MapHealthReport& health = f.context.mapHealth();
    for (size_t c = 0; c < health.colors.size() && c < states.size(); ++c) {
      const learning::ColorHealthState now = health.colors[c].state;
      if (now == learning::ColorHealthState::kFailed && states[c] != now)
        trial.failures.push_back({t, static_cast<int>(c)});
      states[c] = now;
    }
    if (health.global_change && !global_seen) trial.global_changes.push_back(t);
    global_seen = health.global_change;
    if (f.context.relearnCount() != relearns_seen) {
      relearns_seen = f.context.relearnCount();
      const auto& r = f.context.lastRelearning();
      trial.relearnings.push_back({t, r.colors, r.global, r.retry});
    }
    if (t >= next_sample_s) {
      const vision::ColorMap* maps[] = {&f.map, frozen.get()};
      const auto scored = scorer->score(maps, t, job.seed + 1000);
      trial.accuracy.push_back({t, scored[0].accuracy, scored[1].accuracy});
      next_sample_s += job.sample_period_s;
    }
    if (t >= next_pose_s) {
      const hal::Pose2D truth = robot.robot().truePose();
      const hal::Pose2D belief = f.context.pose();
      trial.pose_error.push_back({t, std::hypot(truth.x_m - belief.x_m, truth.y_m - belief.y_m)});
      next_pose_s += 1.0;
    }
    if (t >= end_s) stop = true;
  };
  auto ran = app::runLearning(robot, planning::toWorldModel(base), planning::startPose(base),
                              learningParams(base, learning::ModelPolicy::kGaussHist), options);
  if (!ran) {
    trial.error = ran.error();
    return trial;
  }
  if (trial.learning_done_s < 0 || !frozen) {
    trial.error = "learning did not finish within " + std::to_string(job.max_learning_s) + " s";
    return trial;
  }
  trial.end_s = ran.value().sim_time_s;
  const double before_s = trial.learning_done_s;
  const double after_s = trial.end_s;
  const vision::ColorMap* maps[] = {frozen.get()};
  trial.recall_before =
      recalls(scorer->score(maps, before_s, job.seed + 1000)[0], trial.colors.size());
  trial.recall_after =
      recalls(scorer->score(maps, after_s, job.seed + 1000)[0], trial.colors.size());
  trial.gt_before = scorer->groundTruth(before_s, job.seed + 1000);
  trial.gt_after = scorer->groundTruth(after_s, job.seed + 1000);
  trial.wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  trial.ok = true;
  return trial;
}

}  // namespace autochroma::app
