// Every system the ground station hears (issue 29): each gets its own
// VehicleState and decoder (TUNNEL reassembly and long STATUSTEXTs are per
// system, so two robots' chunks never meet), and its own commands and
// parameter client, addressed to it (target_system = its sysid) and sent
// out where that system is reachable.
//
// A system becomes a vehicle when it first sends what a vehicle sends
// (a HEARTBEAT of a type other than a ground station's, STATUSTEXT,
// PARAM_VALUE, COMMAND_ACK or TUNNEL); another ground station's commands
// passing through (forwarding) make none, and our own system id is never one.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "groundstation/command_sender.hpp"
#include "groundstation/decoder.hpp"
#include "groundstation/frame_out.hpp"
#include "groundstation/param_client.hpp"

namespace autochroma::groundstation {

// The ground station's links, numbered as link::Router numbers its endpoints.
using EndpointId = uint32_t;

// Sends a frame of ours to a system: true when it went out somewhere.
using SendToSystem = std::function<bool(uint8_t sysid, const link::FrameBytes& frame)>;

class Vehicle {
 public:
  Vehicle(uint8_t sysid, link::Sender& sender, const SendToSystem& send_to);
  Vehicle(const Vehicle&) = delete;
  Vehicle& operator=(const Vehicle&) = delete;

  uint8_t sysid() const { return sysid_; }
  VehicleState& state() { return state_; }
  const VehicleState& state() const { return state_; }
  TelemetryDecoder& decoder() { return decoder_; }
  CommandSender& commands() { return commands_; }
  const CommandSender& commands() const { return commands_; }
  ParamClient& params() { return params_; }
  // The endpoints its frames came in on, sorted.
  const std::vector<EndpointId>& heardOn() const { return heard_on_; }
  void heardOn(EndpointId endpoint);

 private:
  class Out final : public FrameOut {
   public:
    Out(uint8_t sysid, const SendToSystem& send_to) : sysid_(sysid), send_to_(send_to) {}
    bool send(const link::FrameBytes& frame) override { return send_to_(sysid_, frame); }

   private:
    uint8_t sysid_;
    const SendToSystem& send_to_;
  };

  uint8_t sysid_;
  VehicleState state_;
  TelemetryDecoder decoder_;
  Out out_;
  CommandSender commands_;
  ParamClient params_;
  std::vector<EndpointId> heard_on_;
};

class Fleet {
 public:
  static constexpr size_t kMaxVehicles = 254;

  // `sender` (our identity) and `send_to` must outlive the fleet.
  Fleet(link::Sender& sender, SendToSystem send_to, DecoderOptions options = {});

  // Sees every vehicle's decoded messages, the vehicles of now and later.
  void addListener(DecodeListener* listener);
  // A frame a link accepted on `from` at now_us.
  void take(const link::FrameView& frame, EndpointId from, int64_t now_us);
  // Time passes: link health, reassembly timeouts, command and set retries.
  void tick(int64_t now_us);
  // A replay sought backwards starts over.
  void clear() { vehicles_.clear(); }

  // Sorted by system id.
  const std::vector<std::unique_ptr<Vehicle>>& vehicles() const { return vehicles_; }
  Vehicle* find(uint8_t sysid);
  // When any vehicle was last heard from.
  std::optional<int64_t> lastHeardUs() const;
  // Whether a frame from a system not yet known makes it a vehicle.
  static bool isVehicleMessage(const link::FrameView& frame);

 private:
  link::Sender& sender_;
  SendToSystem send_to_;
  DecoderOptions options_;
  std::vector<DecodeListener*> listeners_;
  std::vector<std::unique_ptr<Vehicle>> vehicles_;
};

}  // namespace autochroma::groundstation
