#include "localization/particle_filter.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

namespace autochroma::localization {
namespace {

// More particles than this is a configuration error, not a wish: at 48 bytes a
// particle it would already be tens of megabytes on the robot.
constexpr int kMaxParticles = 1'000'000;

bool finiteNonNegative(double v) {
  return std::isfinite(v) && v >= 0.0;
}

bool validBounds(const planning::FieldBounds& b) {
  return std::isfinite(b.x_min_m) && std::isfinite(b.x_max_m) && std::isfinite(b.y_min_m) &&
         std::isfinite(b.y_max_m) && b.x_min_m < b.x_max_m && b.y_min_m < b.y_max_m;
}

bool inside(const hal::Pose2D& pose, const planning::FieldBounds& b) {
  return pose.x_m >= b.x_min_m && pose.x_m <= b.x_max_m && pose.y_m >= b.y_min_m &&
         pose.y_m <= b.y_max_m;
}

}  // namespace

base::Status checkFilterParams(const ParticleFilterParams& p) {
  std::string error;  // the first check that fails
  const auto require = [&error](bool ok, const char* what) {
    if (!ok && error.empty()) error = std::string("ParticleFilterParams: ") + what;
  };
  require(p.count > 0 && p.count <= kMaxParticles, "count must be in [1, 1000000]");
  require(finiteNonNegative(p.motion.translation_fraction), "motion.translation_fraction >= 0");
  require(finiteNonNegative(p.motion.rotation_fraction), "motion.rotation_fraction >= 0");
  require(finiteNonNegative(p.motion.rotation_per_metre), "motion.rotation_per_metre >= 0");
  require(finiteNonNegative(p.motion.translation_floor_m), "motion.translation_floor_m >= 0");
  require(finiteNonNegative(p.motion.rotation_floor_rad), "motion.rotation_floor_rad >= 0");
  require(p.resample_threshold >= 0.0 && p.resample_threshold <= 1.0,
          "resample_threshold must be in [0, 1]");
  // Thrun requires 0 <= alpha_slow << alpha_fast; equal rates would never inject.
  require(p.alpha_slow >= 0.0 && p.alpha_slow < p.alpha_fast && p.alpha_fast <= 1.0,
          "need 0 <= alpha_slow < alpha_fast <= 1");
  require(p.max_injection_fraction >= 0.0 && p.max_injection_fraction <= 1.0,
          "max_injection_fraction must be in [0, 1]");
  require(std::isfinite(p.observation_floor_log) && p.observation_floor_log < 0.0,
          "observation_floor_log must be finite and < 0");
  require(std::isfinite(p.outside_field_log_penalty) && p.outside_field_log_penalty <= 0.0,
          "outside_field_log_penalty must be finite and <= 0");
  require(std::isfinite(p.injected_log_weight) && p.injected_log_weight <= 0.0,
          "injected_log_weight must be finite and <= 0");
  require(finiteNonNegative(p.decorrelation_time_s), "decorrelation_time_s must be finite, >= 0");
  require(validBounds(p.bounds), "field bounds must be finite, min < max");
  if (!error.empty()) return base::Error{error};
  return base::Ok{};
}

base::Expected<ParticleFilter> ParticleFilter::create(const ParticleFilterParams& params) {
  if (const base::Status ok = checkFilterParams(params); !ok) return base::Error{ok.error()};
  return ParticleFilter(params);
}

ParticleFilter::ParticleFilter(const ParticleFilterParams& params)
    : params_(params), random_(params.seed) {
  assert(checkFilterParams(params_).ok());
  const auto n = static_cast<std::size_t>(params_.count);
  poses_.resize(n);
  weights_.resize(n);
  log_weights_.resize(n);
  scratch_poses_.resize(n);
  initializeUniform(params_.bounds);
}

bool ParticleFilter::initialize(const hal::Pose2D& pose, const PoseSigma& sigma) {
  if (!std::isfinite(pose.x_m) || !std::isfinite(pose.y_m) || !std::isfinite(pose.theta_rad) ||
      !finiteNonNegative(sigma.x_m) || !finiteNonNegative(sigma.y_m) ||
      !finiteNonNegative(sigma.theta_rad)) {
    return false;
  }
  for (hal::Pose2D& p : poses_) {
    p.x_m = random_.normal(pose.x_m, sigma.x_m);
    p.y_m = random_.normal(pose.y_m, sigma.y_m);
    p.theta_rad = hal::wrapAngle(random_.normal(pose.theta_rad, sigma.theta_rad));
  }
  setUniformWeights();
  forgetHistory();
  return true;
}

bool ParticleFilter::initializeUniform(const planning::FieldBounds& bounds) {
  if (!validBounds(bounds)) return false;
  for (hal::Pose2D& p : poses_)
    p = uniformPose(bounds);
  setUniformWeights();
  forgetHistory();
  return true;
}

bool ParticleFilter::predict(const hal::Odometry& odometry) {
  if (!std::isfinite(odometry.dx_m) || !std::isfinite(odometry.dy_m) ||
      !std::isfinite(odometry.dtheta_rad)) {
    return false;
  }
  const MotionNoise& m = params_.motion;
  const hal::Odometry moved = m.calibrated(odometry);
  const double distance_m =
      std::sqrt(odometry.dx_m * odometry.dx_m + odometry.dy_m * odometry.dy_m);
  const double sigma_dx_m =
      m.translation_fraction * std::abs(odometry.dx_m) + m.translation_floor_m;
  const double sigma_dy_m =
      m.translation_fraction * std::abs(odometry.dy_m) + m.translation_floor_m;
  const double sigma_dtheta_rad = m.rotation_fraction * std::abs(odometry.dtheta_rad) +
                                  m.rotation_per_metre * distance_m + m.rotation_floor_rad;
  for (hal::Pose2D& p : poses_) {
    const hal::Odometry noisy{random_.normal(moved.dx_m, sigma_dx_m),
                              random_.normal(moved.dy_m, sigma_dy_m),
                              random_.normal(moved.dtheta_rad, sigma_dtheta_rad)};
    p = hal::compose(p, noisy);
  }
  return true;
}

void ParticleFilter::forgetHistory() {
  seen_count_ = 0;
  last_counted_us_.fill(kNever);
  w_slow_ = 0.0;
  w_fast_ = 0.0;
}

double ParticleFilter::observationWeight(int landmark, int64_t timestamp_us) {
  const auto index = static_cast<std::size_t>(landmark);
  if (params_.decorrelation_time_s <= 0.0 || index >= kMaxTrackedLandmarks) return 1.0;
  const int64_t last_us = last_counted_us_[index];
  last_counted_us_[index] = timestamp_us;
  // A clock that went backwards is a new clock: the history says nothing.
  if (last_us == kNever || timestamp_us < last_us) return 1.0;
  const double elapsed_s = static_cast<double>(timestamp_us - last_us) * 1e-6;
  return std::min(1.0, elapsed_s / params_.decorrelation_time_s);
}

int ParticleFilter::update(std::span<const LandmarkObservation> observations,
                           std::span<const Landmark> landmarks, int64_t timestamp_us) {
  const std::size_t n = poses_.size();
  // Observation by observation over all particles: the usability check runs
  // once per observation and the inner loop stays branch-free.
  int used = 0;
  double counted = 0.0;  // sum of the observations' weights
  for (const LandmarkObservation& obs : observations) {
    if (!isUsable(obs, landmarks)) continue;
    const Landmark& landmark = landmarks[static_cast<std::size_t>(obs.landmark)];
    if (used == 0) {
      std::fill(log_weights_.begin(), log_weights_.end(), 0.0);
      seen_count_ = 0;
    }
    ++used;
    if (seen_count_ < kMaxSeen) seen_[seen_count_++] = {obs, landmark.x_m, landmark.y_m};
    // The tempered likelihood p(z | x)^weight; see decorrelation_time_s.
    const double weight = observationWeight(obs.landmark, timestamp_us);
    counted += weight;
    if (weight == 0.0) continue;
    for (std::size_t i = 0; i < n; ++i)
      log_weights_[i] += weight * observationLogLikelihood(poses_[i], obs, landmark,
                                                           params_.observation_floor_log);
  }
  if (used == 0) return 0;
  if (counted == 0.0) return used;  // repeats within this frame: nothing new

  // a_i = log(w_i * p(z | x_i)); its log-sum-exp is log E[p(z)], the average
  // likelihood augmented MCL tracks. Shifting by the largest term keeps every
  // exponent <= 0, so nothing overflows and the largest term is exactly 1.
  double max_a = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    log_weights_[i] += std::log(weights_[i]);  // log(0) = -inf is fine: exp gives 0
    max_a = std::max(max_a, log_weights_[i]);
  }
  // The field penalty is a prior on the pose, not part of the measurement, so
  // it is kept out of the likelihood average.
  double sum_a = 0.0;
  double max_b = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    sum_a += std::exp(log_weights_[i] - max_a);
    if (!inside(poses_[i], params_.bounds)) log_weights_[i] += params_.outside_field_log_penalty;
    max_b = std::max(max_b, log_weights_[i]);
  }
  double sum_b = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    weights_[i] = std::exp(log_weights_[i] - max_b);
    sum_b += weights_[i];
  }
  for (double& w : weights_)
    w /= sum_b;

  // Per observation (geometric mean), so that a frame seeing three landmarks
  // does not look three times as surprising as one seeing a single landmark:
  // w_fast / w_slow should react to the pose being wrong, not to what is in view.
  // Tempered observations count by their weight, so a stared-at landmark's
  // tenth-weight frames still report its full per-observation likelihood.
  const double log_average = (max_a + std::log(sum_a)) / counted;
  const double w_average = std::exp(log_average);
  w_slow_ += params_.alpha_slow * (w_average - w_slow_);
  w_fast_ += params_.alpha_fast * (w_average - w_fast_);
  return used;
}

