// Where the app reports a state machine's transitions to telemetry: the ids
// (HEARTBEAT.custom_mode follows `to_state`) and the names for people. The app
// adapts its machine's observer to this (firmware/app/run_telemetry.cpp,
// freespace_telemetry.cpp), so telemetry links no state-machine engine.
#pragma once

#include <cstdint>
#include <string>

namespace autochroma::telemetry {

struct StateTransition {
  uint32_t from_state = 0;
  uint32_t to_state = 0;  // the new active leaf
  uint32_t event = 0;
  std::string from_name;  // "" where unknown
  std::string to_name;
  std::string event_name;
  std::string to_path;  // the active path after the transition, root first
};

class TransitionSink {
 public:
  virtual ~TransitionSink() = default;
  // After the transition completes.
  virtual void onTransition(const StateTransition& transition) = 0;
};

}  // namespace autochroma::telemetry
