#include "link/sender.hpp"

#include "link/signing.hpp"

namespace autochroma::link {

FrameBytes Sender::encodeRaw(uint32_t msgid, uint8_t crc_extra, std::span<const uint8_t> payload,
                             Signing signing) {
  const bool sign = signer_ != nullptr && signing == Signing::kIfKeyed;
  FrameHeader header;
  header.incompat_flags = sign ? kIncompatSigned : 0;
  header.seq = seq_++;  // wraps at 256, as receivers expect
  header.sysid = sysid_;
  header.compid = compid_;
  header.msgid = msgid;
  FrameBytes out;
  out.size = encodeFrame(header, payload, crc_extra, out.data);
  if (sign) out.size = signer_->sign(out.data, out.size);
  return out;
}

}  // namespace autochroma::link
