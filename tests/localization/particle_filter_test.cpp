// Monte Carlo localisation on the legged-league field: the motion model, the
// measurement model, convergence, tracking, kidnapping and bad input. Every
// run is seeded; the simulated observations come from a true trajectory the
// test integrates itself, with the camera's field of view.
#include "localization/particle_filter.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "localization/observation_model.hpp"
#include "support/counting_new.hpp"

namespace autochroma::localization {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// Half the ERS-7 camera's horizontal field of view.
constexpr double kHalfFovRad = 28.45 * kDeg;

// Four two-colour beacons at the field's sides and the two goal centres.
const std::vector<Landmark> kLandmarks = {
    {"beacon_pink_yellow", 1.35, 1.95}, {"beacon_yellow_pink", 1.35, -1.95},
    {"beacon_pink_blue", -1.35, 1.95},  {"beacon_blue_pink", -1.35, -1.95},
    {"goal_yellow", 3.0, 0.0},          {"goal_blue", -3.0, 0.0},
};
constexpr int kFirstGoal = 4;

double positionError(const hal::Pose2D& a, const hal::Pose2D& b) {
  return std::hypot(a.x_m - b.x_m, a.y_m - b.y_m);
}
double headingError(const hal::Pose2D& a, const hal::Pose2D& b) {
  return std::abs(hal::wrapAngle(a.theta_rad - b.theta_rad));
}

// The world the filter cannot see: the true pose, noisy odometry and noisy
// landmark observations within the field of view.
class SimulatedRobot {
 public:
  SimulatedRobot(const hal::Pose2D& start, uint64_t seed, double odometry_noise_fraction)
      : truth_(start), random_(seed), odometry_noise_fraction_(odometry_noise_fraction) {}

  // Moves by `commanded` and returns what the joints report: each component
  // off by a Gaussian fraction of itself.
  hal::Odometry move(const hal::Odometry& commanded) {
    truth_ = hal::compose(truth_, commanded);
    now_us_ += kFrameUs;
    const double f = odometry_noise_fraction_;
    return {commanded.dx_m * (1.0 + random_.normal(0.0, f)),
            commanded.dy_m * (1.0 + random_.normal(0.0, f)),
            commanded.dtheta_rad * (1.0 + random_.normal(0.0, f))};
  }

  // Beacons come with a distance from their size; goals with a bearing only,
  // since a goal is often cut by the image edge and its size means little.
  const std::vector<LandmarkObservation>& observe() {
    observations_.clear();
    for (int id = 0; id < static_cast<int>(kLandmarks.size()); ++id) {
      const Landmark& l = kLandmarks[static_cast<std::size_t>(id)];
      const double dx_m = l.x_m - truth_.x_m;
      const double dy_m = l.y_m - truth_.y_m;
      const double bearing_rad = hal::wrapAngle(std::atan2(dy_m, dx_m) - truth_.theta_rad);
      if (std::abs(bearing_rad) > kHalfFovRad) continue;
      const double distance_m = std::hypot(dx_m, dy_m);
      LandmarkObservation obs;
      obs.landmark = id;
      obs.bearing_rad = hal::wrapAngle(bearing_rad + random_.normal(0.0, kBearingSigmaRad));
      // The filter is told sigmas 1.5 times the true ones, as a tuned robot would be.
      obs.bearing_sigma_rad = 1.5 * kBearingSigmaRad;
      obs.has_distance = id < kFirstGoal;
      const double distance_sigma_m = 0.05 * distance_m + 0.02;
      obs.distance_m = distance_m + random_.normal(0.0, distance_sigma_m);
      obs.distance_sigma_m = 1.5 * distance_sigma_m;
      observations_.push_back(obs);
    }
    return observations_;
  }

  const hal::Pose2D& truth() const { return truth_; }
  // One camera frame per move(), at 30 Hz.
  int64_t nowUs() const { return now_us_; }
  static constexpr int64_t kFrameUs = 33'333;
  void teleport(const hal::Pose2D& pose) { truth_ = pose; }

  static constexpr double kBearingSigmaRad = 2.0 * kDeg;

