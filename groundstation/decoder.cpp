#include "groundstation/decoder.hpp"

#include <algorithm>

#include "vision/wire/thumbnail.hpp"
#include "wire/mav_constants.hpp"
#include "wire/param_spec.hpp"

namespace autochroma::groundstation {
namespace {

// The index a colour has on the robot: its place in the digest's names when a
// digest has come, else where it first arrived.
void placeColor(VehicleState& state, const models::ColorModel& model, int64_t now_us) {
  auto row = std::find_if(state.colors.begin(), state.colors.end(),
                          [&](const ColorRow& r) { return r.model.name() == model.name(); });
  if (row == state.colors.end()) {
    ColorRow fresh;
    fresh.index = static_cast<int>(state.colors.size());
    if (state.digest) {
      const auto& names = state.digest->color_names();
      const auto at = std::find(names.begin(), names.end(), model.name());
      if (at != names.end()) fresh.index = static_cast<int>(at - names.begin());
    }
    state.colors.push_back(fresh);
    row = state.colors.end() - 1;
  }
  row->model = model;
  row->received_us = now_us;
  std::stable_sort(state.colors.begin(), state.colors.end(),
                   [](const ColorRow& a, const ColorRow& b) { return a.index < b.index; });
}

void reindexColors(VehicleState& state) {
  const auto& names = state.digest->color_names();
  for (ColorRow& row : state.colors) {
    const auto at = std::find(names.begin(), names.end(), row.model.name());
    if (at != names.end()) row.index = static_cast<int>(at - names.begin());
  }
  std::stable_sort(state.colors.begin(), state.colors.end(),
                   [](const ColorRow& a, const ColorRow& b) { return a.index < b.index; });
}

}  // namespace

uint8_t mavSeverity(telemetry::EventLog::Severity severity) {
  switch (severity) {
    case telemetry::EventLog::ERROR:
      return wire::mav::kSeverityError;
    case telemetry::EventLog::WARNING:
      return wire::mav::kSeverityWarning;
    case telemetry::EventLog::DEBUG:
      return 7;  // MAV_SEVERITY_DEBUG
    default:
      return wire::mav::kSeverityInfo;
  }
}

TelemetryDecoder::TelemetryDecoder(VehicleState& state, DecoderOptions options)
    : state_(state), monitor_(options.lost_after_us) {
  if (options.key) verifier_ = std::make_unique<link::Verifier>(*options.key);
  parser_ = link::FrameParser(verifier_.get());
}

void TelemetryDecoder::feed(std::span<const uint8_t> bytes, int64_t now_us) {
  monitor_.onBytes(bytes.size(), now_us);
  parser_.feed(bytes, [&](const link::FrameView& frame) { onFrame(frame, now_us); });
  tick(now_us);
}

void TelemetryDecoder::take(const link::FrameView& frame, int64_t now_us) {
  taking_ = true;
  monitor_.onBytes(frame.bytes().size(), now_us);
  count(frame);
  monitor_.onFrame(now_us);
  decode(frame, now_us);
  tick(now_us);
}

// Sequence accounting per component, as FrameParser does per stream.
void TelemetryDecoder::count(const link::FrameView& frame) {
  taken_.bytes_in += frame.bytes().size();
  taken_.bytes_in_frames += frame.bytes().size();
  ++taken_.frames_ok;
  auto s = std::find_if(streams_.begin(), streams_.end(),
                        [&](const link::StreamStats& x) { return x.compid == frame.compid(); });
  if (s == streams_.end()) {
    if (streams_.size() >= link::FrameParser::kMaxStreams) return;
    streams_.push_back({frame.sysid(), frame.compid(), frame.seq(), 1, 0, 0});
    return;
  }
  const auto gap = static_cast<uint8_t>(frame.seq() - s->last_seq - 1);
  if (gap != 0) {
    ++s->gaps;
    s->lost += gap;
    ++taken_.sequence_gaps;
    taken_.frames_lost += gap;
  }
  s->last_seq = frame.seq();
  ++s->frames;
}

void TelemetryDecoder::setLinkErrors(uint64_t crc_errors, uint64_t bad_signatures) {
  taken_.crc_errors = crc_errors;
  taken_.signature_failures = bad_signatures;
}

void TelemetryDecoder::tick(int64_t now_us) {
  reassembler_.expire(now_us);
  for (const link::StatusTextAssembler::Text& t : texts_.expire(now_us))
    addLog(now_us, t.severity, t.text);
  monitor_.update(taking_ ? taken_ : parser_.stats(), reassembler_.stats(), now_us, state_.link);
}

void TelemetryDecoder::emit(const link::FrameView& frame, int64_t now_us,
                            decltype(Decoded::message) message) {
  if (listeners_.empty()) return;
  const Decoded d{frame.sysid(), frame.compid(), now_us, std::move(message)};
  for (DecodeListener* l : listeners_)
    l->onDecoded(d);
}

void TelemetryDecoder::addLog(int64_t now_us, uint8_t severity, std::string text) {
  state_.log.push_back({now_us, severity, std::move(text)});
  while (state_.log.size() > VehicleState::kMaxLog)
    state_.log.pop_front();
}

void TelemetryDecoder::onFrame(const link::FrameView& frame, int64_t now_us) {
  monitor_.onFrame(now_us);
  for (DecodeListener* l : listeners_)
    l->onFrame(frame, now_us);
  // Our own traffic echoed back (a shared bus or a router) is not the vehicle.
  if (frame.sysid() == 255) return;
  decode(frame, now_us);
}

void TelemetryDecoder::decode(const link::FrameView& frame, int64_t now_us) {
  switch (frame.msgid()) {
    case link::Heartbeat::kId: {
      const auto hb = link::decodeMessage<link::Heartbeat>(frame).value();
      state_.sysid = frame.sysid();
      state_.compid = frame.compid();
      state_.state_id = hb.custom_mode;
      state_.system_status = hb.system_status;
      ++state_.heartbeats;
      state_.noteUpdate(now_us);
      emit(frame, now_us, hb);
      break;
    }
    case link::StatusText::kId: {
      const auto st = link::decodeMessage<link::StatusText>(frame).value();
      if (auto whole = texts_.add(st, now_us)) addLog(now_us, whole->severity, whole->text);
      emit(frame, now_us, st);
      break;
    }
    case link::ParamValue::kId: {
      const auto pv = link::decodeMessage<link::ParamValue>(frame).value();
      ParamRow row{pv.param_id, pv.param_value, pv.param_type, pv.param_index, pv.param_count};
      if (pv.param_type == wire::mav::kParamTypeInt32)
        row.value = wire::decodeParamValue(wire::ParamType::kInt32, pv.param_value);
      state_.params[row.name] = row;
      emit(frame, now_us, pv);
      break;
    }
    case link::CommandAck::kId: {
      const auto ack = link::decodeMessage<link::CommandAck>(frame).value();
      state_.last_ack = AckRow{ack.command, ack.result, now_us};
      emit(frame, now_us, ack);
      break;
    }
    case link::Tunnel::kId: {
      const auto tunnel = link::decodeMessage<link::Tunnel>(frame).value();
      auto bytes = reassembler_.add(frame.sysid(), frame.compid(), tunnel, now_us);
      if (!bytes) break;
      telemetry::Envelope envelope;
      if (!envelope.ParseFromArray(bytes->data(), static_cast<int>(bytes->size()))) {
        ++state_.link.bad_envelopes;
        break;
      }
      onEnvelope(envelope, now_us);
      emit(frame, now_us, std::move(envelope));
      break;
    }
    default:
      break;
  }
}

void TelemetryDecoder::onEnvelope(const telemetry::Envelope& e, int64_t now_us) {
  ++state_.envelopes;
  switch (e.body_case()) {
    case telemetry::Envelope::kStatus:
      state_.status = e.status();
      state_.state_path = e.status().state_path();
      state_.time_in_state_s = e.status().time_in_state_s();
      state_.status_received_us = now_us;
      state_.noteUpdate(now_us);
      break;
    case telemetry::Envelope::kTransition: {
      const telemetry::Transition& t = e.transition();
      state_.transitions.push_back({t.from_name(), t.to_name(), t.event_name(), t.time_s()});
      while (state_.transitions.size() > VehicleState::kMaxTransitions)
        state_.transitions.pop_front();
      if (!t.to_path().empty()) state_.state_path = t.to_path();
      state_.time_in_state_s = 0.0;
      state_.status_received_us = now_us;
      break;
    }
    case telemetry::Envelope::kColorModel:
      placeColor(state_, e.color_model(), now_us);
      break;
    case telemetry::Envelope::kColorMapDigest:
      state_.digest = e.color_map_digest();
      reindexColors(state_);
      break;
    case telemetry::Envelope::kPose:
      state_.pose = e.pose();
      break;
    case telemetry::Envelope::kThumbnail:
      if (auto labels = vision::labelsFromThumbnail(e.thumbnail())) {
        state_.thumbnail = std::move(labels).value();
        state_.thumbnail_time_us = e.time_us();  // the robot's clock, for the export's caption
      } else {
        addLog(now_us, wire::mav::kSeverityWarning, "bad thumbnail: " + labels.error());
      }
      break;
    case telemetry::Envelope::kFreeSpaceMap:
      state_.free_space = e.free_space_map();
      break;
    case telemetry::Envelope::kFreeSpaceModel:
      state_.free_space_model = e.free_space_model();
      break;
    case telemetry::Envelope::kMapHealth:
      state_.map_health = e.map_health();
      break;
    case telemetry::Envelope::kEventLog:
      for (const auto& entry : e.event_log().entries())
        addLog(now_us, mavSeverity(entry.severity()), entry.text());
      break;
    default:
      break;  // a newer robot's body, or detections (not shown)
  }
}

}  // namespace autochroma::groundstation
