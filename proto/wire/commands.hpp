// Our operator commands on the wire: the COMMAND_LONG ids the ground station
// sends and the firmware executes, and the COMMAND_ACK results (MAV_RESULT).
// What each command does is docs/telemetry.md's table; the firmware's
// telemetry::CommandHandler decodes and checks them.
//
//   MAV_CMD_USER_1 (31010)  start
//   MAV_CMD_USER_2 (31011)  pause (param1 = 0) or resume (param1 = 1), as
//                           MAV_CMD_DO_PAUSE_CONTINUE (193), also accepted
//   MAV_CMD_USER_3 (31012)  abort
//   MAV_CMD_USER_4 (31013)  relearn colour param1 (its index, a whole number),
//                           or, with param1 = -1 (kRelearnChanged), relearn
//                           what the light broke: the colours the map-health
//                           monitor finds failed, or every learnt colour when
//                           it finds a global change or none failed (issue 27)
//   MAV_CMD_USER_5 (31014)  save the colour map
#pragma once

#include <cstdint>

namespace autochroma::wire {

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

// kCmdRelearnColor's param1 for "relearn what the light broke"; any other
// negative param1 is DENIED.
inline constexpr int kRelearnChanged = -1;

}  // namespace autochroma::wire
