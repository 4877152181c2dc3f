// Operator commands as COMMAND_LONG, retried until the vehicle's COMMAND_ACK
// or a timeout (the MAVLink command protocol: the same command again with
// `confirmation` counting the retransmissions). Signed when the identity has a
// key. Time is passed in, so tests drive the retries by hand.
#pragma once

#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "groundstation/decoder.hpp"
#include "groundstation/frame_out.hpp"

namespace autochroma::groundstation {

// Our MAV_CMD_USER_* commands (proto/wire/commands.hpp).
// kRelearnChanged is kRelearnColor with param1 -1: relearn what the light broke.
enum class Command { kStart, kPause, kResume, kAbort, kRelearnColor, kSaveMap, kRelearnChanged };
const char* commandName(Command command);
const char* commandNameById(uint16_t id);
const char* mavResultName(uint8_t result);

struct CommandConfig {
  int64_t retry_interval_us = 700'000;
  int max_attempts = 4;  // then the command has timed out
  uint8_t target_system = 1;
  uint8_t target_component = 1;
};

struct CommandRecord {
  enum class Phase { kPending, kAcked, kTimedOut };
  uint16_t id = 0;
  std::string label;  // "pause", "relearn 2"
  Phase phase = Phase::kPending;
  uint8_t result = 0;  // MAV_RESULT once acked
  int attempts = 0;
  int64_t first_sent_us = 0;
  int64_t last_sent_us = 0;
  int64_t done_us = 0;
  std::array<float, 7> params{};
};

class CommandSender final : public DecodeListener {
 public:
  static constexpr size_t kHistory = 8;

  CommandSender(link::Sender& sender, FrameOut& out, CommandConfig config = {})
      : sender_(sender), out_(out), config_(config) {}

  // Sends now; `color` is the colour index for kRelearnColor. A command of the
  // same id still pending is replaced (its retries stop).
  void send(Command command, int64_t now_us, int color = 0);
  void tick(int64_t now_us);

  void onDecoded(const Decoded& decoded) override;

  // Newest last.
  const std::deque<CommandRecord>& history() const { return history_; }
  const CommandConfig& config() const { return config_; }
  void setTarget(uint8_t system, uint8_t component) {
    config_.target_system = system;
    config_.target_component = component;
  }

 private:
  void transmit(CommandRecord& record, int64_t now_us);

  link::Sender& sender_;
  FrameOut& out_;
  CommandConfig config_;
  std::deque<CommandRecord> history_;
};

}  // namespace autochroma::groundstation
