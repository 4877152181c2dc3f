// Perception feeding localisation: a robot standing at a known pose sweeps its
// head across the drawn field, and the particle filter, started lost, settles
// on the truth from the detector's observations alone.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "localization/particle_filter.hpp"
#include "perception/landmarks.hpp"
#include "perception/object_detector.hpp"
#include "scene.hpp"
#include "support/default_field.hpp"

namespace autochroma::perception {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

TEST(PerceptionToLocalization, FilterConvergesOnTheTruePose) {
  const planning::WorldModel world = autochroma::testing::defaultField();
  ObjectDetector detector(buildLandmarkTable(world), hal::CameraIntrinsics{});
  std::vector<Detection> found;
  std::vector<localization::LandmarkObservation> observations;

  struct Case {
    hal::Pose2D truth;   // where the robot starts walking
    hal::Pose2D guess;   // where the filter is told it starts
    hal::Odometry step;  // one frame's walk, told to the filter exactly
  };
  const Case cases[] = {
      {{0.5, -0.4, 0.3}, {0.9, -0.1, 0.6}, {0.02, 0.0, 0.01}},
      {{-1.2, 0.8, 2.5}, {-1.5, 0.4, 2.2}, {0.01, 0.01, -0.01}},
      {{1.8, 1.0, -2.0}, {1.4, 1.3, -1.7}, {0.0, 0.0, 0.02}},
  };
  for (const Case& c : cases) {
    hal::Pose2D truth = c.truth;
    SCOPED_TRACE("truth (" + std::to_string(truth.x_m) + ", " + std::to_string(truth.y_m) + ", " +
                 std::to_string(truth.theta_rad) + ")");
    localization::ParticleFilterParams params;
    params.bounds = world.bounds;
    params.seed = 11;
    localization::ParticleFilter filter(params);
    // Half a metre and 20 degrees out, with a belief wide enough to hold the truth.
    filter.initialize(c.guess, {0.4, 0.4, 0.4});

    int used = 0;
    const double pans[] = {-1.2, -0.6, 0.0, 0.6, 1.2, 0.6, 0.0, -0.6};
    for (int frame = 0; frame < 24; ++frame) {
      truth = hal::compose(truth, c.step);
      filter.predict(c.step);
      autochroma::testing::Scene scene(truth, {0.18, pans[frame % 8], -0.05});
      scene.drawWorld(world);
      detector.detect(scene.regions(), scene.lens(), found);
      observations.clear();
      appendObservations(found, observations);
      used += filter.update(observations, detector.landmarks(), frame * 33'333);
      filter.resample();
    }
    EXPECT_GE(used, 12);
    const localization::PoseEstimate estimate = filter.estimate();
    EXPECT_LT(std::hypot(estimate.pose.x_m - truth.x_m, estimate.pose.y_m - truth.y_m), 0.15);
    EXPECT_LT(std::abs(hal::wrapAngle(estimate.pose.theta_rad - truth.theta_rad)), 5 * kDeg);
  }
}

}  // namespace
}  // namespace autochroma::perception
