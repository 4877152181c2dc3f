#include "telemetry/robot_params.hpp"

#include <array>
#include <stdexcept>

namespace autochroma::telemetry {
namespace {

constexpr double kTwoPi = 6.283185307179586;

void add(ParamTable& table, ParamSpec spec, ParamBinding binding) {
  if (auto ok = table.add(std::move(spec), std::move(binding)); !ok)
    throw std::logic_error(ok.error());
}

void addStored(ParamTable& table, ParamSpec spec) {
  if (auto ok = table.addStored(std::move(spec)); !ok) throw std::logic_error(ok.error());
}

}  // namespace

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
  weights = t.weights;
}

ParamTable robotParamTable(RobotTunables& t) {
  using enum ParamType;
  ParamTable table;
  color_learning::ColorLearningParams& l = t.learning;
  add(table, {"CL_TIME_COLOR", "s", kReal32, 1, 600, 20, "Time[Color]: time to learn one colour"},
      bindField(l.time_per_color_s));
  add(table, {"CL_ANG_TH", "rad", kReal32, 0.1, 2 * kTwoPi, kTwoPi, "Ang_th: search rotation"},
      bindField(l.rotation_limit_rad));
  add(table, {"CL_FRAMES_POSE", "frames", kInt32, 1, 100, 5, "frames sampled at one pose"},
      bindField(l.frames_per_pose));
  add(table, {"CL_MIN_SAMPLES", "px", kInt32, 2, 1000000, 100, "fewest samples to test"},
      bindField(l.min_samples));
  add(table, {"CL_SEARCH_SPD", "rad/s", kReal32, 0.05, 3, 0.5, "rotation speed searching"},
      bindField(l.search_speed_radps));
  add(table, {"MAP_K_SIGMA", "sigma", kInt32, 1, 10, 4, "k of the k*sigma colour-map gate"},
      bindField(l.map.sigma_gate));
  add(table, {"FIT_TRIALS", "trials", kInt32, 1, 10000, 100, "Algorithm 2 bootstrap trials"},
      bindField(l.learner.fit.num_trials));
  add(table, {"FIT_P_THRESH", "", kReal32, 0, 1, 0.05, "Gaussian iff p >= this"},
      bindField(l.learner.p_threshold));
  // Luminance and chroma apart, as the learner keeps them (16 and 32): one
  // value for all three would undo that with any PARAM_SET.
  constexpr std::array<uint16_t, 3> bins = learning::ColorLearnerParams{}.histogram_bins;
  add(table, {"HIST_BINS_Y", "bins", kInt32, 1, 256, bins[0], "histogram bins of luminance"},
      {[&l] { return static_cast<double>(l.learner.histogram_bins[0]); },
       [&l](double v) { l.learner.histogram_bins[0] = static_cast<uint16_t>(v); }});
  add(table, {"HIST_BINS_C", "bins", kInt32, 1, 256, bins[1], "histogram bins of Cb and of Cr"},
      {[&l] { return static_cast<double>(l.learner.histogram_bins[1]); },
       [&l](double v) {
         l.learner.histogram_bins[1] = static_cast<uint16_t>(v);
         l.learner.histogram_bins[2] = static_cast<uint16_t>(v);
       }});
  add(table, {"LRN_EXCL_SIGMA", "sigma", kReal32, 0, 20, 4, "skip pixels near known means"},
      bindField(l.learner.exclusion_sigmas));
  planning::PlannerWeights& w = t.weights;
  add(table, {"PLAN_W_DIST", "", kReal32, 0, 100, 1.0, "eq. 5 weight of distance"},
      bindField(w.distance));
  add(table, {"PLAN_W_SIZE", "", kReal32, 0, 100, 0.5, "eq. 5 weight of size"}, bindField(w.size));
  add(table, {"PLAN_W_UNIQUE", "", kReal32, 0, 100, 2.0, "eq. 5 weight of uniqueness"},
      bindField(w.unique));
  add(table, {"PLAN_D0", "m", kReal32, 0.01, 100, 2.0, "eq. 5 distance scale"},
      bindField(w.distance_scale_m));
  add(table, {"PLAN_S0", "m2", kReal32, 1e-4, 100, 0.05, "eq. 5 size scale"},
      bindField(w.size_scale_m2));
  // Seed 001: histogram bins, GMM components, threshold Theta of eqs. 5 and 7.
  addStored(table, {"FS_HIST_BINS", "bins", kInt32, 2, 256, 16, "free-space histogram bins"});
  addStored(table, {"FS_GMM_COMP", "", kInt32, 1, 32, 3, "free-space GMM components"});
  addStored(table, {"FS_THETA", "", kReal32, 0, 1, 1e-3, "free-space threshold Theta"});
  return table;
}

}  // namespace autochroma::telemetry
