// The learnt free-space model handed from the laser robot to a camera-only
// robot over a MAVLink v2 link, signed (issue 28, item 5; seed 001: "learned
// by robots equipped with both a camera and a laser sensor and distributed
// wirelessly to other robots equipped with only a camera").
//
// The protocol, every frame signed with the shared key (proto/link/signing):
//   camera robot (sys 2) -> COMMAND_LONG MAV_CMD_REQUEST_MESSAGE (512),
//                           param1 = 385 (TUNNEL), param2 = 19 (the Envelope
//                           field of FreeSpaceModel); again every
//                           `request_interval_s` until it has the model
//   laser robot (sys 1)  -> COMMAND_ACK: ACCEPTED, then the model as one
//                           telemetry Envelope in TUNNEL chunks
//                           (payload_type 0xAC00, link/tunnel_chunks.hpp);
//                           TEMPORARILY_REJECTED while it has no model yet;
//                           DENIED to an unsigned request.
// A receiver takes only frames whose signature its Verifier accepted: an
// unsigned frame is refused, and a badly signed, replayed or stale one never
// leaves the parser. Both are counted and logged (the first of each kind at
// once, all of them in summary()). The model is the Envelope's
// free_space_model; whether it is a usable classifier is the caller's check
// (FreeSpaceClassifier::fromMessage, which names the field at fault).
//
// Non-blocking: poll() reads what has arrived and writes what is due. Time
// is the caller's, in microseconds (the wall clock: a link is real time).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hal/byte_link.hpp"
#include "link/parser.hpp"
#include "link/sender.hpp"
#include "link/signing.hpp"
#include "link/tunnel_chunks.hpp"
#include "models.pb.h"

namespace autochroma::app {

inline constexpr uint8_t kLaserRobotSystem = 1;
inline constexpr uint8_t kCameraRobotSystem = 2;
inline constexpr uint8_t kRobotComponent = 1;  // MAV_COMP_ID_AUTOPILOT1
inline constexpr uint16_t kCmdRequestMessage = 512;
inline constexpr uint32_t kEnvelopeFreeSpaceModelField = 19;

using LinkLog = std::function<void(const std::string&)>;

// What both ends count of what they refused.
struct ModelLinkStats {
  uint64_t unsigned_refused = 0;  // frames that came without a signature
  uint64_t bad_signatures = 0;    // dropped by the Verifier: bad, replayed or stale
  uint64_t requests = 0;          // sent (client) or answered with the model (server)
  uint64_t not_ready = 0;         // server: requests answered TEMPORARILY_REJECTED
};

// The laser robot's side: answers requests with the model once it has one.
class ModelServer {
 public:
  ModelServer(hal::ByteLink& link, const link::SecretKey& key, LinkLog log,
              link::UnixClockUs clock = link::systemClockUnixUs);
  ~ModelServer();

  void setModel(const models::FreeSpaceModel& model);
  bool hasModel() const { return !envelope_.empty(); }
  void poll(int64_t now_us);
  const ModelLinkStats& stats() const { return stats_; }
  std::string summary() const;

 private:
  void onFrame(const link::FrameView& frame, int64_t now_us);
  void write(const link::FrameBytes& frame);

  hal::ByteLink& link_;
  LinkLog log_;
  link::Signer signer_;
  link::Verifier verifier_;
  link::FrameParser parser_;
  link::Sender sender_;
  std::vector<uint8_t> envelope_;
  ModelLinkStats stats_;
  uint64_t logged_bad_ = 0;
};

// The camera-only robot's side: asks until the model arrives.
class ModelClient {
 public:
  ModelClient(hal::ByteLink& link, const link::SecretKey& key, LinkLog log,
              double request_interval_s = 0.5, link::UnixClockUs clock = link::systemClockUnixUs);
  ~ModelClient();

  // Sends a request when one is due and reads the answer; true once the
  // model has arrived (model() then has it).
  bool poll(int64_t now_us);
  const std::optional<models::FreeSpaceModel>& model() const { return model_; }
  const ModelLinkStats& stats() const { return stats_; }
  std::string summary() const;

 private:
  void onFrame(const link::FrameView& frame, int64_t now_us);

  hal::ByteLink& link_;
  LinkLog log_;
  int64_t interval_us_;
  link::Signer signer_;
  link::Verifier verifier_;
  link::FrameParser parser_;
  link::Sender sender_;
  link::Reassembler reassembler_;
  std::optional<models::FreeSpaceModel> model_;
  int64_t next_request_us_ = 0;
  bool told_not_ready_ = false;
  bool told_envelope_ = false;
  ModelLinkStats stats_;
  uint64_t logged_bad_ = 0;
};

// The frames a server sends for `model`: the envelope serialised, for tests
// that forge or damage them.
std::vector<uint8_t> modelEnvelope(const models::FreeSpaceModel& model);

}  // namespace autochroma::app
