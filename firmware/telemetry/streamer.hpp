// The telemetry facade the app drives: it publishes the robot's messages as
// protobuf envelopes in TUNNEL frames, sends HEARTBEAT, answers the parameter
// protocol and commands, and leaves the pacing to the Scheduler.
//
// Rates (TelemetryConfig): HEARTBEAT 1 Hz, Status 2 Hz, Pose 5 Hz, every
// Transition, ColorModel when the caller sees a change, MapHealth at 1 Hz
// (and at once when the caller sees a colour's state change), thumbnails and maps at
// most at their rate and within the bulk share of the link. due(kind) says
// whether a periodic kind's slot has come; publish*() queue unconditionally.
// poll() once per control step: it reads what has arrived, answers, and
// writes what the link takes now. Nothing here blocks.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "hal/byte_link.hpp"
#include "hal/clock.hpp"
#include "link/parser.hpp"
#include "link/sender.hpp"
#include "link/signing.hpp"
#include "models.pb.h"
#include "telemetry.pb.h"
#include "telemetry/command_handler.hpp"
#include "telemetry/param_protocol.hpp"
#include "telemetry/param_table.hpp"
#include "telemetry/scheduler.hpp"
#include "telemetry/transition_sink.hpp"

namespace autochroma::telemetry {

struct TelemetryConfig {
  uint8_t sysid = 1;
  uint8_t compid = 1;  // MAV_COMP_ID_AUTOPILOT1: the robot's controller
  SchedulerConfig scheduler;
  // With a key, outgoing command and parameter replies are signed, and
  // unsigned COMMAND_LONG and PARAM_SET are refused.
  std::optional<link::SecretKey> key;
  uint8_t link_id = 0;
  link::UnixClockUs unix_clock = link::systemClockUnixUs;  // signing timestamps
  double heartbeat_hz = 1.0;
  double status_hz = 2.0;
  double pose_hz = 5.0;
  double detections_hz = 2.0;
  double thumbnail_hz = 1.0;
  double free_space_hz = 0.2;
  double map_health_hz = 1.0;
  int thumbnail_max_width = 80;
};

struct TelemetryStats {
  SchedulerStats scheduler;
  link::ParserStats parser;
  link::VerifierStats verifier;
  ParamProtocolStats params;
  CommandStats commands;
  uint64_t bytes_received = 0;
  uint64_t envelopes = 0;  // made (sent or dropped)
};

class Telemetry {
 public:
  // `link` and `clock` must outlive the object.
  Telemetry(hal::ByteLink& link, const hal::Clock& clock, TelemetryConfig config);
  Telemetry(const Telemetry&) = delete;
  Telemetry& operator=(const Telemetry&) = delete;

  // Not owned. Without a table, parameter requests go unanswered.
  void setParams(ParamTable* table, std::string persist_path = "");
  void setCommandSink(CommandSink* sink) { commands_.setSink(sink); }
  // HEARTBEAT.custom_mode and system_status.
  void setStateId(uint32_t state_id, bool active = true);

  bool due(TrafficKind kind) const;

  void publishStatus(const Status& status);
  void publishTransition(const Transition& transition);
  void publishColorModel(int color, const models::ColorModel& model);
  void publishColorMapDigest(const ColorMapDigest& digest);
  void publishPose(const Pose& pose);
  void publishDetections(const Detections& detections);
  void publishFreeSpaceMap(const FreeSpaceMap& map);
  void publishFreeSpaceModel(const models::FreeSpaceModel& model);
  void publishThumbnail(const ImageThumbnail& thumbnail);
  void publishMapHealth(const MapHealth& health);
  void publishEvent(EventLog::Severity severity, const std::string& text);
  void publishStatusText(uint8_t severity, const std::string& text);

  // Publishes every transition it is told of and follows the state id
  // (keeping active/standby as setStateId last said).
  TransitionSink& transitions() { return transitions_; }

  void poll();
  // A HEARTBEAT now, out of its rhythm: after the last state of a run.
  void sendHeartbeatNow();
  // Nothing queued and no frame half written.
  bool idle() const { return scheduler_.idle(); }
  TelemetryStats stats() const;
  const TelemetryConfig& config() const { return config_; }

 private:
  struct TransitionPublisher final : TransitionSink {
    explicit TransitionPublisher(Telemetry& t) : telemetry(t) {}
    void onTransition(const StateTransition& transition) override;
    Telemetry& telemetry;
  };

  void publish(TrafficKind kind, Envelope& envelope, std::optional<uint32_t> replace);
  void markSent(TrafficKind kind);
  double rateOf(TrafficKind kind) const;
  void readIncoming();
  void handleFrame(const link::FrameView& frame);

  hal::ByteLink& link_;
  const hal::Clock& clock_;
  TelemetryConfig config_;
  std::optional<link::Signer> signer_;
  std::optional<link::Verifier> verifier_;
  link::Sender sender_;
  link::FrameParser parser_;
  Scheduler scheduler_;
  CommandHandler commands_;
  std::optional<ParamProtocol> params_;
  TransitionPublisher transitions_{*this};
  std::array<std::optional<int64_t>, kTrafficKinds> last_us_{};
  uint32_t state_id_ = 0;
  bool active_ = false;
  uint32_t sequence_ = 0;
  uint16_t status_text_id_ = 0;  // the last long STATUSTEXT's chunk id
  uint64_t bytes_received_ = 0;
};

}  // namespace autochroma::telemetry
