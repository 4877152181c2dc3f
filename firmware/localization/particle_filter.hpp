// Monte Carlo localisation from colour-coded landmarks (seed 000 localises by
// particle filtering, after Sridharan, Kuhlmann & Stone 2005).
//
// One cycle is predict(odometry), update(observations, landmarks), resample().
//  - Motion model: proportional, per odometry component in the robot's frame
//    (see MotionNoise), not Thrun's rot1-trans-rot2 sample_motion_model_odometry:
//    a legged robot side-steps, and splitting a sideways step into "turn 90 deg,
//    walk, turn back" gives it a heading noise it does not have.
//  - Measurement model: observation_model.hpp, summed in log space over the
//    observations; the weights are renormalised by subtracting the largest log
//    weight before exponentiating, so many sharp observations cannot underflow.
//  - Correlated frames: at 30 Hz consecutive views of one landmark share their
//    error (the same misplaced edge, the same pose), so they are not
//    independent. Each observation's log likelihood is scaled by
//    min(1, time since its landmark last counted / decorrelation_time_s): a
//    landmark stared at counts about once per decorrelation time, a glimpse
//    after a pause counts in full. Tempering the likelihood this way is the
//    same as widening its sigma by sqrt(frames per decorrelation time).
//  - Resampling: low-variance (systematic), when the effective sample size falls
//    below a fraction of the particle count, or when particles are to be injected.
//  - Injection: augmented MCL (Thrun, Burgard & Fox, Probabilistic Robotics,
//    Table 8.3). Short- and long-term averages w_fast, w_slow of the observation
//    likelihood; a fraction max(0, 1 - w_fast / w_slow) of the particles is
//    replaced by fresh samples, so a kidnapped robot recovers. Thrun draws them
//    uniformly; we draw them from the last frame's observations where there is
//    one (sensor resetting, Lenser & Veloso 2000, common in the legged league):
//    a pose on the ring the distance defines, facing so the landmark is at the
//    seen bearing. With one landmark in a 57 deg view most of the time, uniform
//    samples land near the true pose too rarely to recover within a minute.
//    A bearing-only observation fixes the heading at a uniform position, so the
//    samples still cover the whole field.
//
// Injected particles start with a low weight (injected_log_weight), so that the
// estimate is not dragged toward the field centre before an observation has
// told the good ones from the rest.
//
// Nothing allocates after construction: every buffer is sized by the constructor.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "base/random.hpp"
#include "hal/pose.hpp"
#include "localization/observation_model.hpp"
#include "planning/world_model.hpp"

namespace autochroma::localization {

// Standard deviations of the noise added to one odometry step, each a floor
// plus a fraction of the motion, so a long step is less certain than a short one
// and a robot standing still keeps some diversity among its particles:
//   sigma_dx     = translation_fraction * |dx| + translation_floor_m
//   sigma_dy     = translation_fraction * |dy| + translation_floor_m
//   sigma_dtheta = rotation_fraction * |dtheta| + rotation_per_metre * |(dx, dy)|
//                  + rotation_floor_rad
struct MotionNoise {
  double translation_fraction = 0.1;   // metres of sigma per metre moved
  double rotation_fraction = 0.1;      // radians of sigma per radian turned
  double rotation_per_metre = 0.05;    // radians of sigma per metre moved: walking drifts
  double translation_floor_m = 0.005;  // per step
  double rotation_floor_rad = 0.01;    // per step
  // Odometry is scaled by this before it moves the particles.
  double odometry_gain = 1.0;

