// MAVLink v2 frame layout, encoding, and a read-only view of a received frame.
//
//   0      STX 0xFD
//   1      payload length (after zero truncation)
//   2      incompat_flags (0x01 = signed; any other bit: drop the frame)
//   3      compat_flags
//   4      sequence
//   5      system id
//   6      component id
//   7..9   message id, 24-bit little-endian
//   10..   payload
//   +2     CRC-16/MCRF4XX over bytes 1..end of payload, then CRC_EXTRA
//   +13    signature, only when incompat_flags & 0x01 (see signing.hpp)
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "base/expected.hpp"
#include "link/messages.hpp"

namespace autochroma::link {

inline constexpr uint8_t kStxV2 = 0xFD;
inline constexpr uint8_t kStxV1 = 0xFE;
inline constexpr size_t kHeaderLen = 10;  // STX included
inline constexpr size_t kChecksumLen = 2;
inline constexpr size_t kSignatureLen = 13;
inline constexpr size_t kMaxFrameLen = kHeaderLen + kMaxPayloadLen + kChecksumLen + kSignatureLen;
inline constexpr uint8_t kIncompatSigned = 0x01;

struct FrameHeader {
  uint8_t incompat_flags = 0;
  uint8_t compat_flags = 0;
  uint8_t seq = 0;
  uint8_t sysid = 0;
  uint8_t compid = 0;
  uint32_t msgid = 0;
  bool operator==(const FrameHeader&) const = default;
};

// Bytes a frame occupies on the wire, from its length and flags bytes.
constexpr size_t frameLength(uint8_t payload_len, uint8_t incompat_flags) {
  return kHeaderLen + payload_len + kChecksumLen +
         ((incompat_flags & kIncompatSigned) ? kSignatureLen : 0);
}

// MAVLink v2 zero truncation: drop trailing zero bytes, but keep at least one.
size_t truncatedLength(std::span<const uint8_t> payload);

// The CRC of a frame: `covered` is the header after STX plus the payload.
uint16_t frameChecksum(std::span<const uint8_t> covered, uint8_t crc_extra);

// Writes STX, header, payload and CRC into `out` (at least kMaxFrameLen bytes)
// and returns the frame length. The payload is zero-truncated unless `truncate`
// is false (a re-encoding of a received frame must keep the sender's choice).
// No signature here: set kIncompatSigned in `header` first (the CRC covers the
// flags), then let Signer::sign append it.
size_t encodeFrame(const FrameHeader& header, std::span<const uint8_t> payload, uint8_t crc_extra,
                   std::span<uint8_t> out, bool truncate = true);

// A complete frame that passed its CRC check. It only borrows the bytes: copy
// into FrameBytes to keep it past the parser callback.
class FrameView {
 public:
  FrameView() = default;
  explicit FrameView(std::span<const uint8_t> bytes, bool authenticated = false)
      : bytes_(bytes), authenticated_(authenticated) {}

  std::span<const uint8_t> bytes() const { return bytes_; }
  uint8_t payloadLength() const { return bytes_[1]; }
  uint8_t incompatFlags() const { return bytes_[2]; }
  uint8_t compatFlags() const { return bytes_[3]; }
  uint8_t seq() const { return bytes_[4]; }
  uint8_t sysid() const { return bytes_[5]; }
  uint8_t compid() const { return bytes_[6]; }
  uint32_t msgid() const {
    return static_cast<uint32_t>(bytes_[7]) | (static_cast<uint32_t>(bytes_[8]) << 8) |
           (static_cast<uint32_t>(bytes_[9]) << 16);
  }
  FrameHeader header() const {
    return {incompatFlags(), compatFlags(), seq(), sysid(), compid(), msgid()};
  }
  // As received: possibly zero-truncated. decode() zero-fills it.
  std::span<const uint8_t> payload() const { return bytes_.subspan(kHeaderLen, payloadLength()); }
  uint16_t checksum() const;
  bool isSigned() const { return (incompatFlags() & kIncompatSigned) != 0; }
  // The 13 signature bytes (empty when unsigned).
  std::span<const uint8_t> signature() const;
  // True when a Verifier checked the signature (the parser had one and it passed).
  bool authenticated() const { return authenticated_; }

 private:
  std::span<const uint8_t> bytes_;
  bool authenticated_ = false;
};

// An owned frame. Fixed capacity, so a vector of them allocates per vector, not
// per frame.
struct FrameBytes {
  std::array<uint8_t, kMaxFrameLen> data{};
  size_t size = 0;
  bool authenticated = false;

  std::span<const uint8_t> bytes() const { return {data.data(), size}; }
  FrameView view() const { return FrameView(bytes(), authenticated); }
  static FrameBytes copyOf(const FrameView& frame);
};

// The message a frame carries, or an error naming both ids when it carries another.
template <typename M>
base::Expected<M> decodeMessage(const FrameView& frame) {
  if (frame.msgid() != M::kId) {
    return base::Error{"frame carries message id " + std::to_string(frame.msgid()) + ", expected " +
                       std::to_string(M::kId)};
  }
  M message;
  decode(frame.payload(), message);
  return message;
}

}  // namespace autochroma::link
