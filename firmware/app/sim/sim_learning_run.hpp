// A learning run on the simulated legged robot: the world's sim HAL built
// from a seed, the firmware's loop (learning_run.hpp) run on it, and what
// only the simulator knows handed to observers beside each frame, and to the
// result: where the robot truly ended.
#pragma once

#include <functional>
#include <memory>

#include "app/learning_run.hpp"
#include "sim/legged_robot_hal.hpp"
#include "world.pb.h"

namespace autochroma::app {

// One frame as the firmware saw it, with the simulator's truth beside it.
struct SimFrame {
  const FrameTrace& frame;
  const sim::LeggedRobotHal& robot;  // the true pose, the frame's ground truth
};

struct SimRunResult : RunResult {
  hal::Pose2D true_pose;  // where the robot really ended
};

// The world's simulated legged robot at its start pose, its generators drawn
// from `seed`.
base::Expected<std::unique_ptr<sim::LeggedRobotHal>> buildSimRobot(const world::World& world,
                                                                   uint64_t seed);

// The world's start pose and camera, options.seed for the robot's and the
// learner's generators. `on_sim_frame`, when set, sees every frame after
// options.on_frame. A world the simulator cannot build is an error.
base::Expected<SimRunResult> runLearningInSim(
    const world::World& world, const RunOptions& options,
    const std::function<void(const SimFrame&)>& on_sim_frame = {});

}  // namespace autochroma::app
