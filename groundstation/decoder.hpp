// The decoding core of one vehicle: MAVLink messages (HEARTBEAT, STATUSTEXT,
// PARAM_VALUE, COMMAND_ACK) and TUNNEL chunks -> Reassembler -> protobuf
// Envelopes, folded into one VehicleState. No UI and no I/O: what arrived and
// when is passed in, either as bytes (feed(): its own FrameParser, so all of
// a link's systems fold into the one state, as a test wants) or as frames a
// link's parser has already accepted (take(): the fleet, fleet.hpp, gives
// each system its own decoder).
//
// Listeners see every decoded message (headless JSON) and, when fed bytes,
// every accepted frame (the tlog recorder), in arrival order.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <variant>
#include <vector>

#include "groundstation/link_monitor.hpp"
#include "groundstation/vehicle_state.hpp"
#include "link/frame.hpp"
#include "link/messages.hpp"
#include "link/parser.hpp"
#include "link/signing.hpp"
#include "link/status_text_chunks.hpp"
#include "link/tunnel_chunks.hpp"
#include "telemetry.pb.h"

namespace autochroma::groundstation {

struct Decoded {
  uint8_t sysid = 0;
  uint8_t compid = 0;
  int64_t received_us = 0;
  std::variant<link::Heartbeat, link::StatusText, link::ParamValue, link::CommandAck,
               telemetry::Envelope>
      message;
};

class DecodeListener {
 public:
  virtual ~DecodeListener() = default;
  virtual void onFrame(const link::FrameView& /*frame*/, int64_t /*received_us*/) {}
  virtual void onDecoded(const Decoded& /*decoded*/) {}
};

struct DecoderOptions {
  std::optional<link::SecretKey> key;  // verify signed frames with it
  int64_t lost_after_us = LinkMonitor::kDefaultLostAfterUs;
};

// Where a source hands what it receives: bytes and the time they came, or
// the time passing with none.
class ByteSink {
 public:
  virtual ~ByteSink() = default;
  virtual void feed(std::span<const uint8_t> bytes, int64_t now_us) = 0;
  virtual void tick(int64_t now_us) = 0;
};

class TelemetryDecoder final : public ByteSink {
 public:
  // `state` must outlive the decoder.
  explicit TelemetryDecoder(VehicleState& state, DecoderOptions options = {});

  void addListener(DecodeListener* listener) { listeners_.push_back(listener); }

  // Bytes received at now_us, cut anywhere.
  void feed(std::span<const uint8_t> bytes, int64_t now_us) override;
  // A frame a link's parser accepted at now_us (listeners' onFrame is the
  // caller's business then). Link health counts these frames only.
  void take(const link::FrameView& frame, int64_t now_us);
  // Errors of the links this vehicle is heard on, which no frame carries.
  void setLinkErrors(uint64_t crc_errors, uint64_t bad_signatures);
  // Time passes without bytes: link health, lost link, reassembly timeouts.
  void tick(int64_t now_us) override;

  const link::FrameParser& parser() const { return parser_; }
  const link::Reassembler& reassembler() const { return reassembler_; }

 private:
  void onFrame(const link::FrameView& frame, int64_t now_us);
  void decode(const link::FrameView& frame, int64_t now_us);
  void count(const link::FrameView& frame);
  void onEnvelope(const telemetry::Envelope& envelope, int64_t now_us);
  void emit(const link::FrameView& frame, int64_t now_us, decltype(Decoded::message) message);
  void addLog(int64_t now_us, uint8_t severity, std::string text);

  VehicleState& state_;
  std::unique_ptr<link::Verifier> verifier_;
  link::FrameParser parser_;
  link::Reassembler reassembler_;
  link::StatusTextAssembler texts_;  // long STATUSTEXTs, chunked
  LinkMonitor monitor_;
  std::vector<DecodeListener*> listeners_;
  bool taking_ = false;      // fed frames, not bytes: taken_ is the link's count
  link::ParserStats taken_;  // what take() saw, as a parser would count it
  std::vector<link::StreamStats> streams_;
};

// MAV_SEVERITY for an EventLog severity, so both logs share one pane.
uint8_t mavSeverity(telemetry::EventLog::Severity severity);

}  // namespace autochroma::groundstation
