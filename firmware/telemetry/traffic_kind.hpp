// What the robot sends, and in which order the scheduler serves it when the
// link is short: control and acknowledgements first (an operator waiting on an
// ACK is a person waiting), then state transitions (each happens once and the
// ground station's history needs all of them), then the periodic status and
// pose (the next one replaces a lost one), then colour models, and bulk
// pictures last: they are the largest and the easiest to do without.
#pragma once

#include <cstddef>
#include <cstdint>

namespace autochroma::telemetry {

enum class TrafficKind : uint8_t {
  kHeartbeat,
  kCommandAck,
  kParamValue,
  kStatusText,
  kTransition,
  kEventLog,
  kStatus,
  kPose,
  kDetections,
  kColorModel,
  kColorMapDigest,
  kFreeSpaceMap,
  kThumbnail,
  kFreeSpaceModel,
  kMapHealth,
  kCount
};
inline constexpr size_t kTrafficKinds = static_cast<size_t>(TrafficKind::kCount);

// Lower is served first.
enum class Priority : uint8_t { kControl, kTransition, kPeriodic, kModel, kBulk, kCount };
inline constexpr size_t kPriorities = static_cast<size_t>(Priority::kCount);

constexpr Priority priorityOf(TrafficKind kind) {
  switch (kind) {
    case TrafficKind::kHeartbeat:
    case TrafficKind::kCommandAck:
    case TrafficKind::kParamValue:
    case TrafficKind::kStatusText:
      return Priority::kControl;
    case TrafficKind::kTransition:
    case TrafficKind::kEventLog:
      return Priority::kTransition;
    case TrafficKind::kStatus:
    case TrafficKind::kPose:
    case TrafficKind::kDetections:
    case TrafficKind::kMapHealth:
      return Priority::kPeriodic;
    case TrafficKind::kColorModel:
    case TrafficKind::kColorMapDigest:
    case TrafficKind::kFreeSpaceModel:
      return Priority::kModel;
    case TrafficKind::kFreeSpaceMap:
    case TrafficKind::kThumbnail:
    case TrafficKind::kCount:
      break;
  }
  return Priority::kBulk;
}

constexpr const char* kindName(TrafficKind kind) {
  constexpr const char* kNames[] = {
      "heartbeat",        "command_ack",    "param_value", "statustext",       "transition",
      "event_log",        "status",         "pose",        "detections",       "color_model",
      "color_map_digest", "free_space_map", "thumbnail",   "free_space_model", "map_health"};
  const auto i = static_cast<size_t>(kind);
  return i < kTrafficKinds ? kNames[i] : "?";
}

}  // namespace autochroma::telemetry
