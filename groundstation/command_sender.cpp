#include "groundstation/command_sender.hpp"

#include "wire/commands.hpp"

namespace autochroma::groundstation {

const char* commandName(Command command) {
  switch (command) {
    case Command::kStart:
      return "start";
    case Command::kPause:
      return "pause";
    case Command::kResume:
      return "resume";
    case Command::kAbort:
      return "abort";
    case Command::kRelearnColor:
      return "relearn";
    case Command::kSaveMap:
      return "save map";
    case Command::kRelearnChanged:
      return "relearn changed";
  }
  return "?";
}

const char* commandNameById(uint16_t id) {
  switch (id) {
    case wire::kCmdStart:
      return "start";
    case wire::kCmdPauseResume:
      return "pause/resume";
    case wire::kCmdAbort:
      return "abort";
    case wire::kCmdRelearnColor:
      return "relearn";
    case wire::kCmdSaveMap:
      return "save map";
    case wire::kCmdDoPauseContinue:
      return "pause/continue";
    default:
      return "command";
  }
}

const char* mavResultName(uint8_t result) {
  switch (static_cast<wire::CommandResult>(result)) {
    case wire::CommandResult::kAccepted:
      return "ACCEPTED";
    case wire::CommandResult::kTemporarilyRejected:
      return "TEMPORARILY_REJECTED";
    case wire::CommandResult::kDenied:
      return "DENIED";
    case wire::CommandResult::kUnsupported:
      return "UNSUPPORTED";
    case wire::CommandResult::kFailed:
      return "FAILED";
  }
  return "UNKNOWN";
}

void CommandSender::send(Command command, int64_t now_us, int color) {
  CommandRecord record;
  record.label = commandName(command);
  switch (command) {
    case Command::kStart:
      record.id = wire::kCmdStart;
      break;
    case Command::kPause:
      record.id = wire::kCmdPauseResume;
      record.params[0] = 0.0f;
      break;
    case Command::kResume:
      record.id = wire::kCmdPauseResume;
      record.params[0] = 1.0f;
      break;
    case Command::kAbort:
      record.id = wire::kCmdAbort;
      break;
    case Command::kRelearnColor:
      record.id = wire::kCmdRelearnColor;
      record.params[0] = static_cast<float>(color);
      record.label += " " + std::to_string(color);
      break;
    case Command::kSaveMap:
      record.id = wire::kCmdSaveMap;
      break;
    case Command::kRelearnChanged:
      record.id = wire::kCmdRelearnColor;
      record.params[0] = static_cast<float>(wire::kRelearnChanged);
      break;
  }
  for (CommandRecord& old : history_) {
    if (old.id == record.id && old.phase == CommandRecord::Phase::kPending) {
      old.phase = CommandRecord::Phase::kTimedOut;  // superseded: no longer waited for
      old.done_us = now_us;
    }
  }
  record.first_sent_us = now_us;
  history_.push_back(record);
  while (history_.size() > kHistory)
    history_.pop_front();
  transmit(history_.back(), now_us);
}

void CommandSender::transmit(CommandRecord& record, int64_t now_us) {
  link::CommandLong message;
  message.target_system = config_.target_system;
  message.target_component = config_.target_component;
  message.command = record.id;
  // MAVLink: 0 for the first transmission, +1 for each retransmission.
  message.confirmation = static_cast<uint8_t>(record.attempts);
  message.param = record.params;
  out_.send(sender_.encode(message));
  ++record.attempts;
  record.last_sent_us = now_us;
}

void CommandSender::tick(int64_t now_us) {
  for (CommandRecord& r : history_) {
    if (r.phase != CommandRecord::Phase::kPending) continue;
    if (now_us - r.last_sent_us < config_.retry_interval_us) continue;
    if (r.attempts >= config_.max_attempts) {
      r.phase = CommandRecord::Phase::kTimedOut;
      r.done_us = now_us;
    } else {
      transmit(r, now_us);
    }
  }
}

void CommandSender::onDecoded(const Decoded& decoded) {
  const auto* ack = std::get_if<link::CommandAck>(&decoded.message);
  if (ack == nullptr) return;
  // An ACK for another ground station (seen while forwarding) is not ours.
  if (ack->target_system != 0 && ack->target_system != sender_.sysid()) return;
  // Oldest pending of that id first: acks come back in order.
  for (CommandRecord& r : history_) {
    if (r.id == ack->command && r.phase == CommandRecord::Phase::kPending) {
      r.phase = CommandRecord::Phase::kAcked;
      r.result = ack->result;
      r.done_us = decoded.received_us;
      return;
    }
  }
}

}  // namespace autochroma::groundstation
