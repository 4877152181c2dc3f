// The MAVLink parameter protocol (https://mavlink.io/en/services/parameter.html)
// over a ParamTable: PARAM_REQUEST_LIST and PARAM_REQUEST_READ are answered
// with PARAM_VALUE, PARAM_SET sets (range-checked), persists, and answers with
// the value now in force, which after a refusal is the old one.
//
// Value encoding (wire::encodeParamValue): MAV_PARAM_TYPE_REAL32 parameters
// travel as the float itself, MAV_PARAM_TYPE_INT32 parameters bytewise, so
// every int32 is exact; a PARAM_SET must name the parameter's own type.
//
// With signing required (a key is configured), an unsigned or unverified
// PARAM_SET is refused and counted; the requests may come unsigned.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "link/frame.hpp"
#include "link/messages.hpp"
#include "telemetry/param_table.hpp"

namespace autochroma::telemetry {

struct ParamProtocolStats {
  uint64_t list_requests = 0;
  uint64_t read_requests = 0;
  uint64_t sets_accepted = 0;
  uint64_t sets_rejected = 0;  // range, type, unknown name or persistence failure
  uint64_t unsigned_sets_refused = 0;
};

struct ParamReplies {
  std::vector<link::ParamValue> values;
  std::vector<link::StatusText> texts;  // why a request failed
};

class ParamProtocol {
 public:
  // `table` must outlive the protocol.
  ParamProtocol(ParamTable& table, uint8_t sysid, uint8_t compid)
      : table_(table), sysid_(sysid), compid_(compid) {}

  // Where accepted sets are saved (empty: nowhere).
  void setPersistPath(std::string path) { persist_path_ = std::move(path); }
  void setRequireSigned(bool require) { require_signed_ = require; }

  // Handles a PARAM_* frame addressed to us; false for any other frame.
  bool handle(const link::FrameView& frame, ParamReplies& out);

  link::ParamValue valueMessage(size_t index) const;
  const ParamProtocolStats& stats() const { return stats_; }

 private:
  bool addressedToUs(uint8_t target_system, uint8_t target_component) const;
  void handleSet(const link::ParamSet& set, bool authenticated, ParamReplies& out);

  ParamTable& table_;
  uint8_t sysid_;
  uint8_t compid_;
  std::string persist_path_;
  bool require_signed_ = false;
  ParamProtocolStats stats_;
};

}  // namespace autochroma::telemetry
