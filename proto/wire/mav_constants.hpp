// The few common-dialect enum values both ends use (mavlink common.xml /
// minimal.xml): vehicle type and state in HEARTBEAT, parameter types, STATUSTEXT
// severities and the broadcast address.
#pragma once

#include <cstdint>

namespace autochroma::wire::mav {

// MAV_TYPE, MAV_AUTOPILOT, MAV_MODE_FLAG, MAV_STATE.
inline constexpr uint8_t kTypeGroundRover = 10;
inline constexpr uint8_t kAutopilotInvalid = 8;  // not a flight controller
inline constexpr uint8_t kModeFlagCustomModeEnabled = 1;
inline constexpr uint8_t kStateStandby = 3;
inline constexpr uint8_t kStateActive = 4;

// MAV_PARAM_TYPE.
inline constexpr uint8_t kParamTypeInt32 = 6;
inline constexpr uint8_t kParamTypeReal32 = 9;

// MAV_SEVERITY.
inline constexpr uint8_t kSeverityError = 3;
inline constexpr uint8_t kSeverityWarning = 4;
inline constexpr uint8_t kSeverityInfo = 6;

// MAV_COMP_ID_ALL / a broadcast target system.
inline constexpr uint8_t kBroadcast = 0;

}  // namespace autochroma::wire::mav
