#include "link/parser.hpp"

#include <algorithm>
#include <cassert>
#include <cstring>

#include "link/messages.hpp"
#include "link/signing.hpp"

namespace autochroma::link {

void FrameParser::feed(std::span<const uint8_t> bytes, FrameSink sink) {
  stats_.bytes_in += bytes.size();
  if (carry_len_ > 0) {
    const size_t old = carry_len_;
    const size_t take = std::min(bytes.size(), carry_.size() - old);
    std::memcpy(carry_.data() + old, bytes.data(), take);
    carry_len_ += take;
    const size_t consumed = scan(carry_.data(), carry_len_, sink);
    if (consumed >= old) {
      // Past the old bytes: go on in the caller's buffer, from where the scan
      // stopped (bytes copied but not consumed are scanned there, once).
      carry_len_ = 0;
      bytes = bytes.subspan(consumed - old);
    } else {
      // Stuck on a frame that began in the old bytes. It is at most
      // kMaxFrameLen long and carry_ had room for that many more, so all of
      // `bytes` was taken.
      assert(take == bytes.size());
      std::memmove(carry_.data(), carry_.data() + consumed, carry_len_ - consumed);
      carry_len_ -= consumed;
      return;
    }
  }
  const size_t consumed = scan(bytes.data(), bytes.size(), sink);
  const size_t tail = bytes.size() - consumed;
  assert(tail < kMaxFrameLen);
  if (tail > 0) std::memcpy(carry_.data(), bytes.data() + consumed, tail);
  carry_len_ = tail;
}

void FrameParser::feed(std::span<const uint8_t> bytes, std::vector<FrameBytes>& out) {
  auto push = [&out](const FrameView& frame) { out.push_back(FrameBytes::copyOf(frame)); };
  feed(bytes, FrameSink(push));
}

void FrameParser::reset() {
  stats_.bytes_discarded += carry_len_;
  carry_len_ = 0;
}

// Returns how many bytes of p[0, n) are final; the rest is the start of a
// frame that needs more bytes.
size_t FrameParser::scan(const uint8_t* p, size_t n, FrameSink& sink) {
  size_t i = 0;
  for (;;) {
    const void* hit = i < n ? std::memchr(p + i, kStxV2, n - i) : nullptr;
    if (hit == nullptr) {
      stats_.bytes_discarded += n - i;
      return n;
    }
    const size_t at = static_cast<size_t>(static_cast<const uint8_t*>(hit) - p);
    stats_.bytes_discarded += at - i;
    i = at;
    const size_t avail = n - at;
    if (avail < 3) return at;
    const uint8_t len = p[at + 1];
    const uint8_t flags = p[at + 2];
    if ((flags & ~kIncompatSigned) != 0) {
      ++stats_.bad_incompat_flags;
      ++stats_.bytes_discarded;
      ++i;
      continue;
    }
    if (avail < kHeaderLen) return at;
    const uint32_t msgid = static_cast<uint32_t>(p[at + 7]) |
                           (static_cast<uint32_t>(p[at + 8]) << 8) |
                           (static_cast<uint32_t>(p[at + 9]) << 16);
    const MessageInfo* info = findMessageInfo(msgid);
    if (info == nullptr) {
      ++stats_.unknown_ids;
      ++stats_.bytes_discarded;
      ++i;
      continue;
    }
    const size_t total = frameLength(len, flags);
    if (avail < total) return at;
    const uint16_t crc = frameChecksum({p + at + 1, kHeaderLen - 1 + len}, info->crc_extra);
    const size_t crc_at = at + kHeaderLen + len;
    if (crc != static_cast<uint16_t>(p[crc_at] | (p[crc_at + 1] << 8))) {
      ++stats_.crc_errors;
      ++stats_.bytes_discarded;
      ++i;
      continue;
    }
    const std::span<const uint8_t> bytes(p + at, total);
    bool authenticated = false;
    if (verifier_ != nullptr && (flags & kIncompatSigned) != 0) {
      if (verifier_->verify(FrameView(bytes)) != VerifyResult::kAccepted) {
        // A whole, CRC-valid frame: skip it all rather than resync inside it.
        ++stats_.signature_failures;
        stats_.bytes_discarded += total;
        i = at + total;
        continue;
      }
      authenticated = true;
    }
    const FrameView frame(bytes, authenticated);
    ++stats_.frames_ok;
    stats_.bytes_in_frames += total;
    track(frame);
    sink(frame);
    i = at + total;
  }
}

void FrameParser::track(const FrameView& frame) {
  StreamStats* s = nullptr;
  if (last_stream_ < streams_.size() && streams_[last_stream_].sysid == frame.sysid() &&
      streams_[last_stream_].compid == frame.compid()) {
    s = &streams_[last_stream_];
  } else {
    for (size_t k = 0; k < streams_.size(); ++k) {
      if (streams_[k].sysid == frame.sysid() && streams_[k].compid == frame.compid()) {
        s = &streams_[k];
        last_stream_ = k;
        break;
      }
    }
  }
  if (s == nullptr) {
    if (streams_.size() >= kMaxStreams) {
      ++stats_.untracked_frames;
      return;
    }
    streams_.push_back({frame.sysid(), frame.compid(), frame.seq(), 1, 0, 0});
    last_stream_ = streams_.size() - 1;
    return;
  }
  const uint8_t expected = static_cast<uint8_t>(s->last_seq + 1);
  const uint8_t gap = static_cast<uint8_t>(frame.seq() - expected);
  if (gap != 0) {
    ++s->gaps;
    s->lost += gap;
    ++stats_.sequence_gaps;
    stats_.frames_lost += gap;
  }
  s->last_seq = frame.seq();
  ++s->frames;
}

const StreamStats* FrameParser::stream(uint8_t sysid, uint8_t compid) const {
  for (const StreamStats& s : streams_)
    if (s.sysid == sysid && s.compid == compid) return &s;
  return nullptr;
}

}  // namespace autochroma::link
