#include "telemetry/command_handler.hpp"

#include <cmath>

#include "wire/mav_constants.hpp"

namespace autochroma::telemetry {

std::optional<link::CommandAck> CommandHandler::handle(const link::FrameView& frame) {
  if (frame.msgid() != link::CommandLong::kId) return std::nullopt;
  const auto command = link::decodeMessage<link::CommandLong>(frame).value();
  const bool for_us =
      (command.target_system == sysid_ || command.target_system == wire::mav::kBroadcast) &&
      (command.target_component == compid_ || command.target_component == wire::mav::kBroadcast);
  if (!for_us) return std::nullopt;
  ++stats_.received;
  wire::CommandResult result;
  if (require_signed_ && !frame.authenticated()) {
    ++stats_.unsigned_refused;
    result = wire::CommandResult::kDenied;
  } else {
    result = execute(command);
  }
  if (result == wire::CommandResult::kAccepted) {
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

wire::CommandResult CommandHandler::execute(const link::CommandLong& command) {
  if (sink_ == nullptr) return wire::CommandResult::kTemporarilyRejected;
  const float p1 = command.param[0];
  switch (command.command) {
    case wire::kCmdStart:
      return sink_->start();
    case wire::kCmdPauseResume:
    case wire::kCmdDoPauseContinue:
      if (p1 == 0.0f) return sink_->pause();
      if (p1 == 1.0f) return sink_->resume();
      return wire::CommandResult::kDenied;  // param1 must be 0 or 1
    case wire::kCmdAbort:
      return sink_->abort();
    case wire::kCmdRelearnColor:
      // A colour's index, or -1 for what the light broke (commands.hpp).
      if (p1 == static_cast<float>(wire::kRelearnChanged))
        return sink_->relearnColor(wire::kRelearnChanged);
      if (!std::isfinite(p1) || p1 < 0.0f || p1 != std::trunc(p1) || p1 > 1e6f)
        return wire::CommandResult::kDenied;
      return sink_->relearnColor(static_cast<int>(p1));
    case wire::kCmdSaveMap:
      return sink_->saveMap();
    default:
      return wire::CommandResult::kUnsupported;
  }
}

}  // namespace autochroma::telemetry