double ParticleFilter::injectionFraction() const {
  if (!(w_slow_ > 0.0)) return 0.0;
  const double fraction = std::max(0.0, 1.0 - w_fast_ / w_slow_);
  return std::min(fraction, params_.max_injection_fraction);
}

bool ParticleFilter::resample() {
  const std::size_t n = poses_.size();
  const auto injected = std::min(
      n, static_cast<std::size_t>(std::lround(injectionFraction() * static_cast<double>(n))));
  if (injected == 0 && effectiveSampleSize() >= params_.resample_threshold * static_cast<double>(n))
    return false;

  // Low-variance resampling: one random offset, then `kept` equally spaced
  // pointers into the cumulative weights. O(n), and a particle of weight w is
  // copied floor(w * kept) or ceil(w * kept) times, never left to chance.
  const std::size_t kept = n - injected;
  if (kept > 0) {
    const double step = 1.0 / static_cast<double>(kept);
    const double offset = random_.uniform() * step;
    std::size_t source = 0;
    double cumulative = weights_[0];
    for (std::size_t m = 0; m < kept; ++m) {
      const double pointer = offset + static_cast<double>(m) * step;
      while (pointer > cumulative && source + 1 < n) {
        ++source;
        cumulative += weights_[source];
      }
      scratch_poses_[m] = poses_[source];
      log_weights_[m] = 1.0;  // scratch: weights_ is still being read
    }
  }
  // Injected particles start less likely than the resampled ones, as a
  // particle that has just missed one landmark: they must earn their weight
  // from an observation before they can move the estimate, which matters when
  // the next frames see nothing.
  const double injected_weight = kept > 0 ? std::exp(params_.injected_log_weight) : 1.0;
  for (std::size_t m = kept; m < n; ++m) {
    scratch_poses_[m] = injectedPose();
    log_weights_[m] = injected_weight;
  }
  poses_.swap(scratch_poses_);
  weights_.swap(log_weights_);
  double sum = 0.0;
  for (const double w : weights_)
    sum += w;
  for (double& w : weights_)
    w /= sum;
  return true;
}