 private:
  hal::Pose2D truth_;
  int64_t now_us_ = 0;
  base::Random random_;
  double odometry_noise_fraction_;
  std::vector<LandmarkObservation> observations_;
};

// One filter cycle; the estimate is read between update and resample, where
// the weights are the posterior.
PoseEstimate step(ParticleFilter& filter, SimulatedRobot& robot, const hal::Odometry& commanded) {
  filter.predict(robot.move(commanded));
  filter.update(robot.observe(), kLandmarks, robot.nowUs());
  const PoseEstimate estimate = filter.estimate();
  filter.resample();
  return estimate;
}

ParticleFilterParams defaultParams(int count, uint64_t seed) {
  ParticleFilterParams p;
  p.count = count;
  p.seed = seed;
  return p;
}

TEST(MotionModel, TheOdometryGainScalesTheMotion) {
  ParticleFilterParams p = defaultParams(50, 3);
  p.motion = MotionNoise{0.0, 0.0, 0.0, 0.0, 0.0, 0.95};
  ParticleFilter filter(p);
  filter.initialize({0.5, -0.2, 3.0}, {0.3, 0.3, 0.5});
  const std::vector<hal::Pose2D> before(filter.particles().begin(), filter.particles().end());
  ASSERT_TRUE(filter.predict({0.1, -0.02, 0.4}));
  for (std::size_t i = 0; i < before.size(); ++i) {
    const hal::Pose2D expected = hal::compose(before[i], {0.095, -0.019, 0.38});
    EXPECT_NEAR(filter.particles()[i].x_m, expected.x_m, 1e-12);
    EXPECT_NEAR(filter.particles()[i].y_m, expected.y_m, 1e-12);
    EXPECT_NEAR(filter.particles()[i].theta_rad, expected.theta_rad, 1e-12);
  }
}

TEST(MotionModel, ZeroNoiseEqualsCompose) {
  ParticleFilterParams p = defaultParams(200, 3);
  p.motion = MotionNoise{0.0, 0.0, 0.0, 0.0, 0.0};
  ParticleFilter filter(p);
  filter.initialize({0.5, -0.2, 3.0}, {0.3, 0.3, 0.5});
  const std::vector<hal::Pose2D> before(filter.particles().begin(), filter.particles().end());
  const hal::Odometry odometry{0.07, -0.02, 0.3};
  ASSERT_TRUE(filter.predict(odometry));
  for (std::size_t i = 0; i < before.size(); ++i) {
    const hal::Pose2D expected = hal::compose(before[i], odometry);
    EXPECT_DOUBLE_EQ(filter.particles()[i].x_m, expected.x_m);
    EXPECT_DOUBLE_EQ(filter.particles()[i].y_m, expected.y_m);
    EXPECT_DOUBLE_EQ(filter.particles()[i].theta_rad, expected.theta_rad);
  }
}

TEST(MotionModel, NoisyCloudFollowsOdometryAndSpreads) {
  ParticleFilter filter(defaultParams(2000, 4));
  hal::Pose2D truth{-1.0, 0.5, 0.4};
  filter.initialize(truth, {0.0, 0.0, 0.0});
  const hal::Odometry odometry{0.05, 0.01, 0.04};
  double previous_spread_m = filter.estimate().spread_m;
  EXPECT_NEAR(previous_spread_m, 0.0, 1e-9);
  for (int i = 0; i < 20; ++i) {
    ASSERT_TRUE(filter.predict(odometry));
    truth = hal::compose(truth, odometry);
    const PoseEstimate e = filter.estimate();
    EXPECT_LT(positionError(e.pose, truth), 0.02) << "step " << i;
    EXPECT_LT(headingError(e.pose, truth), 2.0 * kDeg) << "step " << i;
    EXPECT_GT(e.spread_m, previous_spread_m) << "step " << i;
    previous_spread_m = e.spread_m;
  }
  // 20 steps of 5 cm at 10 % each, plus floors: several centimetres, not metres.
  EXPECT_GT(previous_spread_m, 0.03);
  EXPECT_LT(previous_spread_m, 0.3);
}

TEST(MotionModel, NonFiniteOdometryIsIgnored) {
  ParticleFilter filter(defaultParams(50, 5));
  filter.initialize({0.0, 0.0, 0.0}, {0.1, 0.1, 0.1});
  const std::vector<hal::Pose2D> before(filter.particles().begin(), filter.particles().end());
  EXPECT_FALSE(filter.predict({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}));
  EXPECT_FALSE(filter.predict({0.0, 0.0, std::numeric_limits<double>::infinity()}));
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_EQ(filter.particles()[i].x_m, before[i].x_m);
}

TEST(ObservationModel, BearingWrapsAroundPlusMinusPi) {
  // A landmark just behind and to the right: predicted bearing -179 deg.
  const Landmark behind{"goal_blue", -1.0, -std::tan(1.0 * kDeg)};
  const hal::Pose2D pose{0.0, 0.0, 0.0};
  LandmarkObservation obs;
  obs.landmark = 0;
  obs.bearing_sigma_rad = 5.0 * kDeg;
  obs.bearing_rad = 179.0 * kDeg;  // 2 deg away across the cut
  const double across = observationLogLikelihood(pose, obs, behind, -50.0);
  EXPECT_NEAR(across, -0.5 * (2.0 / 5.0) * (2.0 / 5.0), 1e-9);
  obs.bearing_rad = -179.0 * kDeg;  // exact
  EXPECT_NEAR(observationLogLikelihood(pose, obs, behind, -50.0), 0.0, 1e-12);
  obs.bearing_rad = 1.0 * kDeg;  // the opposite direction
  EXPECT_LT(observationLogLikelihood(pose, obs, behind, -50.0), -49.0);
  // Bearings given outside [-pi, pi] mean the same direction.
  obs.bearing_rad = (179.0 - 360.0 * 3) * kDeg;
  EXPECT_NEAR(observationLogLikelihood(pose, obs, behind, -50.0), across, 1e-9);
}

TEST(ObservationModel, DistanceAndFloor) {
  const Landmark ahead{"beacon", 2.0, 0.0};
  LandmarkObservation obs;
  obs.landmark = 0;
  obs.bearing_sigma_rad = 0.1;
  obs.has_distance = true;
  obs.distance_m = 2.2;
  obs.distance_sigma_m = 0.1;
  EXPECT_NEAR(observationLogLikelihood({0.0, 0.0, 0.0}, obs, ahead, -50.0), -2.0, 1e-9);
  EXPECT_EQ(observationLogLikelihood({-5.0, 0.0, 0.0}, obs, ahead, -8.0), -8.0);
}

TEST(Convergence, FromUniformStartWithinFifteenCentimetresAndTenDegrees) {
  ParticleFilter filter(defaultParams(2000, 11));
  SimulatedRobot robot({0.6, -0.4, 0.3}, 12, 0.05);
  // Walking a small circle turns the camera past every landmark.
  const hal::Odometry commanded{0.02, 0.0, 6.0 * kDeg};
  EXPECT_GT(filter.estimate().spread_m, 1.0);  // lost, as it should be
  PoseEstimate e;
  for (int i = 0; i < 160; ++i)
    e = step(filter, robot, commanded);
  EXPECT_LT(positionError(e.pose, robot.truth()), 0.15);
  EXPECT_LT(headingError(e.pose, robot.truth()), 10.0 * kDeg);
  EXPECT_LT(e.spread_m, 0.3);
}

TEST(Tracking, KnownStartStaysWithinTenCentimetres) {
  const hal::Pose2D start{-1.0, -0.5, 0.5};
  ParticleFilter filter(defaultParams(1000, 21));
  filter.initialize(start, {0.02, 0.02, 2.0 * kDeg});
  SimulatedRobot robot(start, 22, 0.05);
  const hal::Odometry commanded{0.03, 0.0, 0.05};
  double worst_m = 0.0;
  for (int i = 0; i < 100; ++i) {
    const PoseEstimate e = step(filter, robot, commanded);
    worst_m = std::max(worst_m, positionError(e.pose, robot.truth()));
  }
  EXPECT_LT(worst_m, 0.10);
}

struct KidnapResult {
  int recovered_at = -1;  // first step of the final run of steps within 20 cm
  double final_error_m = 0.0;
};

// Tracks for 40 steps, teleports the robot 2 m along x without telling the
// filter, then walks a small circle so that landmarks come into view.
KidnapResult kidnap(double max_injection_fraction, int max_steps) {
  const hal::Pose2D start{-1.0, -0.5, 0.5};
  ParticleFilterParams p = defaultParams(1000, 31);
  p.max_injection_fraction = max_injection_fraction;
  ParticleFilter filter(p);
  filter.initialize(start, {0.02, 0.02, 2.0 * kDeg});
  SimulatedRobot robot(start, 32, 0.05);
  PoseEstimate e;
  for (int i = 0; i < 40; ++i)
    e = step(filter, robot, {0.03, 0.0, 0.05});
  EXPECT_LT(positionError(e.pose, robot.truth()), 0.1) << "not converged before the kidnap";

  hal::Pose2D kidnapped = robot.truth();
  kidnapped.x_m += 2.0;
  robot.teleport(kidnapped);
  KidnapResult result;
  for (int i = 0; i < max_steps; ++i) {
    e = step(filter, robot, {0.02, 0.0, 6.0 * kDeg});
    const bool close = positionError(e.pose, robot.truth()) < 0.2;
    if (close && result.recovered_at < 0) result.recovered_at = i;
    if (!close) result.recovered_at = -1;  // recovered means staying recovered
  }
  result.final_error_m = positionError(e.pose, robot.truth());
  return result;
}

// Table 2's beacons_all_on_one_side: a beacon's blue band, cut by the image
// border before pink was learnt, read as the blue goal 60 degrees off where
// the goal is. A few such frames, among many that see nothing, must not
// throw a belief that odometry alone has kept.
TEST(Outliers, AFewMisreadBearingsDoNotThrowTheEstimate) {
  const hal::Pose2D start{0.1, -0.3, 1.0};
  ParticleFilter filter(defaultParams(1000, 41));
  filter.initialize(start, {0.05, 0.05, 3.0 * kDeg});
  SimulatedRobot robot(start, 42, 0.05);
  const std::vector<LandmarkObservation> none;
  LandmarkObservation misread;
  misread.landmark = kFirstGoal + 1;  // goal_blue
  misread.bearing_sigma_rad = 5.0 * kDeg;
  double worst_m = 0.0;
  for (int i = 0; i < 60; ++i) {
    filter.predict(robot.move({0.01, 0.0, 0.0}));
    if (i % 20 == 5 || i % 20 == 6) {
      const double dx = kLandmarks[5].x_m - robot.truth().x_m;
      const double dy = kLandmarks[5].y_m - robot.truth().y_m;
      misread.bearing_rad = hal::wrapAngle(std::atan2(dy, dx) - robot.truth().theta_rad + kPi / 3);
      filter.update(std::vector<LandmarkObservation>{misread}, kLandmarks, robot.nowUs());
    } else {
      filter.update(none, kLandmarks, robot.nowUs());
    }
    worst_m = std::max(worst_m, positionError(filter.estimate().pose, robot.truth()));
    filter.resample();
  }
  EXPECT_LT(worst_m, 0.15);
}

TEST(Kidnapping, RecoversAfterTeleportTwoMetres) {
  constexpr int kMaxSteps = 150;
  const KidnapResult r = kidnap(ParticleFilterParams{}.max_injection_fraction, kMaxSteps);
  EXPECT_GE(r.recovered_at, 0) << "no recovery within " << kMaxSteps << " steps";
  EXPECT_LT(r.recovered_at, kMaxSteps - 20);
  EXPECT_LT(r.final_error_m, 0.2);
}

// The same run without injection stays lost: recovery is the injection's doing.
TEST(Kidnapping, WithoutInjectionStaysLost) {
  const KidnapResult r = kidnap(0.0, 150);
  EXPECT_GT(r.final_error_m, 0.5);
}

// Decorrelation: consecutive frames of one landmark count as one observation
// per decorrelation time. Filters built alike hold the same particles, so
// their weights after updates whose weights sum alike must agree.
namespace decorrelation {

constexpr int64_t kSecondUs = 1'000'000;

LandmarkObservation beaconSeenFromOrigin() {
  LandmarkObservation obs;
  obs.landmark = 0;
  obs.bearing_rad = std::atan2(1.95, 1.35) + 3.0 * kDeg;  // biased, to move the weights
  obs.bearing_sigma_rad = 2.0 * kDeg;
  obs.has_distance = true;
  obs.distance_m = std::hypot(1.35, 1.95) + 0.1;
  obs.distance_sigma_m = 0.1;
  return obs;
}

ParticleFilter filterWith(double decorrelation_time_s) {
  ParticleFilterParams p = defaultParams(400, 81);
  p.decorrelation_time_s = decorrelation_time_s;
  ParticleFilter filter(p);
  filter.initialize({0.0, 0.0, 0.0}, {0.3, 0.3, 0.2});
  return filter;
}

// Feeds `obs` at each of `times_us` and returns the weights.
std::vector<double> weightsAfter(ParticleFilter& filter, const LandmarkObservation& obs,
                                 std::initializer_list<int64_t> times_us) {
  for (const int64_t t : times_us)
    EXPECT_EQ(filter.update(std::span(&obs, 1), kLandmarks, t), 1);
  return {filter.weights().begin(), filter.weights().end()};
}

double largestDifference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i)
    worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(a[i], b[i]));
  return worst;
}

}  // namespace decorrelation

