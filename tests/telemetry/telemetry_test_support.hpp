// Shared by the telemetry tests: an in-memory ByteLink pair, and a minimal
// ground station (sender, parser, verifier, reassembler) on the far end.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "app/memory_link.hpp"
#include "hal/byte_link.hpp"
#include "link/frame.hpp"
#include "link/parser.hpp"
#include "link/sender.hpp"
#include "link/signing.hpp"
#include "link/tunnel_chunks.hpp"
#include "telemetry.pb.h"

namespace autochroma::telemetry::testing {

// The robot's end and the ground station's end of one in-memory link
// (app::MemoryLinkPair); `capacity` bounds the bytes in flight one way, so a
// full peer refuses writes like a full kernel buffer.
class LoopbackPair : public app::MemoryLinkPair {
 public:
  using app::MemoryLinkPair::MemoryLinkPair;
  End& robot() { return a(); }
  End& station() { return b(); }
};

// A write-only sink that keeps everything (for the scheduler tests).
class CaptureLink final : public hal::ByteLink {
 public:
  size_t write(std::span<const uint8_t> bytes) override {
    if (refuse) return 0;
    bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
    return bytes.size();
  }
  size_t read(std::span<uint8_t>) override { return 0; }
  bool isOpen() const override { return true; }
  const std::vector<uint8_t>& bytes() const { return bytes_; }
  bool refuse = false;

 private:
  std::vector<uint8_t> bytes_;
};

// The far end: decodes frames and envelopes, and sends as (255, 190).
class Station {
 public:
  explicit Station(std::optional<link::SecretKey> key = std::nullopt,
                   std::optional<link::SecretKey> verify_key = std::nullopt)
      : sender_(255, 190) {
    if (key) {
      signer_ = std::make_unique<link::Signer>(*key, 0, [this] { return unix_us_ += 1000; });
      sender_.setSigner(signer_.get());
    }
    if (verify_key) verifier_ = std::make_unique<link::Verifier>(*verify_key);
    parser_ = link::FrameParser(verifier_.get());
  }

  template <typename M>
  void send(hal::ByteLink& link, const M& message,
            link::Sender::Signing signing = link::Sender::Signing::kIfKeyed) {
    const link::FrameBytes f = sender_.encode(message, signing);
    link.write(f.bytes());
  }

  void feed(std::span<const uint8_t> bytes, int64_t now_us = 0) {
    parser_.feed(bytes, [&](const link::FrameView& f) {
      frames.push_back(link::FrameBytes::copyOf(f));
      if (f.msgid() == link::Tunnel::kId) {
        const auto t = link::decodeMessage<link::Tunnel>(f).value();
        if (auto env = reassembler_.add(f.sysid(), f.compid(), t, now_us)) {
          Envelope e;
          if (e.ParseFromArray(env->data(), static_cast<int>(env->size())))
            envelopes.push_back(std::move(e));
          else
            ++bad_envelopes;
        }
      }
    });
  }
  void drain(hal::ByteLink& link, int64_t now_us = 0) {
    std::array<uint8_t, 4096> buf;
    while (const size_t n = link.read(buf))
      feed(std::span<const uint8_t>(buf.data(), n), now_us);
  }

  template <typename M>
  std::vector<M> messages() const {
    std::vector<M> out;
    for (const link::FrameBytes& f : frames) {
      if (f.view().msgid() == M::kId) out.push_back(link::decodeMessage<M>(f.view()).value());
    }
    return out;
  }

  const link::FrameParser& parser() const { return parser_; }
  const link::Reassembler& reassembler() const { return reassembler_; }

  std::vector<link::FrameBytes> frames;
  std::vector<Envelope> envelopes;
  int bad_envelopes = 0;

 private:
  int64_t unix_us_ = 1'700'000'000'000'000;
  link::Sender sender_;
  std::unique_ptr<link::Signer> signer_;
  std::unique_ptr<link::Verifier> verifier_;
  link::FrameParser parser_;
  link::Reassembler reassembler_;
};

}  // namespace autochroma::telemetry::testing
