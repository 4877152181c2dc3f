// Operator commands over COMMAND_LONG, answered with COMMAND_ACK. The handler
// decodes and checks; what a command does is the app's business, behind
// CommandSink, so this file knows nothing of the state machine. The ids and
// results are the wire's (proto/wire/commands.hpp).
//
// Any other command is UNSUPPORTED. Commands for another system or component
// get no answer (a MAVLink router may deliver them to us). With signing
// required, an unsigned or unverified command is DENIED and counted.
#pragma once

#include <cstdint>
#include <optional>

#include "link/frame.hpp"
#include "link/messages.hpp"
#include "wire/commands.hpp"

namespace autochroma::telemetry {

class CommandSink {
 public:
  virtual ~CommandSink() = default;
  virtual wire::CommandResult start() = 0;
  virtual wire::CommandResult pause() = 0;
  virtual wire::CommandResult resume() = 0;
  virtual wire::CommandResult abort() = 0;
  // A colour's index, or wire::kRelearnChanged: what the light broke.
  virtual wire::CommandResult relearnColor(int color) = 0;
  virtual wire::CommandResult saveMap() = 0;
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
  wire::CommandResult execute(const link::CommandLong& command);

  uint8_t sysid_;
  uint8_t compid_;
  CommandSink* sink_ = nullptr;
  bool require_signed_ = false;
  CommandStats stats_;
};

}  // namespace autochroma::telemetry