TEST(Decorrelation, AStaredAtLandmarkCountsOncePerDecorrelationTime) {
  using namespace decorrelation;
  const LandmarkObservation obs = beaconSeenFromOrigin();
  // Four frames 0.1 s apart count 1 + 3 x 1/3; two frames 0.3 s apart, 1 + 1.
  ParticleFilter staring = filterWith(0.3);
  ParticleFilter twice = filterWith(0.3);
  const auto stared =
      weightsAfter(staring, obs, {0, kSecondUs / 10, kSecondUs / 5, 3 * kSecondUs / 10});
  const auto spaced = weightsAfter(twice, obs, {0, 3 * kSecondUs / 10});
  EXPECT_LT(largestDifference(stared, spaced), 1e-9);
  // Without decorrelation the same four frames are four observations.
  ParticleFilter independent = filterWith(0.0);
  const auto four =
      weightsAfter(independent, obs, {0, kSecondUs / 10, kSecondUs / 5, 3 * kSecondUs / 10});
  EXPECT_GT(largestDifference(four, spaced), 0.5);
}

TEST(Decorrelation, AGlimpseAfterAPauseCountsInFull) {
  using namespace decorrelation;
  const LandmarkObservation obs = beaconSeenFromOrigin();
  ParticleFilter paused = filterWith(0.3);
  ParticleFilter independent = filterWith(0.0);
  EXPECT_LT(largestDifference(weightsAfter(paused, obs, {0, kSecondUs}),
                              weightsAfter(independent, obs, {0, kSecondUs})),
            1e-9);
}

