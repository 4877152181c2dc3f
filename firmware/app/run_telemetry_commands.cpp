// RunTelemetry as the firmware's CommandSink: the operator's commands over
// the link (start, pause, resume, abort, relearn, save), and AUTO_RELEARN set
// during a run. Apart from run_telemetry.cpp, which streams the run.
#include <string>

#include "app/run_telemetry.hpp"
#include "vision/color_map_file.hpp"
#include "wire/mav_constants.hpp"

namespace autochroma::app {

using wire::CommandResult;
namespace cl = color_learning;

CommandResult RunTelemetry::post(cl::EventKind event, bool (*took)(const cl::Machine&)) {
  if (!scope_ || finished_) return CommandResult::kDenied;
  scope_->machine.dispatch(hsm::Event::of(event));
  const bool ok = took(scope_->machine);
  telemetry_->publishEvent(ok ? telemetry::EventLog::INFO : telemetry::EventLog::WARNING,
                           std::string("command ") + scope_->machine.eventName(event) +
                               (ok ? " accepted" : " refused in this state"));
  return ok ? CommandResult::kAccepted : CommandResult::kDenied;
}

CommandResult RunTelemetry::start() {
  if (!scope_ || finished_) return CommandResult::kDenied;
  if (!scope_->machine.isIn(cl::kIdle)) return CommandResult::kDenied;  // already running
  return post(cl::kStart, [](const cl::Machine& m) { return !m.isIn(cl::kIdle); });
}

CommandResult RunTelemetry::pause() {
  if (scope_ && scope_->machine.isIn(cl::kPaused)) return CommandResult::kDenied;
  return post(cl::kPause, [](const cl::Machine& m) { return m.isIn(cl::kPaused); });
}

CommandResult RunTelemetry::resume() {
  // In Fault, resuming is the operator clearing what the joints cannot clear
  // themselves (a servo's overload needs a reboot); the machine leaves Fault
  // by itself once they report well again.
  if (scope_ && scope_->machine.isIn(cl::kFault) && scope_->legs != nullptr) {
    scope_->legs->clearFaults();
    return CommandResult::kAccepted;
  }
  if (!scope_ || !scope_->machine.isIn(cl::kPaused)) return CommandResult::kDenied;
  return post(cl::kResume, [](const cl::Machine& m) { return !m.isIn(cl::kPaused); });
}

CommandResult RunTelemetry::abort() {
  return post(cl::kAbort, [](const cl::Machine& m) { return m.isIn(cl::kAborted); });
}

CommandResult RunTelemetry::relearnColor(int color) {
  if (color == wire::kRelearnChanged) return relearnChanged();
  if (!scope_ || color < 0 || static_cast<size_t>(color) >= scope_->world.colors.size())
    return CommandResult::kDenied;
  // Forgotten and queued again; the colour being learnt now cannot be.
  return scope_->context.requestRelearn(color) ? CommandResult::kAccepted : CommandResult::kDenied;
}

CommandResult RunTelemetry::relearnChanged() {
  if (!scope_ || finished_) return CommandResult::kDenied;
  // The context queues the colours (failed ones, or all on a global change
  // or none failed) and counts the relearning; the next step's MapHealth
  // watch announces it. The machine leaves Operating on Relearn; while it is
  // learning still, the queued colours wait for its next SelectColor.
  const int queued = scope_->context.requestRelearnChanged();
  if (queued == 0) {
    telemetry_->publishEvent(telemetry::EventLog::WARNING,
                             "command relearn changed refused: no colour to relearn");
    return CommandResult::kDenied;
  }
  scope_->machine.dispatch(hsm::Event::of(cl::kRelearn));
  telemetry_->publishEvent(telemetry::EventLog::INFO,
                           "command relearn changed accepted: " + std::to_string(queued) +
                               (queued == 1 ? " colour" : " colours") + " queued");
  return CommandResult::kAccepted;
}

void RunTelemetry::onAutoRelearnSet(bool on) {
  // Loading the parameter files happens before any run: nothing to tell.
  if (!scope_ || finished_) return;
  scope_->context.setAutoRelearn(on);
  telemetry_->publishEvent(telemetry::EventLog::INFO,
                           on ? "AUTO_RELEARN on: a detected light change relearns by itself"
                              : "AUTO_RELEARN off: the map-health monitor only reports");
}

CommandResult RunTelemetry::saveMap() {
  if (!scope_) return CommandResult::kTemporarilyRejected;
  const std::string path =
      (settings_.out_dir.empty() ? std::string(".") : settings_.out_dir) + "/colormap.bin";
  if (auto saved = vision::saveColorMap(scope_->map, path); !saved) {
    telemetry_->publishStatusText(wire::mav::kSeverityError, saved.error());
    return CommandResult::kFailed;
  }
  telemetry_->publishEvent(telemetry::EventLog::INFO, "saved " + path);
  return CommandResult::kAccepted;
}

}  // namespace autochroma::app
