// Everything the ground station knows about the vehicle, as plain data: what
// the decoder aggregates from the frames and envelopes it receives, and what
// the dashboard, the JSON output and the exporter read. No UI, no I/O here.
#pragma once

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "models.pb.h"
#include "telemetry.pb.h"
#include "vision/label_image.hpp"

namespace autochroma::groundstation {

// One colour as the robot last reported it (models.ColorModel, kept whole so
// the exporter can rebuild the colour map from it).
struct ColorRow {
  int index = -1;  // the robot's colour index: from the digest's names, else arrival order
  models::ColorModel model;
  int64_t received_us = 0;
};

struct TransitionRow {
  std::string from;
  std::string to;
  std::string event;
  double time_s = 0.0;
};

struct LogLine {
  int64_t received_us = 0;
  uint8_t severity = 6;  // MAV_SEVERITY (INFO)
  std::string text;
};

// A parameter as the vehicle reported it in PARAM_VALUE, decoded by its type.
struct ParamRow {
  std::string name;
  double value = 0.0;
  uint8_t mav_type = 0;
  uint16_t index = 0;
  uint16_t count = 0;
};

// The last COMMAND_ACK, for the status line and the parameter screen.
struct AckRow {
  uint16_t command = 0;
  uint8_t result = 0;
  int64_t received_us = 0;
};

// Counters the link monitor keeps; rates are over the last second.
struct LinkHealth {
  double bytes_per_s = 0.0;
  double frames_per_s = 0.0;
  double loss_percent = 0.0;  // lost / (received + lost), from sequence gaps
  uint64_t bytes = 0;
  uint64_t frames = 0;
  uint64_t frames_lost = 0;
  uint64_t crc_errors = 0;
  uint64_t bad_signatures = 0;
  uint64_t dropped_chunks = 0;  // envelopes lost in reassembly, plus malformed chunks
  uint64_t bad_envelopes = 0;   // reassembled but not a valid Envelope
  std::optional<int64_t> last_heard_us;
  bool lost = false;
  int64_t lost_since_us = 0;
};

struct VehicleState {
  static constexpr size_t kMaxTransitions = 12;
  static constexpr size_t kMaxLog = 200;

  std::optional<uint8_t> sysid;
  std::optional<uint8_t> compid;
  uint32_t state_id = 0;  // HEARTBEAT.custom_mode
  uint8_t system_status = 0;
  std::string state_path;  // "Learning > LearningColor > Collecting"
  double time_in_state_s = 0.0;
  int64_t status_received_us = 0;  // for extrapolating time in state
  telemetry::Status status;
  std::vector<ColorRow> colors;           // sorted by index
  std::deque<TransitionRow> transitions;  // newest last
  std::optional<telemetry::Pose> pose;
  std::optional<telemetry::ColorMapDigest> digest;
  std::optional<vision::LabelImage> thumbnail;
  // The robot's clock (Envelope.time_us) when the thumbnail was made, for
  // the exported picture's title; unset until the decoder keeps it.
  std::optional<int64_t> thumbnail_time_us;
  std::optional<telemetry::FreeSpaceMap> free_space;
  std::optional<models::FreeSpaceModel> free_space_model;
  // The robot's map-health monitor after learning (issue 27): the last one.
  std::optional<telemetry::MapHealth> map_health;
  std::deque<LogLine> log;  // newest last
  std::map<std::string, ParamRow> params;
  std::optional<AckRow> last_ack;
  LinkHealth link;
  uint64_t envelopes = 0;
  uint64_t heartbeats = 0;
  // How current the state is: when a HEARTBEAT or Status last came, and the
  // longest wait between two of them (the fleet target: under 1 s).
  std::optional<int64_t> updated_us;
  int64_t max_update_gap_us = 0;
  void noteUpdate(int64_t now_us) {
    if (updated_us) max_update_gap_us = std::max(max_update_gap_us, now_us - *updated_us);
    updated_us = now_us;
  }
};

// Colour names by index, from the models received (and the digest, which
// names every colour); "" where nothing has come yet.
std::vector<std::string> colorNames(const VehicleState& state);

}  // namespace autochroma::groundstation