TEST(Decorrelation, EachLandmarkKeepsItsOwnClock) {
  using namespace decorrelation;
  const LandmarkObservation beacon = beaconSeenFromOrigin();
  LandmarkObservation goal;
  goal.landmark = kFirstGoal;
  goal.bearing_rad = 0.05;
  goal.bearing_sigma_rad = 5.0 * kDeg;
  ParticleFilter decorrelated = filterWith(0.3);
  ParticleFilter independent = filterWith(0.0);
  for (ParticleFilter* f : {&decorrelated, &independent}) {
    // The goal a frame after the beacon is its first sighting: it counts in full.
    f->update(std::span(&beacon, 1), kLandmarks, 0);
    f->update(std::span(&goal, 1), kLandmarks, 33'333);
  }
  EXPECT_LT(largestDifference({decorrelated.weights().begin(), decorrelated.weights().end()},
                              {independent.weights().begin(), independent.weights().end()}),
            1e-9);
}

TEST(Decorrelation, ReinitialisingForgetsWhenLandmarksWereSeen) {
  using namespace decorrelation;
  const LandmarkObservation obs = beaconSeenFromOrigin();
  const planning::FieldBounds bounds = ParticleFilterParams{}.bounds;
  // update() draws no random numbers, so both filters draw the same uniform
  // particles; they differ only in that one saw the beacon a frame before.
  ParticleFilter again = filterWith(0.3);
  again.update(std::span(&obs, 1), kLandmarks, 0);
  again.initializeUniform(bounds);
  ParticleFilter fresh = filterWith(0.3);
  fresh.initializeUniform(bounds);
  EXPECT_LT(
      largestDifference(weightsAfter(again, obs, {33'333}), weightsAfter(fresh, obs, {33'333})),
      1e-9);
}

// start_in_yellow_goal: backing out of the goal, its side-wall corner was
// taken for its edge, 7 degrees off the same way for 30 frames. Counted as 30
// independent observations, the filter follows the bias and is sure of it;
// decorrelated it follows less and knows it is unsure: its heading error
// stays within its own spread, so a later landmark can still correct it.
struct HeadingAfterStaring {
  double error_rad = 0.0;
  double spread_rad = 0.0;  // the estimate's own standard deviation
};

HeadingAfterStaring stareAtABiasedGoal(double decorrelation_time_s) {
  const hal::Pose2D start{2.0, 0.3, 0.0};
  ParticleFilterParams p = defaultParams(1000, 91);
  p.decorrelation_time_s = decorrelation_time_s;
  ParticleFilter filter(p);
  filter.initialize(start, {0.05, 0.05, 3.0 * kDeg});
  SimulatedRobot robot(start, 92, 0.05);
  LandmarkObservation biased;
  biased.landmark = kFirstGoal;  // goal_yellow
  biased.bearing_sigma_rad = 5.0 * kDeg;
  for (int i = 0; i < 30; ++i) {
    filter.predict(robot.move({-0.005, 0.0, 0.0}));
    const double dx = kLandmarks[kFirstGoal].x_m - robot.truth().x_m;
    const double dy = kLandmarks[kFirstGoal].y_m - robot.truth().y_m;
    biased.bearing_rad = hal::wrapAngle(std::atan2(dy, dx) - robot.truth().theta_rad + 7.0 * kDeg);
    filter.update(std::span(&biased, 1), kLandmarks, robot.nowUs());
    filter.resample();
  }
  const PoseEstimate e = filter.estimate();
  return {headingError(e.pose, robot.truth()), std::sqrt(e.covariance[8])};
}

TEST(Decorrelation, OneBiasedViewStaredAtLeavesTheFilterUnsureNotWrong) {
  const HeadingAfterStaring independent = stareAtABiasedGoal(0.0);
  const HeadingAfterStaring decorrelated = stareAtABiasedGoal(kLeggedDecorrelationTimeS);
  EXPECT_LT(decorrelated.error_rad, independent.error_rad);
  EXPECT_GT(decorrelated.spread_rad, independent.spread_rad);
  // Measured: 0.071 rad of error against 0.060 of spread; counting every
  // frame, 0.089 against 0.048.
  EXPECT_LT(decorrelated.error_rad, 1.5 * decorrelated.spread_rad);
  EXPECT_GT(independent.error_rad, 1.5 * independent.spread_rad);
}

TEST(Degenerate, InvalidParamsAreRejected) {
  const auto rejects = [](auto mutate, const std::string& naming) {
    ParticleFilterParams p;
    mutate(p);
    const base::Expected<ParticleFilter> filter = ParticleFilter::create(p);
    ASSERT_FALSE(filter.ok()) << naming;
    EXPECT_NE(filter.error().find(naming), std::string::npos) << filter.error();
    EXPECT_FALSE(checkFilterParams(p).ok()) << naming;
  };
  rejects([](ParticleFilterParams& p) { p.count = 0; }, "count");
  rejects([](ParticleFilterParams& p) { p.count = -5; }, "count");
  rejects([](ParticleFilterParams& p) { p.motion.translation_fraction = -0.1; },
          "translation_fraction");
  rejects(
      [](ParticleFilterParams& p) {
        p.motion.rotation_floor_rad = std::numeric_limits<double>::quiet_NaN();
      },
      "rotation_floor_rad");
  rejects([](ParticleFilterParams& p) { p.resample_threshold = 1.5; }, "resample_threshold");
  rejects([](ParticleFilterParams& p) { p.alpha_slow = 0.5, p.alpha_fast = 0.1; }, "alpha_slow");
  rejects([](ParticleFilterParams& p) { p.max_injection_fraction = -0.1; },
          "max_injection_fraction");
  rejects([](ParticleFilterParams& p) { p.observation_floor_log = 0.0; }, "observation_floor_log");
  rejects([](ParticleFilterParams& p) { p.decorrelation_time_s = -0.1; }, "decorrelation_time_s");
  rejects(
      [](ParticleFilterParams& p) {
        p.decorrelation_time_s = std::numeric_limits<double>::infinity();
      },
      "decorrelation_time_s");
  rejects([](ParticleFilterParams& p) { p.bounds.x_min_m = 4.0; }, "bounds");
  const base::Expected<ParticleFilter> fine = ParticleFilter::create(ParticleFilterParams{});
  ASSERT_TRUE(fine.ok());
  EXPECT_EQ(fine.value().particles().size(), 1000u);
  EXPECT_TRUE(checkFilterParams(ParticleFilterParams{}).ok());
}

TEST(Degenerate, ABadStartIsRefusedAndChangesNothing) {
  ParticleFilter filter(defaultParams(10, 1));
  ASSERT_TRUE(filter.initialize({1.0, 0.5, 0.2}, {0.1, 0.1, 0.1}));
  const std::vector<hal::Pose2D> started(filter.particles().begin(), filter.particles().end());
  const auto unchanged = [&] {
    for (size_t i = 0; i < started.size(); ++i) {
      const hal::Pose2D& p = filter.particles()[i];
      if (p.x_m != started[i].x_m || p.y_m != started[i].y_m || p.theta_rad != started[i].theta_rad)
        return false;
    }
    return true;
  };
  EXPECT_FALSE(filter.initialize({0.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}));
  EXPECT_FALSE(filter.initialize({std::numeric_limits<double>::quiet_NaN(), 0.0, 0.0}, {}));
  EXPECT_FALSE(filter.initializeUniform({1.0, -1.0, -2.0, 2.0}));
  EXPECT_FALSE(
      filter.initializeUniform({-1.0, std::numeric_limits<double>::infinity(), -2.0, 2.0}));
  EXPECT_TRUE(unchanged());
  EXPECT_TRUE(filter.initializeUniform({-1.0, 1.0, -2.0, 2.0}));
  EXPECT_FALSE(unchanged());
}

TEST(Degenerate, NoObservationsLeavesWeightsUnchanged) {
  ParticleFilter filter(defaultParams(300, 41));
  filter.initialize({0.0, 0.0, 0.0}, {0.3, 0.3, 0.2});
  LandmarkObservation obs;
  obs.landmark = 4;
  obs.bearing_rad = 0.1;
  ASSERT_EQ(filter.update(std::span(&obs, 1), kLandmarks, 0), 1);
  const std::vector<double> before(filter.weights().begin(), filter.weights().end());
  const double w_slow = filter.wSlow();
  const double w_fast = filter.wFast();
  EXPECT_EQ(filter.update({}, kLandmarks, 1), 0);
  obs.landmark = 99;  // unknown landmark: nothing usable either
  EXPECT_EQ(filter.update(std::span(&obs, 1), kLandmarks, 2), 0);
  for (std::size_t i = 0; i < before.size(); ++i)
    EXPECT_EQ(filter.weights()[i], before[i]);
  EXPECT_EQ(filter.wSlow(), w_slow);
  EXPECT_EQ(filter.wFast(), w_fast);
}

TEST(Degenerate, NanObservationsAreIgnoredNotPropagated) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  LandmarkObservation good;
  good.landmark = 0;
  good.bearing_rad = 0.7;
  good.has_distance = true;
  good.distance_m = 1.5;
  std::vector<LandmarkObservation> bad(5, good);
  bad[0].bearing_rad = nan;
  bad[1].distance_m = nan;
  bad[2].bearing_sigma_rad = 0.0;
  bad[3].distance_sigma_m = -1.0;
  bad[4].landmark = -1;
  std::vector<LandmarkObservation> mixed = bad;
  mixed.insert(mixed.begin() + 2, good);

  ParticleFilter clean(defaultParams(300, 51));
  ParticleFilter dirty(defaultParams(300, 51));
  EXPECT_EQ(clean.update(std::span(&good, 1), kLandmarks, 0), 1);
  EXPECT_EQ(dirty.update(mixed, kLandmarks, 0), 1);
  for (std::size_t i = 0; i < 300; ++i) {
    ASSERT_TRUE(std::isfinite(dirty.weights()[i]));
    EXPECT_EQ(dirty.weights()[i], clean.weights()[i]);
  }
  const PoseEstimate e = dirty.estimate();
  EXPECT_TRUE(std::isfinite(e.pose.x_m) && std::isfinite(e.pose.theta_rad));
}

