// `autochroma run --record FILE`: the run's sensor log (docs/record_replay.md).
// The recorder wraps the backend's robot in a recording RobotHal
// (hal/log/recording_robot.hpp), and the run's hook in one that adds what a
// replay needs besides the HAL's calls: the parameters as the run used them
// (after telemetry and params.txt), operator commands where they arrived,
// and the run's outcome. The firmware is handed the wrappers and knows
// nothing of the recording.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "base/expected.hpp"
#include "hal/robot.hpp"
#include "log/log_writer.hpp"
#include "log/recording_robot.hpp"
#include "world.pb.h"

namespace autochroma::telemetry {
class Telemetry;
class CommandSink;
}  // namespace autochroma::telemetry

namespace autochroma::app {

class RunTelemetry;

// What the command line knows about the run, for the log's header (the
// rest comes from its RunOptions).
struct RecordRequest {
  std::string path;
  const world::World& world;
  std::string world_path;
  std::string model;  // the policy's command-line name
  hal::Pose2D start;
  std::string hal;
  std::vector<std::string> argv;
  bool compress_frames = false;  // deflate frames: half the size, ~1.2 ms a frame
};

class RunRecorder {
 public:
  // Opens (or appends to) the log and writes the run's header: the seed,
  // time limit and observers of `options`, whose hook (or nullptr) the
  // recorder's hook passes every call to. `telemetry`, if the run has it, is
  // where operator commands arrive; they are recorded on their way to it.
  static base::Expected<std::unique_ptr<RunRecorder>> open(const RecordRequest& request,
                                                           const RunOptions& options,
                                                           hal::RobotHal& inner,
                                                           RunTelemetry* telemetry);
  ~RunRecorder();

  // What the run is to be given instead of the backend's robot and the hook.
  hal::RobotHal& robot() { return *robot_; }
  RunHook* hook() { return hook_.get(); }
  // The stop flag the run is to poll instead of `signal_flag`: a stop
  // request is recorded where the loop sees it, as a cycle ends.
  const std::atomic<bool>* stopFlag(const std::atomic<bool>* signal_flag) {
    return robot_->mirrorStop(signal_flag);
  }

  // "record: FILE (new)" or "record: FILE: appending after 2 runs, cut a
  // torn tail of 812 bytes at byte 123 (why)".
  std::string banner() const;
  // Closes the log (sync) and says what it holds: size, rate, frames; or
  // why recording stopped early.
  std::string finish();

 private:
  RunRecorder() = default;

  std::string path_;
  hal_log::AppendReport appended_;
  std::unique_ptr<hal_log::LogWriter> writer_;
  std::unique_ptr<hal_log::RecordingRobotHal> robot_;
  std::unique_ptr<telemetry::CommandSink> commands_;
  std::unique_ptr<RunHook> hook_;
  uint64_t bytes_at_start_ = 0;
  double run_time_s_ = 0.0;  // the robot's time the run took, from its end
};

}  // namespace autochroma::app
