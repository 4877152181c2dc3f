#include "app/localization_test.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/evaluation.hpp"
#include "localization/particle_filter.hpp"
#include "perception/landmarks.hpp"
#include "perception/object_detector.hpp"
#include "planning/world_file.hpp"
#include "sim/renderer.hpp"
#include "sim/sim_robot.hpp"
#include "vision/regions.hpp"
#include "vision/segmentation.hpp"

namespace autochroma::app {
namespace {

constexpr double kArriveM = 0.08;  // the walk ends within this of the point
constexpr double kArriveRad = 0.15;
constexpr double kPointTimeS = 45.0;  // per point
constexpr double kSettleS = 2.0;      // standing, looking around, before it is measured

}  // namespace

LocalizationSummary localizationTest(const world::World& world, const vision::ColorMap& map,
                                     const hal::Pose2D& start, const hal::Pose2D& believed,
                                     uint64_t seed) {
  LocalizationSummary summary;
  const auto scene = sim::buildScene(world);
  if (!scene) return summary;
  const planning::WorldModel model = planning::toWorldModel(world);
  const hal::CameraIntrinsics intrinsics = planning::cameraIntrinsics(world);
  sim::Renderer renderer(scene.value(), intrinsics);
  hal::ManualClock clock;
  sim::SimRobot robot(scene.value(), sim::simRobotParams(world), start,
                      planning::cameraHeight(world), seed);
  sim::SimCamera camera(renderer, robot, clock, seed + 1);
  perception::ObjectDetector detector(perception::buildLandmarkTable(model), intrinsics);

  localization::ParticleFilterParams params;
  params.count = 500;
  params.seed = seed + 2;
  localization::ParticleFilter filter(params);
  filter.initialize(believed, {0.3, 0.3, 0.3});

  vision::LabelImage labels;
  vision::RegionExtractor regions;
  std::vector<perception::Detection> detections;
  std::vector<localization::LandmarkObservation> observations;
  const double dt = 1.0 / intrinsics.frame_rate_hz;
  const auto dt_us = static_cast<int64_t>(dt * 1e6);
  double t = 0.0;
  double seen = 0.0;
  double frames = 0.0;

  const auto cycle = [&](const hal::Pose2D& target, bool walk) {
    // The head sweeps from side to side to see more landmarks.
    robot.setHead({0.9 * std::sin(2 * std::numbers::pi * 0.2 * t), -0.05});
    const auto frame = camera.grab();
    filter.predict(robot.readOdometry());
    if (frame) {
      vision::segmentAndExtract(frame->view(), map, labels, regions, {20, false});
      detector.detect(regions, camera.pose(), detections);
      observations.clear();
      perception::appendObservations(detections, observations);
      seen += static_cast<double>(observations.size());
      ++frames;
      filter.update(observations, detector.landmarks());
      filter.resample();
    }
    const hal::Pose2D est = filter.estimate().pose;
    const double dx = target.x_m - est.x_m;
    const double dy = target.y_m - est.y_m;
    const double dist = std::hypot(dx, dy);
    const double heading = dist > kArriveM ? std::atan2(dy, dx) : target.theta_rad;
    const double turn = hal::wrapAngle(heading - est.theta_rad);
    hal::WalkCommand cmd;
    if (walk) {
      cmd.omega_radps = std::clamp(1.5 * turn, -0.6, 0.6);
      if (dist > kArriveM && std::abs(turn) < 0.4) cmd.vx_mps = std::min(0.2, 0.5 * dist + 0.03);
    }
    robot.walk(cmd);
    clock.advanceUs(dt_us);
    robot.advance(dt);
    t += dt;
    return dist <= kArriveM && std::abs(turn) <= kArriveRad;
  };

  for (const hal::Pose2D& target : testPoints(world)) {
    PointError e;
    e.target = target;
    for (double s = 0; s < kPointTimeS && !e.arrived; s += dt)
      e.arrived = cycle(target, true);
    for (double s = 0; s < kSettleS; s += dt)
      cycle(target, false);
    e.reached = robot.truePose();
    e.x_cm = 100 * std::abs(e.reached.x_m - target.x_m);
    e.y_cm = 100 * std::abs(e.reached.y_m - target.y_m);
    e.theta_deg =
        std::abs(hal::wrapAngle(e.reached.theta_rad - target.theta_rad)) * 180 / std::numbers::pi;
    summary.points.push_back(e);
  }
  summary.ran = !summary.points.empty();
  summary.observations_per_frame = frames > 0 ? seen / frames : 0.0;
  for (const PointError& e : summary.points) {
    summary.x_cm += e.x_cm / static_cast<double>(summary.points.size());
    summary.y_cm += e.y_cm / static_cast<double>(summary.points.size());
    summary.theta_deg += e.theta_deg / static_cast<double>(summary.points.size());
  }
  return summary;
}

}  // namespace autochroma::app