TEST(Weights, OffFieldParticlesWeighMuchLess) {
  ParticleFilterParams p = defaultParams(400, 61);
  ParticleFilter filter(p);
  // Straddling the goal line at x = 3; a landmark dead ahead fits them all.
  filter.initialize({3.0, 0.0, 0.0}, {0.2, 0.0, 0.0});
  const Landmark far_ahead[] = {{"marker", 50.0, 0.0}};
  LandmarkObservation obs;
  obs.landmark = 0;
  ASSERT_EQ(filter.update(std::span(&obs, 1), far_ahead, 0), 1);
  double inside_w = 0.0;
  double outside_w = 0.0;
  for (std::size_t i = 0; i < filter.particles().size(); ++i) {
    const bool inside = filter.particles()[i].x_m <= 3.0;
    (inside ? inside_w : outside_w) = filter.weights()[i];
  }
  ASSERT_GT(inside_w, 0.0);
  EXPECT_NEAR(outside_w / inside_w, std::exp(p.outside_field_log_penalty), 1e-9);
}

TEST(Resampling, OnlyWhenDegenerateAndThenUniform) {
  ParticleFilter filter(defaultParams(500, 71));
  filter.initialize({0.0, 0.0, 0.0}, {0.5, 0.5, 0.5});
  EXPECT_FALSE(filter.resample());  // uniform weights: N_eff = N
  LandmarkObservation obs;
  obs.landmark = 0;
  obs.bearing_rad = std::atan2(1.95, 1.35);
  obs.bearing_sigma_rad = 0.02;
  obs.has_distance = true;
  obs.distance_m = std::hypot(1.35, 1.95);
  obs.distance_sigma_m = 0.05;
  filter.update(std::span(&obs, 1), kLandmarks, 0);
  ASSERT_LT(filter.effectiveSampleSize(), 0.5 * 500);
  const hal::Pose2D before = filter.estimate().pose;
  EXPECT_TRUE(filter.resample());
  EXPECT_NEAR(filter.effectiveSampleSize(), 500.0, 1e-6);  // first update: nothing injected
  // Systematic resampling keeps the belief: the mean barely moves.
  EXPECT_LT(positionError(filter.estimate().pose, before), 0.03);
}

