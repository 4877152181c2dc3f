#include "sim/wheeled_robot_hal.hpp"

#include <cmath>
#include <utility>

namespace autochroma::sim {
namespace {

hal::Pose2D startOf(const world::World& world) {
  return {world.start().x_m(), world.start().y_m(), world.start().theta_deg() * M_PI / 180.0};
}

}  // namespace

base::Expected<std::unique_ptr<WheeledRobotHal>> WheeledRobotHal::build(
    const world::World& world, const WheeledRobotSetup& setup) {
  auto scene = buildScene(world);
  if (!scene) return base::Error{world.name() + ": " + scene.error()};
  return std::unique_ptr<WheeledRobotHal>(
      new WheeledRobotHal(std::move(scene).value(), world, setup));
}

WheeledRobotHal::WheeledRobotHal(Scene scene, const world::World& world,
                                 const WheeledRobotSetup& setup)
    : scene_(std::move(scene)),
      wheeled_(sim::wheeledParams(world)),
      laser_params_(sim::laserParams(world)),
      schedule_(world),
      robot_(scene_, wheeled_, setup.start ? *setup.start : startOf(world), setup.seed * 7919 + 1),
      renderer_(scene_, setup.omni, omniBody(wheeled_)),
      camera_(renderer_, robot_, clock_, setup.seed * 104729 + 2, &schedule_),
      laser_(scene_, laser_params_, robot_, clock_, setup.seed * 1299709 + 3),
      bumper_(robot_),
      has_laser_(setup.laser) {}

void WheeledRobotHal::endCycle(double period_s) {
  robot_.advance(period_s);
  bumper_.latch();
  if (robot_.stalled()) stalled_s_ += period_s;
  clock_.advanceSeconds(period_s);
}

}  // namespace autochroma::sim
