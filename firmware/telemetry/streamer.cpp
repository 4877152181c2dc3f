#include "telemetry/streamer.hpp"

#include <vector>

#include "link/status_text_chunks.hpp"
#include "wire/mav_constants.hpp"

namespace autochroma::telemetry {
namespace {

// Reads at most this much per poll, so a flood of input cannot stall a step.
constexpr size_t kReadChunk = 2048;
constexpr int kMaxReadsPerPoll = 8;

SchedulerConfig withSigning(SchedulerConfig c, bool signing) {
  c.signing = signing;
  return c;
}

}  // namespace

Telemetry::Telemetry(hal::ByteLink& link, const hal::Clock& clock, TelemetryConfig config)
    : link_(link),
      clock_(clock),
      config_(std::move(config)),
      sender_(config_.sysid, config_.compid),
      scheduler_(link_, sender_, withSigning(config_.scheduler, config_.key.has_value())),
      commands_(config_.sysid, config_.compid) {
  if (config_.key) {
    signer_.emplace(*config_.key, config_.link_id, config_.unix_clock);
    verifier_.emplace(*config_.key);
    sender_.setSigner(&*signer_);
    parser_ = link::FrameParser(&*verifier_);
    commands_.setRequireSigned(true);
  }
}

void Telemetry::setParams(ParamTable* table, std::string persist_path) {
  params_.reset();
  if (table == nullptr) return;
  params_.emplace(*table, config_.sysid, config_.compid);
  params_->setPersistPath(std::move(persist_path));
  params_->setRequireSigned(config_.key.has_value());
}

void Telemetry::setStateId(uint32_t state_id, bool active) {
  state_id_ = state_id;
  active_ = active;
}

double Telemetry::rateOf(TrafficKind kind) const {
  switch (kind) {
    case TrafficKind::kHeartbeat:
      return config_.heartbeat_hz;
    case TrafficKind::kStatus:
      return config_.status_hz;
    case TrafficKind::kPose:
      return config_.pose_hz;
    case TrafficKind::kDetections:
      return config_.detections_hz;
    case TrafficKind::kThumbnail:
      return config_.thumbnail_hz;
    case TrafficKind::kFreeSpaceMap:
      return config_.free_space_hz;
    case TrafficKind::kMapHealth:
      return config_.map_health_hz;
    default:
      return 0.0;  // event-driven: always due
  }
}

bool Telemetry::due(TrafficKind kind) const {
  const double hz = rateOf(kind);
  if (hz <= 0.0) return true;
  const auto& last = last_us_[static_cast<size_t>(kind)];
  if (!last) return true;
  const auto period_us = static_cast<int64_t>(1e6 / hz);
  if (clock_.nowUs() - *last < period_us) return false;
  // Bulk waits until the previous picture has gone: a queue of stale
  // pictures helps nobody, and would only be dropped later.
  if (priorityOf(kind) == Priority::kBulk && scheduler_.pending(kind) > 0) return false;
  return true;
}

void Telemetry::markSent(TrafficKind kind) {
  auto& last = last_us_[static_cast<size_t>(kind)];
  const double hz = rateOf(kind);
  const int64_t now = clock_.nowUs();
  // Keep the phase (a 2 Hz stream stays at 2 Hz however the steps fall),
  // unless we fell more than a period behind.
  if (last && hz > 0.0) {
    const auto period_us = static_cast<int64_t>(1e6 / hz);
    const int64_t next = *last + period_us;
    last = (now - next < period_us) ? next : now;
  } else {
    last = now;
  }
}

void Telemetry::publish(TrafficKind kind, Envelope& envelope, std::optional<uint32_t> replace) {
  envelope.set_sequence(sequence_++);
  envelope.set_time_us(clock_.nowUs());
  const std::string bytes = envelope.SerializeAsString();
  scheduler_.enqueueEnvelope(
      kind, std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()),
      replace);
  markSent(kind);
}

void Telemetry::publishStatus(const Status& status) {
  Envelope e;
  *e.mutable_status() = status;
  publish(TrafficKind::kStatus, e, 0);
}

void Telemetry::publishTransition(const Transition& transition) {
  Envelope e;
  *e.mutable_transition() = transition;
  publish(TrafficKind::kTransition, e, std::nullopt);
}

void Telemetry::publishColorModel(int color, const models::ColorModel& model) {
  Envelope e;
  *e.mutable_color_model() = model;
  publish(TrafficKind::kColorModel, e, static_cast<uint32_t>(color));
}

void Telemetry::publishColorMapDigest(const ColorMapDigest& digest) {
  Envelope e;
  *e.mutable_color_map_digest() = digest;
  publish(TrafficKind::kColorMapDigest, e, 0);
}

void Telemetry::publishPose(const Pose& pose) {
  Envelope e;
  *e.mutable_pose() = pose;
  publish(TrafficKind::kPose, e, 0);
}

