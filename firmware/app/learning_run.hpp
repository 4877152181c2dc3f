// One autonomous learning run in the simulator: Algorithm 1 on the sim HAL,
// from the world's start pose to Done, with a manual clock stepped a camera
// frame at a time, so a run takes as long as the computer needs and not as
// long as the robot would.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "color_learning/color_learning_machine.hpp"
#include "color_learning/robot_context.hpp"
#include "learning/color_learner.hpp"
#include "sim/renderer.hpp"
#include "sim/sim_robot.hpp"
#include "vision/color_map.hpp"
#include "world.pb.h"

namespace autochroma::app {

// A state change, as the run prints it.
struct StateChange {
  double sim_time_s = 0.0;
  std::string path;   // "Learning > LearningColor > Moving"
  std::string color;  // the colour being learnt, or ""
  int learnt = 0;     // colours validated so far
  int total = 0;
};

// One camera frame of a run, as the machine saw it: what `run --trace` logs.
struct FrameTrace {
  double sim_time_s = 0.0;
  const std::string& path;  // the machine's active state path
  const color_learning::RobotContext& context;
  const sim::SimRobot& robot;
  const sim::RenderedView& view;  // the frame and its ground truth
  const vision::ColorMap& map;    // as the frame was segmented with it
};

struct RunResult;

// What a RunHook may look at (and, for the machine, post events to) while a
// run lives: from onRunStart until onRunEnd returns.
struct RunScope {
  color_learning::Machine& machine;
  color_learning::RobotContext& context;  // mutable only for operator commands
  const hal::Clock& clock;
  const vision::ColorMap& map;
  const planning::WorldModel& world;
};

// A participant inside the run's loop, such as telemetry: it may adjust the
// parameters before the run is built, observes the machine, is called once
// per control step, and sees the result.
class RunHook {
 public:
  virtual ~RunHook() = default;
  virtual void configure(color_learning::ColorLearningParams& /*params*/,
                         planning::PlannerWeights& /*weights*/) {}
  virtual void onRunStart(const RunScope& scope) = 0;
  // Gets every machine event besides the run's own state printer.
  virtual hsm::Observer* observer() { return nullptr; }
  virtual void onStep() = 0;
  virtual void onRunEnd(const RunResult& result) = 0;
};

struct RunOptions {
  learning::ModelPolicy policy = learning::ModelPolicy::kGaussHist;
  uint64_t seed = 1;
  double max_sim_time_s = 900.0;  // a run that has not finished by then is stopped
  std::function<void(const StateChange&)> on_state_change;
  std::function<void(const FrameTrace&)> on_frame;  // after each frame's events
  RunHook* hook = nullptr;                          // not owned
};

struct ColorOutcome {
  std::string name;
  std::string model;  // "gaussian", "histogram" or "none"
  double p_value = -1.0;
  size_t samples = 0;
  int attempts = 0;
  bool valid = false;
  size_t storage_bytes = 0;
  double learnt_at_s = -1.0;
};

struct RunResult {
  bool finished = false;  // reached Done before max_sim_time_s
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  int64_t frames = 0;
  std::vector<ColorOutcome> colors;
  std::vector<vision::ColorModel> models;
  std::unique_ptr<vision::ColorMap> map;
  hal::Pose2D true_pose;      // where the robot ended
  hal::Pose2D believed_pose;  // where it thinks it is
};

// The colour-learning parameters for a world: its camera and policy.
color_learning::ColorLearningParams learningParams(const world::World& world,
                                                   learning::ModelPolicy policy);

RunResult runLearning(const world::World& world, const RunOptions& options);

// Seed 000's planning success: the run finished and every colour the world
// says localisation needs was learnt and validated.
bool planningSuccess(const world::World& world, const RunResult& run);

}  // namespace autochroma::app
