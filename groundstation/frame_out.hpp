// Where outgoing frames go: the live link, a test's loopback, or nowhere (a
// replay cannot command a vehicle). One Sender (sysid 255 unless --sysid says,
// compid 190: the usual ground-station identity) numbers and optionally signs
// them all.
#pragma once

#include <memory>

#include "hal/byte_link.hpp"
#include "link/frame.hpp"
#include "link/sender.hpp"
#include "link/signing.hpp"

namespace autochroma::groundstation {

inline constexpr uint8_t kGroundSysid = 255;
inline constexpr uint8_t kGroundCompid = 190;  // MAV_COMP_ID_MISSIONPLANNER

class FrameOut {
 public:
  virtual ~FrameOut() = default;
  // False when the frame could not be sent (no link, no peer yet, full).
  virtual bool send(const link::FrameBytes& frame) = 0;
};

// Writes whole frames to a ByteLink; a partial write counts as a failure (the
// link's datagram or buffer semantics decide, the frame is resent on retry).
class LinkFrameOut final : public FrameOut {
 public:
  explicit LinkFrameOut(hal::ByteLink* link) : link_(link) {}
  void setLink(hal::ByteLink* link) { link_ = link; }
  bool send(const link::FrameBytes& frame) override {
    if (link_ == nullptr || !link_->isOpen()) return false;
    return link_->write(frame.bytes()) == frame.size;
  }

 private:
  hal::ByteLink* link_;
};

// The ground station's identity on the link, with its signer when keyed.
class GroundIdentity {
 public:
  explicit GroundIdentity(std::optional<link::SecretKey> key,
                          link::UnixClockUs clock = link::systemClockUnixUs,
                          uint8_t sysid = kGroundSysid)
      : sender_(sysid, kGroundCompid) {
    if (key) {
      signer_ = std::make_unique<link::Signer>(*key, 0, std::move(clock));
      sender_.setSigner(signer_.get());
    }
  }
  link::Sender& sender() { return sender_; }
  bool signing() const { return signer_ != nullptr; }

 private:
  link::Sender sender_;
  std::unique_ptr<link::Signer> signer_;
};

}  // namespace autochroma::groundstation
