#include "groundstation/json_output.hpp"

#include <google/protobuf/util/json_util.h>

#include <cinttypes>
#include <cmath>

#include "groundstation/command_sender.hpp"

namespace autochroma::groundstation {
namespace {

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

std::string protoJson(const google::protobuf::Message& message) {
  std::string out;
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;
  if (!google::protobuf::util::MessageToJsonString(message, &out, options).ok()) return "null";
  return out;
}

const char* bodyName(const telemetry::Envelope& e) {
  switch (e.body_case()) {
    case telemetry::Envelope::kStatus:
      return "STATUS";
    case telemetry::Envelope::kTransition:
      return "TRANSITION";
    case telemetry::Envelope::kColorModel:
      return "COLOR_MODEL";
    case telemetry::Envelope::kColorMapDigest:
      return "COLOR_MAP_DIGEST";
    case telemetry::Envelope::kPose:
      return "POSE";
    case telemetry::Envelope::kDetections:
      return "DETECTIONS";
    case telemetry::Envelope::kFreeSpaceMap:
      return "FREE_SPACE_MAP";
    case telemetry::Envelope::kFreeSpaceModel:
      return "FREE_SPACE_MODEL";
    case telemetry::Envelope::kThumbnail:
      return "THUMBNAIL";
    case telemetry::Envelope::kEventLog:
      return "EVENT_LOG";
    case telemetry::Envelope::kMapHealth:
      return "MAP_HEALTH";
    default:
      return "ENVELOPE";
  }
}

const char* modelTypeName(models::ModelType type) {
  switch (type) {
    case models::GAUSSIAN:
      return "gaussian";
    case models::HISTOGRAM:
      return "histogram";
    default:
      return "none";
  }
}

}  // namespace

std::string mapHealthJson(const telemetry::MapHealth& h) {
  std::string out = "{\"colors\":[";
  for (int i = 0; i < h.colors_size(); ++i) {
    const telemetry::MapHealth::Color& c = h.colors(i);
    if (i > 0) out += ",";
    out += "{\"name\":" + jsonString(c.name()) +
           ",\"state\":" + jsonString(telemetry::MapHealth::State_Name(c.state())) +
           ",\"share\":" + number(c.share()) + ",\"baseline_share\":" + number(c.baseline_share()) +
           ",\"divergence\":" + number(c.divergence()) + ",\"p_value\":" + number(c.p_value()) +
           ",\"luminance_ratio\":" + number(c.luminance_ratio()) +
           ",\"window_pixels\":" + std::to_string(c.window_pixels()) +
           ",\"bad_windows\":" + std::to_string(c.bad_windows()) + "}";
  }
  out += "],\"global_change\":" + std::string(h.global_change() ? "true" : "false");
  out += ",\"auto_relearn\":" + std::string(h.auto_relearn() ? "true" : "false");
  out += ",\"relearn_count\":" + std::to_string(h.relearn_count()) + "}";
  return out;
}

std::string jsonString(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto c = static_cast<unsigned char>(ch);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += ch;
    } else if (c < 0x20) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04x", c);
      out += esc;
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string decodedJson(const Decoded& d) {
  std::string head = "{\"t\":" + number(static_cast<double>(d.received_us) * 1e-6) +
                     ",\"sysid\":" + std::to_string(d.sysid) +
                     ",\"compid\":" + std::to_string(d.compid) + ",\"msg\":";
  if (const auto* hb = std::get_if<link::Heartbeat>(&d.message)) {
    return head + "\"HEARTBEAT\",\"type\":" + std::to_string(hb->type) +
           ",\"custom_mode\":" + std::to_string(hb->custom_mode) +
           ",\"system_status\":" + std::to_string(hb->system_status) + "}";
  }
  if (const auto* st = std::get_if<link::StatusText>(&d.message)) {
    return head + "\"STATUSTEXT\",\"severity\":" + std::to_string(st->severity) +
           ",\"text\":" + jsonString(st->text) + "}";
  }
  if (const auto* pv = std::get_if<link::ParamValue>(&d.message)) {
    return head + "\"PARAM_VALUE\",\"param_id\":" + jsonString(pv->param_id) +
           ",\"param_value\":" + number(pv->param_value) +
           ",\"param_type\":" + std::to_string(pv->param_type) +
           ",\"param_index\":" + std::to_string(pv->param_index) +
           ",\"param_count\":" + std::to_string(pv->param_count) + "}";
  }
  if (const auto* ack = std::get_if<link::CommandAck>(&d.message)) {
    return head + "\"COMMAND_ACK\",\"command\":" + std::to_string(ack->command) +
           ",\"command_name\":" + jsonString(commandNameById(ack->command)) +
           ",\"result\":" + std::to_string(ack->result) +
           ",\"result_name\":" + jsonString(mavResultName(ack->result)) + "}";
  }
  const auto& e = std::get<telemetry::Envelope>(d.message);
  return head + "\"" + bodyName(e) + "\",\"envelope\":" + protoJson(e) + "}";
}

std::string vehicleJson(const VehicleState& s) {
  std::string out = "{\"sysid\":" + (s.sysid ? std::to_string(*s.sysid) : std::string("null"));
  out += ",\"state_id\":" + std::to_string(s.state_id);
  out += ",\"state_path\":" + jsonString(s.state_path);
  out += ",\"colors_learnt\":" + std::to_string(s.status.colors_learnt());
  // The robot's loop, as report.json's "loop" gives it at the end.
  out += ",\"loop\":{\"work_p50_ms\":" + number(s.status.work_p50_ms()) +
         ",\"work_p99_ms\":" + number(s.status.work_p99_ms()) +
         ",\"work_max_ms\":" + number(s.status.work_max_ms()) +
         ",\"overruns\":" + std::to_string(s.status.overruns()) +
         ",\"frames_dropped\":" + std::to_string(s.status.frames_dropped()) +
         ",\"peak_rss_kib\":" + std::to_string(s.status.peak_rss_kib()) + "}";
  out += ",\"colors\":[";
  for (size_t i = 0; i < s.colors.size(); ++i) {
    const models::ColorModel& m = s.colors[i].model;
    if (i > 0) out += ",";
    // Same keys, in the same order, as report.json's colours.
    out += "{\"name\":" + jsonString(m.name()) + ",\"model\":\"" + modelTypeName(m.type()) +
           "\",\"p_value\":" + number(m.p_value()) +
           ",\"valid\":" + (m.valid() ? "true" : "false") +
           ",\"samples\":" + std::to_string(m.samples()) +
           ",\"attempts\":" + std::to_string(m.attempts()) +
           ",\"storage_bytes\":" + std::to_string(m.storage_bytes()) +
           ",\"index\":" + std::to_string(s.colors[i].index) + "}";
  }
  out += "],\"transitions\":[";
  for (size_t i = 0; i < s.transitions.size(); ++i) {
    const TransitionRow& t = s.transitions[i];
    if (i > 0) out += ",";
    out += "{\"from\":" + jsonString(t.from) + ",\"to\":" + jsonString(t.to) +
           ",\"event\":" + jsonString(t.event) + ",\"time_s\":" + number(t.time_s) + "}";
  }
  out += "]";
  if (s.pose) {
    out += ",\"pose\":{\"x_m\":" + number(s.pose->x_m()) + ",\"y_m\":" + number(s.pose->y_m()) +
           ",\"theta_rad\":" + number(s.pose->theta_rad()) + "}";
  }
  if (s.map_health) out += ",\"map_health\":" + mapHealthJson(*s.map_health);
  if (s.digest) {
    out += ",\"digest\":{\"version\":" + std::to_string(s.digest->version()) +
           ",\"crc32\":" + std::to_string(s.digest->crc32()) + "}";
  }
  out += ",\"thumbnail\":" + std::string(s.thumbnail ? "true" : "false");
  out += ",\"log_lines\":" + std::to_string(s.log.size());
  out += ",\"params\":" + std::to_string(s.params.size());
  out += ",\"envelopes\":" + std::to_string(s.envelopes);
  out += ",\"heartbeats\":" + std::to_string(s.heartbeats) + "}";
  return out;
}

std::string linkJson(const LinkHealth& l) {
  return "{\"bytes\":" + std::to_string(l.bytes) + ",\"frames\":" + std::to_string(l.frames) +
         ",\"frames_lost\":" + std::to_string(l.frames_lost) +
         ",\"loss_percent\":" + number(l.loss_percent) +
         ",\"crc_errors\":" + std::to_string(l.crc_errors) +
         ",\"bad_signatures\":" + std::to_string(l.bad_signatures) +
         ",\"dropped_chunks\":" + std::to_string(l.dropped_chunks) +
         ",\"bad_envelopes\":" + std::to_string(l.bad_envelopes) +
         ",\"lost\":" + (l.lost ? "true" : "false") + "}";
}

std::string finalStateJson(const VehicleState& state) {
  return "{\"msg\":\"FINAL_STATE\",\"sysid\":" +
         (state.sysid ? std::to_string(*state.sysid) : std::string("null")) +
         ",\"vehicle\":" + vehicleJson(state) + ",\"link\":" + linkJson(state.link) +
         ",\"max_update_gap_s\":" + number(static_cast<double>(state.max_update_gap_us) * 1e-6) +
         "}";
}

std::string routerJson(const link::RouterCounters& c,
                       const std::vector<std::unique_ptr<Endpoint>>& endpoints) {
  std::string out = "{\"msg\":\"ROUTER\",\"routed\":" + std::to_string(c.routed) +
                    ",\"forwarded\":" + std::to_string(c.forwarded) +
                    ",\"duplicates\":" + std::to_string(c.duplicates) +
                    ",\"unknown_target\":" + std::to_string(c.unknown_target) + ",\"endpoints\":[";
  for (size_t i = 0; i < endpoints.size(); ++i) {
    const Endpoint& e = *endpoints[i];
    if (i > 0) out += ",";
    out += "{\"id\":" + std::to_string(e.id) + ",\"source\":" + jsonString(e.description) +
           ",\"forward\":" + (e.forward ? "true" : "false") +
           ",\"frames_in\":" + std::to_string(e.frames_in) +
           ",\"frames_out\":" + std::to_string(e.frames_out) +
           ",\"frames_refused\":" + std::to_string(e.frames_refused) + "}";
  }
  return out + "]}";
}

void JsonLinesWriter::writeLine(const std::string& json) {
  std::fputs(json.c_str(), out_);
  std::fputc('\n', out_);
  std::fflush(out_);
}

}  // namespace autochroma::groundstation