  // What the body did, by the calibration: odometry scaled by the gain.
  hal::Odometry calibrated(const hal::Odometry& o) const {
    return {o.dx_m * odometry_gain, o.dy_m * odometry_gain, o.dtheta_rad * odometry_gain};
  }
};

struct ParticleFilterParams {
  int count = 1000;
  MotionNoise motion;
  // Resample when N_eff = 1 / sum(w^2) drops below this fraction of count.
  double resample_threshold = 0.5;
  // Augmented MCL: 0 <= alpha_slow < alpha_fast <= 1.
  double alpha_slow = 0.01;
  double alpha_fast = 0.2;
  // Upper bound on the fraction injected in one resampling, so one frame of
  // misread landmarks cannot wipe out a good belief.
  double max_injection_fraction = 0.05;
  // Per observation, see observationLogLikelihood(): about a 4-sigma miss.
  double observation_floor_log = -8.0;
  // Added to the log weight of a particle off the field at each update: the
  // robot cannot be there, but a hard zero would empty the filter if it were.
  double outside_field_log_penalty = -10.0;
  // Log weight of an injected particle relative to a resampled one; see resample().
  double injected_log_weight = -8.0;
  // Seconds over which one landmark's observations are taken to share their
  // error; 0 counts every frame's observation as independent. See the header.
  double decorrelation_time_s = 0.0;
  planning::FieldBounds bounds;
  uint64_t seed = 1;
};

// The legged walk's calibration on carpet: the body makes this share of the
// motion its legs report, the rest lost to slippage. Teams measure it on
// their own carpet; the simulator's worlds lose 5 % on average (slippage
// 0.05). Uncalibrated, one 360-degree search left 0.2-0.3 rad of heading
// error that no landmark could correct before the first beacon was learnt.
inline constexpr double kLeggedOdometryGain = 0.95;

// How long a legged robot's view of one landmark keeps the same error: about
// a step. Its head bobs and it moves on within that; a standing robot's frames
// repeat one view. Counting 30 frames of a goal whose corner was taken for its
// edge as 30 observations turned the filter 0.2 rad in start_in_yellow_goal.
inline constexpr double kLeggedDecorrelationTimeS = 0.3;

// A legged robot's filter on carpet: the defaults, odometry calibrated.
inline ParticleFilterParams leggedFilterParams() {
  ParticleFilterParams p;
  p.motion.odometry_gain = kLeggedOdometryGain;
  p.decorrelation_time_s = kLeggedDecorrelationTimeS;
  return p;
}

struct PoseSigma {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;
};

struct PoseEstimate {
  hal::Pose2D pose;  // weighted mean; theta is the circular mean
  // Row-major covariance of (x, y, theta), theta deviations wrapped about the mean.
  std::array<double, 9> covariance{};
  double spread_m = 0.0;  // sqrt(var_x + var_y)
  // 1 - mean resultant length of the headings: 0 when all agree, 1 when uniform.
  double heading_spread = 0.0;
  double effective_sample_size = 0.0;
};

// Whether `params` can make a filter: the error names the parameter out of range.
base::Status checkFilterParams(const ParticleFilterParams& params);

class ParticleFilter {
 public:
  // For params from outside the code (a file, an operator): the error of
  // checkFilterParams(), or the filter.
  static base::Expected<ParticleFilter> create(const ParticleFilterParams& params);
  // Requires checkFilterParams(params) to pass (asserted): for params the code sets.
  explicit ParticleFilter(const ParticleFilterParams& params);

  // Particles drawn around `pose` with independent Gaussian noise of `sigma`.
  // A non-finite pose or a sigma that is negative or not finite is refused:
  // the particles stay as they were (returns false), as predict() refuses
  // non-finite odometry.
  bool initialize(const hal::Pose2D& pose, const PoseSigma& sigma);
  // Particles uniform over `bounds` with uniform headings: the robot is lost.
  // Bounds that are not finite with min < max are refused (returns false).
  bool initializeUniform(const planning::FieldBounds& bounds);

  // Moves every particle by `odometry` with sampled noise. Non-finite odometry
  // is ignored (returns false), as a glitch from the joints must not move us.
  bool predict(const hal::Odometry& odometry);

  // Reweights by the usable observations, taken at `timestamp_us` (any
  // monotonic clock), and returns how many were used. With none, the weights
  // and the likelihood averages are left exactly as they were.
  int update(std::span<const LandmarkObservation> observations, std::span<const Landmark> landmarks,
             int64_t timestamp_us);

  // Systematic resampling plus injection, when needed; returns whether it ran.
  bool resample();

  PoseEstimate estimate() const;

  std::span<const hal::Pose2D> particles() const { return poses_; }
  std::span<const double> weights() const { return weights_; }
  double effectiveSampleSize() const;
  double wSlow() const { return w_slow_; }
  double wFast() const { return w_fast_; }
  // The fraction the next resample() would inject, after the cap.
  double injectionFraction() const;
  const ParticleFilterParams& params() const { return params_; }

 private:
  hal::Pose2D uniformPose(const planning::FieldBounds& bounds);
  hal::Pose2D injectedPose();

  // The last frame's usable observations, copied with their landmark's
  // position, for injection; fixed capacity so update() never allocates.
  struct Seen {
    LandmarkObservation observation;
    double landmark_x_m = 0.0;
    double landmark_y_m = 0.0;
  };
  static constexpr std::size_t kMaxSeen = 16;
  void setUniformWeights();
  // Clears what the filter remembers of past frames: the last observations,
  // when each landmark last counted, and the likelihood averages.
  void forgetHistory();
  // The share of a full observation one of `landmark` at `timestamp_us` counts
  // for (see decorrelation_time_s); records it as counted.
  double observationWeight(int landmark, int64_t timestamp_us);

  ParticleFilterParams params_;
  base::Random random_;
  std::vector<hal::Pose2D> poses_;
  std::vector<double> weights_;      // normalised: sum to 1
  std::vector<double> log_weights_;  // scratch for update()
  std::vector<hal::Pose2D> scratch_poses_;
  std::array<Seen, kMaxSeen> seen_{};
  std::size_t seen_count_ = 0;
  // When each landmark last counted, by index; landmarks beyond it always
  // count in full. kNever: not since the filter was (re)initialised.
  static constexpr std::size_t kMaxTrackedLandmarks = 64;
  static constexpr int64_t kNever = std::numeric_limits<int64_t>::min();
  std::array<int64_t, kMaxTrackedLandmarks> last_counted_us_{};
  double w_slow_ = 0.0;
  double w_fast_ = 0.0;
};

}  // namespace autochroma::localization
