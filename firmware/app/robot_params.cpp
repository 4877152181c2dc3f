#include "app/robot_params.hpp"

#include <stdexcept>

#include "wire/robot_param_specs.hpp"

namespace autochroma::app {

using telemetry::bindField;

void applyTunables(const RobotTunables& t, color_learning::ColorLearningParams& learning,
                   planning::PlannerWeights& weights) {
  const color_learning::ColorLearningParams& l = t.learning;
  learning.time_per_color_s = l.time_per_color_s;
  learning.rotation_limit_rad = l.rotation_limit_rad;
  learning.frames_per_pose = l.frames_per_pose;
  learning.min_samples = l.min_samples;
  learning.search_speed_radps = l.search_speed_radps;
  learning.map.sigma_gate = l.map.sigma_gate;
  learning.learner.fit.num_trials = l.learner.fit.num_trials;
  learning.learner.p_threshold = l.learner.p_threshold;
  learning.learner.histogram_bins = l.learner.histogram_bins;
  learning.learner.exclusion_sigmas = l.learner.exclusion_sigmas;
  // CL_RECOVER and CL_RECOVER_SPR: bound in robotParamBindings, so applied too.
  learning.recovery.enabled = l.recovery.enabled;
  learning.recovery.trigger_spread_m = l.recovery.trigger_spread_m;
  learning.operating.auto_relearn = l.operating.auto_relearn;
  weights = t.weights;
}

void applyFreeSpaceTunables(const RobotTunables& t, freespace::TrainerSettings& settings) {
  settings.bins = t.free_space.bins;
  settings.components = t.free_space.components;
  settings.theta = t.free_space.theta;
}

std::vector<telemetry::NamedBinding> robotParamBindings(RobotTunables& t, LiveParamHooks hooks) {
  color_learning::ColorLearningParams& l = t.learning;
  planning::PlannerWeights& w = t.weights;
  freespace::TrainerSettings& fs = t.free_space;
  auto& bins = l.learner.histogram_bins;
  return {
      {"CL_TIME_COLOR", bindField(l.time_per_color_s)},
      {"CL_ANG_TH", bindField(l.rotation_limit_rad)},
      {"CL_FRAMES_POSE", bindField(l.frames_per_pose)},
      {"CL_MIN_SAMPLES", bindField(l.min_samples)},
      {"CL_SEARCH_SPD", bindField(l.search_speed_radps)},
      // 0 or 1 (the spec's range): a bool behind an int.
      {"CL_RECOVER",
       {[&l] { return l.recovery.enabled ? 1.0 : 0.0; },
        [&l](double v) { l.recovery.enabled = v >= 0.5; }}},
      {"CL_RECOVER_SPR", bindField(l.recovery.trigger_spread_m)},
      {"MAP_K_SIGMA", bindField(l.map.sigma_gate)},
      {"FIT_TRIALS", bindField(l.learner.fit.num_trials)},
      {"FIT_P_THRESH", bindField(l.learner.p_threshold)},
      {"HIST_BINS_Y", bindField(bins[0])},
      // One value for Cb and Cr.
      {"HIST_BINS_C",
       {[&bins] { return static_cast<double>(bins[1]); },
        [&bins](double v) {
          bins[1] = static_cast<uint16_t>(v);
          bins[2] = static_cast<uint16_t>(v);
        }}},
      {"LRN_EXCL_SIGMA", bindField(l.learner.exclusion_sigmas)},
      {"PLAN_W_DIST", bindField(w.distance)},
      {"PLAN_W_SIZE", bindField(w.size)},
      {"PLAN_W_UNIQUE", bindField(w.unique)},
      {"PLAN_D0", bindField(w.distance_scale_m)},
      {"PLAN_S0", bindField(w.size_scale_m2)},
      {"AUTO_RELEARN",
       {[&l] { return l.operating.auto_relearn ? 1.0 : 0.0; },
        [&l, live = std::move(hooks.auto_relearn)](double v) {
          l.operating.auto_relearn = v >= 0.5;
          if (live) live(l.operating.auto_relearn);
        }}},
      {"FS_HIST_BINS", bindField(fs.bins)},
      {"FS_GMM_COMP", bindField(fs.components)},
      {"FS_THETA", bindField(fs.theta)},
  };
}

telemetry::ParamTable robotParamTable(RobotTunables& t, LiveParamHooks hooks) {
  auto table =
      telemetry::bindParamTable(wire::robotParamSpecs(), robotParamBindings(t, std::move(hooks)));
  if (!table) throw std::logic_error(table.error());
  return std::move(table).value();
}

}  // namespace autochroma::app
