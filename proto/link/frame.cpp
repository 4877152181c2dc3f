#include "link/frame.hpp"

#include <cassert>
#include <cstring>

#include "link/crc_x25.hpp"

namespace autochroma::link {

size_t truncatedLength(std::span<const uint8_t> payload) {
  size_t n = payload.size();
  while (n > 1 && payload[n - 1] == 0)
    --n;
  return n;
}

uint16_t frameChecksum(std::span<const uint8_t> covered, uint8_t crc_extra) {
  const uint16_t crc = crcX25(covered);
  return crcAccumulate(crc_extra, crc);
}

size_t encodeFrame(const FrameHeader& header, std::span<const uint8_t> payload, uint8_t crc_extra,
                   std::span<uint8_t> out, bool truncate) {
  assert(payload.size() <= kMaxPayloadLen);
  assert(out.size() >= kHeaderLen + payload.size() + kChecksumLen);
  const size_t len = truncate ? truncatedLength(payload) : payload.size();
  uint8_t* p = out.data();
  p[0] = kStxV2;
  p[1] = static_cast<uint8_t>(len);
  p[2] = header.incompat_flags;
  p[3] = header.compat_flags;
  p[4] = header.seq;
  p[5] = header.sysid;
  p[6] = header.compid;
  p[7] = static_cast<uint8_t>(header.msgid);
  p[8] = static_cast<uint8_t>(header.msgid >> 8);
  p[9] = static_cast<uint8_t>(header.msgid >> 16);
  if (len > 0) std::memcpy(p + kHeaderLen, payload.data(), len);
  const uint16_t crc = frameChecksum(out.subspan(1, kHeaderLen - 1 + len), crc_extra);
  p[kHeaderLen + len] = static_cast<uint8_t>(crc);
  p[kHeaderLen + len + 1] = static_cast<uint8_t>(crc >> 8);
  return kHeaderLen + len + kChecksumLen;
}

uint16_t FrameView::checksum() const {
  const size_t at = kHeaderLen + payloadLength();
  return static_cast<uint16_t>(bytes_[at] | (bytes_[at + 1] << 8));
}

std::span<const uint8_t> FrameView::signature() const {
  if (!isSigned()) return {};
  return bytes_.subspan(kHeaderLen + payloadLength() + kChecksumLen, kSignatureLen);
}

FrameBytes FrameBytes::copyOf(const FrameView& frame) {
  FrameBytes out;
  const std::span<const uint8_t> bytes = frame.bytes();
  assert(bytes.size() <= out.data.size());
  std::memcpy(out.data.data(), bytes.data(), bytes.size());
  out.size = bytes.size();
  out.authenticated = frame.authenticated();
  return out;
}

}  // namespace autochroma::link