double ParticleFilter::effectiveSampleSize() const {
  double sum_squares = 0.0;
  for (const double w : weights_)
    sum_squares += w * w;
  return sum_squares > 0.0 ? 1.0 / sum_squares : 0.0;
}

PoseEstimate ParticleFilter::estimate() const {
  const std::size_t n = poses_.size();
  double x_m = 0.0;
  double y_m = 0.0;
  double cos_sum = 0.0;
  double sin_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights_[i];
    x_m += w * poses_[i].x_m;
    y_m += w * poses_[i].y_m;
    cos_sum += w * std::cos(poses_[i].theta_rad);
    sin_sum += w * std::sin(poses_[i].theta_rad);
  }
  PoseEstimate e;
  e.pose = {x_m, y_m, std::atan2(sin_sum, cos_sum)};
  e.heading_spread = 1.0 - std::min(1.0, std::sqrt(cos_sum * cos_sum + sin_sum * sin_sum));
  std::array<double, 9>& c = e.covariance;
  for (std::size_t i = 0; i < n; ++i) {
    const double w = weights_[i];
    const double d[3] = {poses_[i].x_m - x_m, poses_[i].y_m - y_m,
                         hal::wrapAngle(poses_[i].theta_rad - e.pose.theta_rad)};
    for (std::size_t r = 0; r < 3; ++r)
      for (std::size_t k = 0; k < 3; ++k)
        c[r * 3 + k] += w * d[r] * d[k];
  }
  e.spread_m = std::sqrt(c[0] + c[4]);
  e.effective_sample_size = effectiveSampleSize();
  return e;
}

