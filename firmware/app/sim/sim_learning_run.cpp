#include "app/sim/sim_learning_run.hpp"

#include <utility>

#include "world/world_file.hpp"

namespace autochroma::app {

base::Expected<std::unique_ptr<sim::LeggedRobotHal>> buildSimRobot(const world::World& world,
                                                                   uint64_t seed) {
  sim::LeggedRobotSetup setup;
  setup.camera = planning::cameraIntrinsics(world);
  setup.start = planning::startPose(world);
  setup.lens_height_m = planning::cameraHeight(world);
  setup.seed = seed;
  auto built = sim::LeggedRobotHal::build(world, setup);
  if (!built) return base::Error{world.name() + ": " + built.error()};
  return built;
}

base::Expected<SimRunResult> runLearningInSim(
    const world::World& world, const RunOptions& options,
    const std::function<void(const SimFrame&)>& on_sim_frame) {
  auto built = buildSimRobot(world, options.seed);
  if (!built) return base::Error{built.error()};
  sim::LeggedRobotHal& robot = *built.value();

  RunOptions with_truth = options;
  if (on_sim_frame) {
    with_truth.on_frame = [&](const FrameTrace& f) {
      if (options.on_frame) options.on_frame(f);
      on_sim_frame(SimFrame{f, robot});
    };
  }
  auto ran = app::runLearning(robot, planning::toWorldModel(world), planning::startPose(world),
                              learningParams(world, options.policy), with_truth);
  if (!ran) return base::Error{ran.error()};
  SimRunResult result;
  static_cast<RunResult&>(result) = std::move(ran).value();
  result.true_pose = robot.robot().truePose();
  return result;
}

}  // namespace autochroma::app
