// The HAL backends `autochroma run` can run on, and what each adds around the
// firmware's loop: its options, its observers of each frame, and its verdict
// at the end. The simulator's verdict judges the map against ground truth;
// a real robot has no ground truth and adds nothing.
//
// Which backends a binary has is chosen at link time: the library that
// defines builtInBackends() (sim_backends.cpp with the simulator,
// no_backends.cpp without), never by #ifdef in the firmware.
#pragma once

#include <chrono>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "app/cli_args.hpp"
#include "app/learning_run.hpp"
#include "base/expected.hpp"
#include "hal/robot.hpp"
#include "robot.pb.h"
#include "world.pb.h"

namespace autochroma::app {

struct RunRequest {
  const world::World& world;
  const Args& args;  // the backend's own options are in here too
  std::string model_name;
  uint64_t seed = 1;
  std::string out_dir;
  std::chrono::steady_clock::time_point started;  // when the command began
  // The robot description (`--robot FILE`), or nullptr for the default robot.
  const robot::Robot* robot = nullptr;
  // Pace the run by the wall clock (`--realtime`, or loop.realtime).
  bool realtime = false;
};

// One run on one backend, from open() to finish().
class RunSession {
 public:
  virtual ~RunSession() = default;
  virtual hal::RobotHal& robot() = 0;
  // The pose the robot is told it starts at.
  virtual hal::Pose2D start() const = 0;
  // Adjusts the learning parameters to the robot (its lens's height).
  virtual void configure(color_learning::ColorLearningParams& /*params*/) {}
  // Adds the backend's observers (traces) to the run's options.
  virtual void observe(RunOptions& /*options*/) {}
  // After the firmware has written its outputs: the backend's own files and
  // summary lines. Returns the names of the files it wrote into out_dir.
  virtual base::Expected<std::vector<std::string>> finish(const RunResult& run) = 0;
};

class RunBackend {
 public:
  virtual ~RunBackend() = default;
  virtual std::string name() const = 0;
  // Its options, as `run --help` lists them.
  virtual std::string help() const = 0;
  virtual ArgSpec options() const = 0;
  virtual base::Expected<std::unique_ptr<RunSession>> open(const RunRequest& request) = 0;
};

// The backends this binary was linked with; the first is the default.
std::span<RunBackend* const> builtInBackends();

}  // namespace autochroma::app