hal::Pose2D ParticleFilter::uniformPose(const planning::FieldBounds& b) {
  const double x_m = b.x_min_m + random_.uniform() * (b.x_max_m - b.x_min_m);
  const double y_m = b.y_min_m + random_.uniform() * (b.y_max_m - b.y_min_m);
  const double theta_rad = -std::numbers::pi + random_.uniform() * 2.0 * std::numbers::pi;
  return {x_m, y_m, theta_rad};
}

hal::Pose2D ParticleFilter::injectedPose() {
  if (seen_count_ == 0) return uniformPose(params_.bounds);
  const Seen& s = seen_[random_.below(static_cast<uint32_t>(seen_count_))];
  const LandmarkObservation& obs = s.observation;
  hal::Pose2D pose = uniformPose(params_.bounds);
  if (obs.has_distance) {
    // A few tries for a ring point on the field; a ring mostly off the field
    // (a far landmark seen from a corner) falls back to the uniform position.
    for (int attempt = 0; attempt < 4; ++attempt) {
      const double around_rad = random_.uniform() * 2.0 * std::numbers::pi;
      const double distance_m = std::max(0.0, random_.normal(obs.distance_m, obs.distance_sigma_m));
      const hal::Pose2D candidate{s.landmark_x_m + distance_m * std::cos(around_rad),
                                  s.landmark_y_m + distance_m * std::sin(around_rad), 0.0};
      if (inside(candidate, params_.bounds)) {
        pose = candidate;
        break;
      }
    }
  }
  const double to_landmark_rad = std::atan2(s.landmark_y_m - pose.y_m, s.landmark_x_m - pose.x_m);
  pose.theta_rad =
      hal::wrapAngle(to_landmark_rad - random_.normal(obs.bearing_rad, obs.bearing_sigma_rad));
  return pose;
}

void ParticleFilter::setUniformWeights() {
  std::fill(weights_.begin(), weights_.end(), 1.0 / static_cast<double>(weights_.size()));
}

}  // namespace autochroma::localization
