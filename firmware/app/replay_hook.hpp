// The replay's side of what the recorder's hook added to the HAL's calls
// (run_record.cpp): it sets the recorded parameters over whatever this
// machine's telemetry and params.txt would set, applies each recorded
// operator command where it arrived in the run and checks the firmware
// answers it alike, and at the end checks the run ended as recorded (time,
// frames, the colour map's SHA-256, the final state).
//
// The replay's own telemetry, if any, watches the run as it would a live
// one, on the recorded robot's clock; commands a ground station sends to a
// replay are refused, since they would make it another run.
#pragma once

#include <memory>
#include <string>

#include "app/learning_run.hpp"
#include "log/replay_source.hpp"
#include "record.pb.h"

namespace autochroma::telemetry {
class CommandSink;
}

namespace autochroma::app {

class RunTelemetry;

class ReplayHook final : public RunHook {
 public:
  // `passive_clock` is the one telemetry is given; `telemetry` may be
  // nullptr when the recording holds no commands. With `expect_end`, the
  // recording has the run's end record and it is checked.
  ReplayHook(hal_log::ReplaySource& source, const hal::Clock& passive_clock,
             RunTelemetry* telemetry, bool expect_end);
  ~ReplayHook() override;

  void configure(color_learning::ColorLearningParams& params,
                 planning::PlannerWeights& weights) override;
  void onRunStart(const RunScope& scope) override;
  hsm::Observer* observer() override;
  void onStep() override;
  void onRunEnd(const RunResult& result) override;

  const record::RecordRunEnd& recordedEnd() const { return recorded_end_; }
  uint64_t commandsApplied() const { return commands_; }

 private:
  void applyCommand(const hal_log::Command& command);

  hal_log::ReplaySource& source_;
  const hal::Clock& passive_clock_;
  RunTelemetry* telemetry_;
  bool expect_end_;
  std::unique_ptr<telemetry::CommandSink> refuse_;
  std::unique_ptr<hsm::Observer> observer_;
  const color_learning::Machine* machine_ = nullptr;
  record::RecordRunEnd recorded_end_;
  uint64_t commands_ = 0;
};

}  // namespace autochroma::app
