// Headless output: one JSON object per decoded message, one per line, flushed
// per line so a script reading a pipe sees each message as it comes. Protobuf
// bodies go through protobuf's own JSON mapping (field names as in
// telemetry.proto), MAVLink messages get their common.xml field names.
//
// finalStateJson() summarises the aggregate: the "vehicle" part depends only
// on what was received (a replay of a recording reproduces it exactly), the
// "link" part also on timing.
#pragma once

#include <cstdio>
#include <string>

#include "groundstation/decoder.hpp"
#include "groundstation/links.hpp"
#include "groundstation/vehicle_state.hpp"
#include "link/router.hpp"

namespace autochroma::groundstation {

std::string jsonString(const std::string& text);
std::string decodedJson(const Decoded& decoded);
std::string vehicleJson(const VehicleState& state);
std::string linkJson(const LinkHealth& link);
// The last MapHealth: states by name ("FAILED"), NaN figures as null.
std::string mapHealthJson(const telemetry::MapHealth& health);
// {"msg":"FINAL_STATE","sysid":N,"vehicle":{...},"link":{...},"max_update_gap_s":X},
// one per vehicle; max_update_gap_s is the longest wait between two
// HEARTBEATs or Status messages (how current the state was kept).
std::string finalStateJson(const VehicleState& state);

// {"msg":"ROUTER","routed":..,"forwarded":..,"duplicates":..,"unknown_target":..,
//  "endpoints":[{"id":0,"source":"...","forward":false,"frames_in":..,"frames_out":..}]}
std::string routerJson(const link::RouterCounters& counters,
                       const std::vector<std::unique_ptr<Endpoint>>& endpoints);

class JsonLinesWriter final : public DecodeListener {
 public:
  explicit JsonLinesWriter(std::FILE* out) : out_(out) {}
  void onDecoded(const Decoded& decoded) override { writeLine(decodedJson(decoded)); }
  void writeLine(const std::string& json);

 private:
  std::FILE* out_;
};

}  // namespace autochroma::groundstation
