// The ground side of the MAVLink parameter protocol: list, read and set, with
// the range check done here first, so an operator hears at once that a value
// is out of range instead of after a round trip.
//
// The ranges are not on the wire (PARAM_VALUE carries no bounds), so they come
// from the specs the firmware binds (wire::robotParamSpecs(), in proto/): one
// table, no copied numbers. A set is
// retried until a PARAM_VALUE for that name arrives; the vehicle answers a
// refused set with the value still in force, which is how a refusal shows.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/expected.hpp"
#include "groundstation/decoder.hpp"
#include "groundstation/frame_out.hpp"
#include "wire/param_spec.hpp"
#include "wire/robot_param_specs.hpp"

namespace autochroma::groundstation {

// Every parameter the robot's firmware defines, with unit, type and range.
inline std::span<const wire::ParamSpec> firmwareParamSpecs() {
  return wire::robotParamSpecs();
}
inline const wire::ParamSpec* findParamSpec(std::string_view name) {
  return wire::findRobotParamSpec(name);
}

// Checks `value` against the firmware's range and type; the error names the
// parameter, the value and the range ("CL_TIME_COLOR = 900 is outside 1..600 s").
base::Status checkParamValue(std::string_view name, double value);

struct ParamSetRecord {
  enum class Phase { kPending, kAccepted, kRefused, kTimedOut };
  std::string name;
  double requested = 0.0;
  double in_force = 0.0;  // what the vehicle answered
  Phase phase = Phase::kPending;
  int attempts = 0;
  int64_t last_sent_us = 0;
};

struct ParamClientConfig {
  int64_t retry_interval_us = 700'000;
  int max_attempts = 4;
  uint8_t target_system = 1;
  uint8_t target_component = 1;
};

class ParamClient final : public DecodeListener {
 public:
  ParamClient(link::Sender& sender, FrameOut& out, ParamClientConfig config = {})
      : sender_(sender), out_(out), config_(config) {}

  void requestList();
  void requestRead(const std::string& name);
  // Range-checked against firmwareParamSpecs() before anything is sent.
  base::Status set(const std::string& name, double value, int64_t now_us);
  void tick(int64_t now_us);

  void onDecoded(const Decoded& decoded) override;

  // The last set, for the parameter screen.
  const std::optional<ParamSetRecord>& lastSet() const { return last_set_; }

 private:
  void transmitSet(int64_t now_us);

  link::Sender& sender_;
  FrameOut& out_;
  ParamClientConfig config_;
  std::optional<ParamSetRecord> last_set_;
};

const char* paramPhaseName(ParamSetRecord::Phase phase);

}  // namespace autochroma::groundstation
