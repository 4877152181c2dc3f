#include "app/model_link.hpp"

#include <array>
#include <cstdio>
#include <utility>

#include "link/messages.hpp"
#include "telemetry.pb.h"
#include "wire/commands.hpp"

namespace autochroma::app {
namespace {

constexpr uint8_t kSignerLinkId = 0;

void logTo(const LinkLog& log, const std::string& line) {
  if (log) log(line);
}

std::string sourceOf(const link::FrameView& frame) {
  return std::to_string(frame.sysid()) + "/" + std::to_string(frame.compid());
}

// Reads everything waiting on `link` into `parser`, calling `on_frame`.
template <typename F>
void drain(hal::ByteLink& link, link::FrameParser& parser, F&& on_frame) {
  std::array<uint8_t, 4096> buffer{};
  for (int i = 0; i < 256; ++i) {  // bounded: a flood cannot hold the loop
    const size_t n = link.read(buffer);
    if (n == 0) return;
    parser.feed(std::span<const uint8_t>(buffer.data(), n),
                [&](const link::FrameView& frame) { on_frame(frame); });
  }
}

// Counts what the Verifier dropped since the last call and logs the first.
void noteBadSignatures(const link::FrameParser& parser, ModelLinkStats& stats, uint64_t& logged,
                       const LinkLog& log, const char* side) {
  stats.bad_signatures = parser.stats().signature_failures;
  if (stats.bad_signatures > 0 && logged == 0)
    logTo(log, std::string(side) +
                   ": dropped a frame whose signature failed (wrong key, altered, replayed or "
                   "stale)");
  logged = stats.bad_signatures;
}

}  // namespace

std::vector<uint8_t> modelEnvelope(const models::FreeSpaceModel& model) {
  telemetry::Envelope envelope;
  *envelope.mutable_free_space_model() = model;
  const std::string bytes = envelope.SerializeAsString();
  return {bytes.begin(), bytes.end()};
}

// --- the laser robot's side

ModelServer::ModelServer(hal::ByteLink& link, const link::SecretKey& key, LinkLog log,
                         link::UnixClockUs clock)
    : link_(link),
      log_(std::move(log)),
      signer_(key, kSignerLinkId, std::move(clock)),
      verifier_(key),
      parser_(&verifier_),
      sender_(kLaserRobotSystem, kRobotComponent) {
  sender_.setSigner(&signer_);
}

ModelServer::~ModelServer() = default;

void ModelServer::setModel(const models::FreeSpaceModel& model) {
  envelope_ = modelEnvelope(model);
}

void ModelServer::write(const link::FrameBytes& frame) {
  link_.write(frame.bytes());
}

void ModelServer::onFrame(const link::FrameView& frame, int64_t /*now_us*/) {
  if (frame.msgid() != link::CommandLong::kId) return;
  auto command = link::decodeMessage<link::CommandLong>(frame);
  if (!command || command.value().command != kCmdRequestMessage ||
      static_cast<uint32_t>(command.value().param[0]) != link::Tunnel::kId)
    return;
  link::CommandAck ack;
  ack.command = kCmdRequestMessage;
  ack.target_system = frame.sysid();
  ack.target_component = frame.compid();
  if (!frame.authenticated()) {
    if (stats_.unsigned_refused++ == 0)
      logTo(log_, "model server: refused an unsigned model request from " + sourceOf(frame) +
                      " (the link is signed)");
    ack.result = static_cast<uint8_t>(wire::CommandResult::kDenied);
    write(sender_.encode(ack));
    return;
  }
  if (envelope_.empty()) {
    ++stats_.not_ready;
    ack.result = static_cast<uint8_t>(wire::CommandResult::kTemporarilyRejected);
    write(sender_.encode(ack));
    return;
  }
  ack.result = static_cast<uint8_t>(wire::CommandResult::kAccepted);
  write(sender_.encode(ack));
  link::ChunkSplitter splitter(frame.sysid(), frame.compid());
  auto chunks = splitter.split(envelope_);
  if (!chunks) {
    logTo(log_, "model server: the model does not fit the link: " + chunks.error());
    return;
  }
  for (const link::Tunnel& t : chunks.value())
    write(sender_.encode(t));
  if (stats_.requests++ == 0)
    logTo(log_, "model server: sent the model (" + std::to_string(envelope_.size()) + " bytes, " +
                    std::to_string(chunks.value().size()) + " TUNNEL frames) to " +
                    sourceOf(frame));
}

void ModelServer::poll(int64_t now_us) {
  drain(link_, parser_, [&](const link::FrameView& f) { onFrame(f, now_us); });
  noteBadSignatures(parser_, stats_, logged_bad_, log_, "model server");
}

std::string ModelServer::summary() const {
  char line[200];
  std::snprintf(line, sizeof line,
                "model server: %llu models sent, %llu requests before the model, %llu unsigned "
                "refused, %llu bad signatures",
                static_cast<unsigned long long>(stats_.requests),
                static_cast<unsigned long long>(stats_.not_ready),
                static_cast<unsigned long long>(stats_.unsigned_refused),
                static_cast<unsigned long long>(stats_.bad_signatures));
  return line;
}

// --- the camera robot's side

ModelClient::ModelClient(hal::ByteLink& link, const link::SecretKey& key, LinkLog log,
                         double request_interval_s, link::UnixClockUs clock)
    : link_(link),
      log_(std::move(log)),
      interval_us_(static_cast<int64_t>(request_interval_s * 1e6)),
      signer_(key, kSignerLinkId, std::move(clock)),
      verifier_(key),
      parser_(&verifier_),
      sender_(kCameraRobotSystem, kRobotComponent) {
  sender_.setSigner(&signer_);
}

ModelClient::~ModelClient() = default;

void ModelClient::onFrame(const link::FrameView& frame, int64_t now_us) {
  const bool ours = frame.msgid() == link::Tunnel::kId || frame.msgid() == link::CommandAck::kId;
  if (!ours) return;
  if (!frame.authenticated()) {
    if (stats_.unsigned_refused++ == 0)
      logTo(log_, "model client: refused an unsigned " +
                      std::string(frame.msgid() == link::Tunnel::kId ? "TUNNEL" : "COMMAND_ACK") +
                      " from " + sourceOf(frame) + " (the link is signed)");
    return;
  }
  if (frame.msgid() == link::CommandAck::kId) {
    auto ack = link::decodeMessage<link::CommandAck>(frame);
    if (!ack || ack.value().command != kCmdRequestMessage) return;
    const auto result = static_cast<wire::CommandResult>(ack.value().result);
    if (result == wire::CommandResult::kTemporarilyRejected && !told_not_ready_) {
      told_not_ready_ = true;
      logTo(log_, "model client: " + sourceOf(frame) + " has no model yet; asking again");
    } else if (result == wire::CommandResult::kDenied) {
      logTo(log_, "model client: " + sourceOf(frame) + " denied the request");
    }
    return;
  }
  auto tunnel = link::decodeMessage<link::Tunnel>(frame);
  if (!tunnel) return;
  auto envelope = reassembler_.add(frame.sysid(), frame.compid(), tunnel.value(), now_us);
  if (!envelope) return;
  telemetry::Envelope parsed;
  if (!parsed.ParseFromArray(envelope->data(), static_cast<int>(envelope->size())) ||
      parsed.body_case() != telemetry::Envelope::kFreeSpaceModel) {
    if (!told_envelope_) {
      told_envelope_ = true;
      logTo(log_, "model client: an envelope from " + sourceOf(frame) +
                      " is not a FreeSpaceModel; ignored");
    }
    return;
  }
  model_ = parsed.free_space_model();
  logTo(log_, "model client: received a signed FreeSpaceModel (" +
                  std::to_string(envelope->size()) + " bytes) from " + sourceOf(frame));
}

bool ModelClient::poll(int64_t now_us) {
  if (model_) return true;
  if (now_us >= next_request_us_) {
    link::CommandLong request;
    request.target_system = kLaserRobotSystem;
    request.target_component = kRobotComponent;
    request.command = kCmdRequestMessage;
    request.param[0] = static_cast<float>(link::Tunnel::kId);
    request.param[1] = static_cast<float>(kEnvelopeFreeSpaceModelField);
    const link::FrameBytes frame = sender_.encode(request);
    link_.write(frame.bytes());
    ++stats_.requests;
    next_request_us_ = now_us + interval_us_;
  }
  drain(link_, parser_, [&](const link::FrameView& f) { onFrame(f, now_us); });
  noteBadSignatures(parser_, stats_, logged_bad_, log_, "model client");
  return model_.has_value();
}

std::string ModelClient::summary() const {
  char line[200];
  std::snprintf(line, sizeof line,
                "model client: %llu requests, %s, %llu unsigned refused, %llu bad signatures",
                static_cast<unsigned long long>(stats_.requests),
                model_ ? "model received" : "no model",
                static_cast<unsigned long long>(stats_.unsigned_refused),
                static_cast<unsigned long long>(stats_.bad_signatures));
  return line;
}

}  // namespace autochroma::app