void Telemetry::publishDetections(const Detections& detections) {
  Envelope e;
  *e.mutable_detections() = detections;
  publish(TrafficKind::kDetections, e, 0);
}

void Telemetry::publishFreeSpaceMap(const FreeSpaceMap& map) {
  Envelope e;
  *e.mutable_free_space_map() = map;
  publish(TrafficKind::kFreeSpaceMap, e, 0);
}

void Telemetry::publishFreeSpaceModel(const models::FreeSpaceModel& model) {
  Envelope e;
  *e.mutable_free_space_model() = model;
  publish(TrafficKind::kFreeSpaceModel, e, 0);
}

void Telemetry::publishThumbnail(const ImageThumbnail& thumbnail) {
  Envelope e;
  *e.mutable_thumbnail() = thumbnail;
  publish(TrafficKind::kThumbnail, e, static_cast<uint32_t>(thumbnail.kind()));
}

void Telemetry::publishMapHealth(const MapHealth& health) {
  Envelope e;
  *e.mutable_map_health() = health;
  publish(TrafficKind::kMapHealth, e, 0);
}

void Telemetry::publishEvent(EventLog::Severity severity, const std::string& text) {
  Envelope e;
  EventLog::Entry* entry = e.mutable_event_log()->add_entries();
  entry->set_time_s(static_cast<double>(clock_.nowUs()) * 1e-6);
  entry->set_severity(severity);
  entry->set_text(text);
  publish(TrafficKind::kEventLog, e, std::nullopt);
}

void Telemetry::publishStatusText(uint8_t severity, const std::string& text) {
  // Over 50 bytes, chunks sharing an id (0 is "one message"; skip it).
  if (text.size() > link::StatusText::kTextLen && ++status_text_id_ == 0) status_text_id_ = 1;
  for (const link::StatusText& chunk : link::statusTextChunks(severity, text, status_text_id_))
    scheduler_.enqueueMessage(TrafficKind::kStatusText, chunk, link::Sender::Signing::kNever);
}

void Telemetry::TransitionPublisher::onTransition(const StateTransition& transition) {
  Transition t;
  t.set_from_state(transition.from_state);
  t.set_to_state(transition.to_state);
  t.set_event(transition.event);
  t.set_time_s(static_cast<double>(telemetry.clock_.nowUs()) * 1e-6);
  t.set_from_name(transition.from_name);
  t.set_to_name(transition.to_name);
  t.set_event_name(transition.event_name);
  t.set_to_path(transition.to_path);
  telemetry.setStateId(transition.to_state, telemetry.active_);
  telemetry.publishTransition(t);
}

void Telemetry::handleFrame(const link::FrameView& frame) {
  if (auto ack = commands_.handle(frame)) {
    scheduler_.enqueueMessage(TrafficKind::kCommandAck, *ack, link::Sender::Signing::kIfKeyed);
    return;
  }
  if (!params_) return;
  ParamReplies replies;
  if (!params_->handle(frame, replies)) return;
  for (const link::ParamValue& v : replies.values)
    scheduler_.enqueueMessage(TrafficKind::kParamValue, v, link::Sender::Signing::kIfKeyed);
  for (const link::StatusText& t : replies.texts)
    scheduler_.enqueueMessage(TrafficKind::kStatusText, t, link::Sender::Signing::kNever);
}

void Telemetry::readIncoming() {
  std::array<uint8_t, kReadChunk> buffer;
  for (int k = 0; k < kMaxReadsPerPoll; ++k) {
    const size_t n = link_.read(buffer);
    if (n == 0) break;
    bytes_received_ += n;
    parser_.feed(std::span<const uint8_t>(buffer.data(), n),
                 [this](const link::FrameView& frame) { handleFrame(frame); });
  }
}

void Telemetry::sendHeartbeatNow() {
  const link::Heartbeat hb{
      .type = wire::mav::kTypeGroundRover,
      .autopilot = wire::mav::kAutopilotInvalid,
      .base_mode = wire::mav::kModeFlagCustomModeEnabled,
      .custom_mode = state_id_,
      .system_status = active_ ? wire::mav::kStateActive : wire::mav::kStateStandby,
      .mavlink_version = 3};
  scheduler_.enqueueMessage(TrafficKind::kHeartbeat, hb, link::Sender::Signing::kNever, 0);
  markSent(TrafficKind::kHeartbeat);
}

void Telemetry::poll() {
  readIncoming();
  if (due(TrafficKind::kHeartbeat)) sendHeartbeatNow();
  scheduler_.poll(clock_.nowUs());
}

TelemetryStats Telemetry::stats() const {
  TelemetryStats s;
  s.scheduler = scheduler_.stats();
  s.parser = parser_.stats();
  if (verifier_) s.verifier = verifier_->stats();
  if (params_) s.params = params_->stats();
  s.commands = commands_.stats();
  s.bytes_received = bytes_received_;
  s.envelopes = sequence_;
  return s;
}

}  // namespace autochroma::telemetry
