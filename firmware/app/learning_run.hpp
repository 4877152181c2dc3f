// One autonomous learning run: Algorithm 1 on a robot's HAL, from the start
// pose to Done, a camera frame per control cycle. The loop knows the robot
// only as a hal::RobotHal: the simulator's (whose cycles end when the world
// has moved on, so a run takes as long as the computer needs) or a real one's.
// What only a simulator knows (the true pose, ground truth) reaches its
// observers on the simulator side (sim_learning_run.hpp), never this loop.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/cycle_timing.hpp"
#include "base/expected.hpp"
#include "color_learning/color_learning_machine.hpp"
#include "color_learning/robot_context.hpp"
#include "hal/robot.hpp"
#include "learning/color_learner.hpp"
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

// After learning (--operate): a colour's health changed, or a relearning
// began (`relearning` set, `color` the colours it queued).
struct HealthChange {
  double sim_time_s = 0.0;
  std::string color;
  learning::ColorHealthState from = learning::ColorHealthState::kUnknown;
  learning::ColorHealthState to = learning::ColorHealthState::kUnknown;
  double share = 0.0, baseline_share = 0.0;
  bool relearning = false;
  bool global = false;       // a relearning of every colour
  bool by_operator = false;  // asked for, not automatic
  bool retry = false;        // colours not learnt, tried again
};

// One camera frame of a run, as the machine saw it: what `run --trace` logs.
struct FrameTrace {
  double sim_time_s = 0.0;  // the robot's clock
  const std::string& path;  // the machine's active state path
  const color_learning::RobotContext& context;
  const vision::ColorMap& map;  // as the frame was segmented with it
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
  const WorkHistogram& timing;      // each cycle's work so far
  hal::Locomotion* legs = nullptr;  // a fault's reason; the operator clears faults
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
  std::function<void(const HealthChange&)> on_health_change;
  RunHook* hook = nullptr;  // not owned
  // Polled once per cycle: set, the loop stops all motion and ends the run
  // (RunResult::interrupted) so that its state is saved (stop_signal.hpp).
  const std::atomic<bool>* stop = nullptr;
  // Called once per control cycle after its work: a watchdog's ping, so that
  // a hung loop is restarted (the service's WatchdogSec; issue 26).
  std::function<void()> watchdog;
  // Colours validated in an earlier run (firmware/state/): known from the
  // start, so Algorithm 1 goes on with the others; all known, it is Done at once.
  std::vector<learning::RestoredColor> restored;
  // Where the interrupted run stood at its last validation: the first colour
  // is chosen as from there (RobotContext::planNextColorFrom); the robot
  // still walks from `start`.
  std::optional<hal::Pose2D> plan_from;
  // After learning, work on (Operating: patrol, watch the map's health,
  // relearn what a change of light breaks) until stopped or max_sim_time_s,
  // rather than end at Done (issue 27).
  bool operate = false;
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
  // Learning reached its end before max_sim_time_s: Done, or Operating.
  bool finished = false;
  double learning_done_s = -1.0;  // robot time when it first began Operating
  bool interrupted = false;       // ended early by RunOptions::stop
  double sim_time_s = 0.0;
  double wall_time_s = 0.0;
  int64_t frames = 0;
  std::vector<ColorOutcome> colors;
  std::vector<vision::ColorModel> models;
  std::unique_ptr<vision::ColorMap> map;
  hal::Pose2D believed_pose;  // where it thinks it ended
  CycleTiming timing;         // the loop's work per cycle, and overruns
  int64_t peak_rss_kib = 0;   // the process's peak resident set so far
  // Every time the joints went into fault, and what their backend said.
  struct Fault {
    double at_s = 0.0;  // robot time since the run began
    std::string reason;
  };
  std::vector<Fault> joint_faults;
};

// The process's peak resident set size in KiB (getrusage), 0 if unknown.
int64_t peakRssKib();

// The colour-learning parameters for a world: its camera and policy.
color_learning::ColorLearningParams learningParams(const world::World& world,
                                                   learning::ModelPolicy policy);

// Runs on `robot` from `start`, which the robot is told (a known start pose)
// until Done, Aborted or max_sim_time_s on the robot's clock. A robot with no
// camera is an error.
base::Expected<RunResult> runLearning(hal::RobotHal& robot, const planning::WorldModel& world,
                                      const hal::Pose2D& start,
                                      const color_learning::ColorLearningParams& params,
                                      const RunOptions& options);

// Seed 000's planning success: the run finished and every colour the world
// says localisation needs was learnt and validated.
bool planningSuccess(const world::World& world, const RunResult& run);

}  // namespace autochroma::app