TEST(Determinism, SameSeedSameParticles) {
  ParticleFilter a(defaultParams(100, 81));
  ParticleFilter b(defaultParams(100, 81));
  SimulatedRobot ra({0.0, 0.0, 0.0}, 82, 0.05);
  SimulatedRobot rb({0.0, 0.0, 0.0}, 82, 0.05);
  for (int i = 0; i < 10; ++i) {
    step(a, ra, {0.02, 0.0, 0.1});
    step(b, rb, {0.02, 0.0, 0.1});
  }
  for (std::size_t i = 0; i < 100; ++i) {
    EXPECT_EQ(a.particles()[i].x_m, b.particles()[i].x_m);
    EXPECT_EQ(a.weights()[i], b.weights()[i]);
  }
}

TEST(Allocation, CycleAllocatesNothingAfterConstruction) {
  ParticleFilter filter(defaultParams(500, 91));
  SimulatedRobot robot({0.0, 0.0, 0.0}, 92, 0.05);
  std::vector<LandmarkObservation> observations;
  observations.reserve(kLandmarks.size());
  std::vector<hal::Odometry> odometry;
  for (int i = 0; i < 20; ++i) {
    odometry.push_back(robot.move({0.02, 0.0, 0.1}));
  }
  const std::vector<LandmarkObservation> seen = robot.observe();
  const int64_t before = autochroma::testing::allocationCount();
  for (const hal::Odometry& o : odometry) {
    filter.predict(o);
    filter.update(seen, kLandmarks, robot.nowUs());
    filter.estimate();
    filter.resample();
  }
  EXPECT_EQ(autochroma::testing::allocationCount(), before);
}

}  // namespace
}  // namespace autochroma::localization
