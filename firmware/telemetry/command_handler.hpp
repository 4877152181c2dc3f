// Operator commands over COMMAND_LONG, answered with COMMAND_ACK. The handler
// decodes and checks; what a command does is the app's business, behind
// CommandSink, so this file knows nothing of the state machine.
//
//   MAV_CMD_USER_1 (31010)  start
//   MAV_CMD_USER_2 (31011)  pause (param1 = 0) or resume (param1 = 1), as
//                           MAV_CMD_DO_PAUSE_CONTINUE (193), also accepted
//   MAV_CMD_USER_3 (31012)  abort
//   MAV_CMD_USER_4 (31013)  relearn colour param1 (its index, a whole number)
//   MAV_CMD_USER_5 (31014)  save the colour map
//
// Any other command is UNSUPPORTED. Commands for another system or component
// get no answer (a MAVLink router may deliver them to us). With signing
// required, an unsigned or unverified command is DENIED and counted.
#pragma once

#include <cstdint>
#include <optional>

#include "link/frame.hpp"
#include "link/messages.hpp"

namespace autochroma::telemetry {

// MAV_RESULT.
enum class CommandResult : uint8_t {
  kAccepted = 0,
  kTemporarilyRejected = 1,
  kDenied = 2,
  kUnsupported = 3,
  kFailed = 4,
};

inline constexpr uint16_t kCmdStart = 31010;
inline constexpr uint16_t kCmdPauseResume = 31011;
inline constexpr uint16_t kCmdAbort = 31012;
inline constexpr uint16_t kCmdRelearnColor = 31013;
inline constexpr uint16_t kCmdSaveMap = 31014;
inline constexpr uint16_t kCmdDoPauseContinue = 193;

class CommandSink {
 public:
  virtual ~CommandSink() = default;
  virtual CommandResult start() = 0;
  virtual CommandResult pause() = 0;
  virtual CommandResult resume() = 0;
  virtual CommandResult abort() = 0;
  virtual CommandResult relearnColor(int color) = 0;
  virtual CommandResult saveMap() = 0;
};

struct CommandStats {
  uint64_t received = 0;  // addressed to us
  uint64_t accepted = 0;
  uint64_t refused = 0;  // any other result
  uint64_t unsigned_refused = 0;
};

class CommandHandler {
 public:
  CommandHandler(uint8_t sysid, uint8_t compid) : sysid_(sysid), compid_(compid) {}

  // Not owned; without a sink every command is TEMPORARILY_REJECTED.
  void setSink(CommandSink* sink) { sink_ = sink; }
  void setRequireSigned(bool require) { require_signed_ = require; }

  // The ACK for a COMMAND_LONG addressed to us; nullopt for anything else.
  std::optional<link::CommandAck> handle(const link::FrameView& frame);

  const CommandStats& stats() const { return stats_; }

 private:
  CommandResult execute(const link::CommandLong& command);

  uint8_t sysid_;
  uint8_t compid_;
  CommandSink* sink_ = nullptr;
  bool require_signed_ = false;
  CommandStats stats_;
};

}  // namespace autochroma::telemetry
