#include "wire/robot_param_specs.hpp"

#include <vector>

namespace autochroma::wire {
namespace {

constexpr double kTwoPi = 6.283185307179586;

std::vector<ParamSpec> makeSpecs() {
  using enum ParamType;
  return {
      // Colour learning: Algorithm 1 (seed 000).
      {"CL_TIME_COLOR", "s", kReal32, 1, 600, 20, "Time[Color]: time to learn one colour"},
      {"CL_ANG_TH", "rad", kReal32, 0.1, 2 * kTwoPi, kTwoPi, "Ang_th: search rotation"},
      {"CL_FRAMES_POSE", "frames", kInt32, 1, 100, 5, "frames sampled at one pose"},
      {"CL_MIN_SAMPLES", "px", kInt32, 2, 1000000, 100, "fewest samples to test"},
      {"CL_SEARCH_SPD", "rad/s", kReal32, 0.05, 3, 0.5, "rotation speed searching"},
      // The geometric recovery of a lost pose (docs/perception.md): off by
      // default, since over Table 2 it cost more than it gained.
      {"CL_RECOVER", "", kInt32, 0, 1, 0, "geometric pose recovery, 1: on"},
      {"CL_RECOVER_SPR", "m", kReal32, 0.1, 10, 0.6, "recovery trigger: pose spread"},
      // The colour map and Algorithm 2.
      {"MAP_K_SIGMA", "sigma", kInt32, 1, 10, 4, "k of the k*sigma colour-map gate"},
      {"FIT_TRIALS", "trials", kInt32, 1, 10000, 100, "Algorithm 2 bootstrap trials"},
      {"FIT_P_THRESH", "", kReal32, 0, 1, 0.05, "Gaussian iff p >= this"},
      // Luminance and chroma apart, as the learner keeps them (16 and 32): one
      // value for all three would undo that with any PARAM_SET.
      {"HIST_BINS_Y", "bins", kInt32, 1, 256, 16, "histogram bins of luminance"},
      {"HIST_BINS_C", "bins", kInt32, 1, 256, 32, "histogram bins of Cb and of Cr"},
      {"LRN_EXCL_SIGMA", "sigma", kReal32, 0, 20, 4, "skip pixels near known means"},
      // The planner's eq. 5.
      {"PLAN_W_DIST", "", kReal32, 0, 100, 1.0, "eq. 5 weight of distance"},
      {"PLAN_W_SIZE", "", kReal32, 0, 100, 0.5, "eq. 5 weight of size"},
      {"PLAN_W_UNIQUE", "", kReal32, 0, 100, 2.0, "eq. 5 weight of uniqueness"},
      {"PLAN_D0", "m", kReal32, 0.01, 100, 2.0, "eq. 5 distance scale"},
      {"PLAN_S0", "m2", kReal32, 1e-4, 100, 0.05, "eq. 5 size scale"},
      // After learning (issue 27): whether a detected light change relearns
      // what it broke by itself. The one parameter a set changes during a
      // run too, not only at the next.
      {"AUTO_RELEARN", "", kInt32, 0, 1, 1, "relearn on a light change, 1: on"},
      // Free space (seed 001): histogram bins (eq. 4), GMM components (eq. 6)
      // and the threshold Theta of eqs. 5 and 7, with the ranges and defaults
      // of `freespace --bins/--components/--theta`.
      {"FS_HIST_BINS", "bins", kInt32, 0, 256, 12,
       "free-space histogram bins a channel, 0: chosen"},
      {"FS_GMM_COMP", "", kInt32, 0, 16, 1, "free-space GMM components, 0: chosen"},
      {"FS_THETA", "", kReal32, 0, 1, 0, "free-space Theta, 0: chosen"},
  };
}

}  // namespace

std::span<const ParamSpec> robotParamSpecs() {
  static const std::vector<ParamSpec> specs = makeSpecs();
  return specs;
}

const ParamSpec* findRobotParamSpec(std::string_view name) {
  for (const ParamSpec& s : robotParamSpecs()) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

}  // namespace autochroma::wire
