// The sending side of one MAVLink identity (sysid, compid): it owns that
// identity's sequence counter and, optionally, signs what it sends.
#pragma once

#include <cstdint>
#include <span>

#include "link/frame.hpp"
#include "link/messages.hpp"

namespace autochroma::link {

class Signer;

class Sender {
 public:
  enum class Signing { kIfKeyed, kNever };

  Sender(uint8_t sysid, uint8_t compid) : sysid_(sysid), compid_(compid) {}

  // Not owned; nullptr stops signing. One Signer may serve several Senders on
  // the same link: its timestamps increase across all of them.
  void setSigner(Signer* signer) { signer_ = signer; }

  template <typename M>
  FrameBytes encode(const M& message, Signing signing = Signing::kIfKeyed) {
    PayloadBuffer payload;
    const size_t n = link::encode(message, payload);
    return encodeRaw(M::kId, M::kCrcExtra, std::span<const uint8_t>(payload.data(), n), signing);
  }

  // For a message this library has no struct for.
  FrameBytes encodeRaw(uint32_t msgid, uint8_t crc_extra, std::span<const uint8_t> payload,
                       Signing signing = Signing::kIfKeyed);

  uint8_t sysid() const { return sysid_; }
  uint8_t compid() const { return compid_; }
  uint8_t nextSeq() const { return seq_; }

 private:
  uint8_t sysid_;
  uint8_t compid_;
  uint8_t seq_ = 0;
  Signer* signer_ = nullptr;
};

}  // namespace autochroma::link
