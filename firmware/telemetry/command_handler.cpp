#include "telemetry/command_handler.hpp"

#include <cmath>

#include "telemetry/mav_constants.hpp"

namespace autochroma::telemetry {

std::optional<link::CommandAck> CommandHandler::handle(const link::FrameView& frame) {
  if (frame.msgid() != link::CommandLong::kId) return std::nullopt;
  const auto command = link::decodeMessage<link::CommandLong>(frame).value();
  const bool for_us =
      (command.target_system == sysid_ || command.target_system == mav::kBroadcast) &&
      (command.target_component == compid_ || command.target_component == mav::kBroadcast);
  if (!for_us) return std::nullopt;
  ++stats_.received;
  CommandResult result;
  if (require_signed_ && !frame.authenticated()) {
    ++stats_.unsigned_refused;
    result = CommandResult::kDenied;
  } else {
    result = execute(command);
  }
  if (result == CommandResult::kAccepted) {
    ++stats_.accepted;
  } else {
    ++stats_.refused;
  }
  return link::CommandAck{.command = command.command,
                          .result = static_cast<uint8_t>(result),
                          .progress = 0,
                          .result_param2 = 0,
                          .target_system = frame.sysid(),
                          .target_component = frame.compid()};
}

CommandResult CommandHandler::execute(const link::CommandLong& command) {
  if (sink_ == nullptr) return CommandResult::kTemporarilyRejected;
  const float p1 = command.param[0];
  switch (command.command) {
    case kCmdStart:
      return sink_->start();
    case kCmdPauseResume:
    case kCmdDoPauseContinue:
      if (p1 == 0.0f) return sink_->pause();
      if (p1 == 1.0f) return sink_->resume();
      return CommandResult::kDenied;  // param1 must be 0 or 1
    case kCmdAbort:
      return sink_->abort();
    case kCmdRelearnColor:
      if (!std::isfinite(p1) || p1 < 0.0f || p1 != std::trunc(p1) || p1 > 1e6f)
        return CommandResult::kDenied;
      return sink_->relearnColor(static_cast<int>(p1));
    case kCmdSaveMap:
      return sink_->saveMap();
    default:
      return CommandResult::kUnsupported;
  }
}

}  // namespace autochroma::telemetry
