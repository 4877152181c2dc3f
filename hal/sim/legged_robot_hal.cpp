#include "sim/legged_robot_hal.hpp"

#include <utility>

namespace autochroma::sim {

base::Expected<std::unique_ptr<LeggedRobotHal>> LeggedRobotHal::build(
    const world::World& world, const LeggedRobotSetup& setup) {
  auto scene = buildScene(world);
  if (!scene) return base::Error{scene.error()};
  return std::unique_ptr<LeggedRobotHal>(
      new LeggedRobotHal(std::move(scene).value(), world, setup));
}

LeggedRobotHal::LeggedRobotHal(Scene scene, const world::World& world,
                               const LeggedRobotSetup& setup)
    : scene_(std::move(scene)),
      renderer_(scene_, setup.camera),
      schedule_(world),
      robot_(scene_, simRobotParams(world), setup.start, setup.lens_height_m, setup.seed * 3 + 1),
      camera_(renderer_, robot_, clock_, setup.seed * 3 + 2, &schedule_) {}

void LeggedRobotHal::endCycle(double period_s) {
  clock_.advanceUs(static_cast<int64_t>(period_s * 1e6));
  robot_.advance(period_s);
}

}  // namespace autochroma::sim
