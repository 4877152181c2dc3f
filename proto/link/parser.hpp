// An incremental MAVLink v2 byte-stream parser.
//
// Bytes arrive in chunks of any size, cut anywhere. The parser finds each STX
// with memchr, checks the header, waits for the rest of the frame (never more
// than kMaxFrameLen bytes, so every length is bounded), checks the CRC with the
// message's CRC_EXTRA, and hands complete frames to a sink. Frames that lie
// inside one chunk are handed over in place, without a copy; only a frame cut
// by a chunk boundary is copied, into a fixed buffer.
//
// A candidate that fails (unsupported incompat flags, an id with no known
// CRC_EXTRA, a CRC mismatch) costs one byte: the search restarts at the byte
// after its STX, so a real frame starting inside the bad one is still found.
// MAVLink v1 frames (STX 0xFE) are not parsed; their bytes count as discarded.
//
// Every input byte ends up in exactly one of: an accepted frame, the discarded
// count, or the pending partial frame (bytes_in == bytes_in_frames +
// bytes_discarded + pendingBytes()).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <type_traits>
#include <vector>

#include "link/frame.hpp"

namespace autochroma::link {

class Verifier;

struct ParserStats {
  uint64_t bytes_in = 0;
  uint64_t bytes_in_frames = 0;
  uint64_t bytes_discarded = 0;
  uint64_t frames_ok = 0;
  uint64_t crc_errors = 0;
  uint64_t unknown_ids = 0;         // candidates whose id has no CRC_EXTRA here
  uint64_t bad_incompat_flags = 0;  // flags other than "signed": must be dropped
  uint64_t signature_failures = 0;  // with a Verifier: bad, replayed or stale
  uint64_t sequence_gaps = 0;       // over all streams
  uint64_t frames_lost = 0;         // over all streams, from sequence numbers
  uint64_t untracked_frames = 0;    // accepted, but beyond kMaxStreams streams
};

// Sequence accounting for one (sysid, compid). A duplicate or a reordered frame
// looks like a gap of up to 255 frames, as in other MAVLink tools.
struct StreamStats {
  uint8_t sysid = 0;
  uint8_t compid = 0;
  uint8_t last_seq = 0;
  uint64_t frames = 0;
  uint64_t gaps = 0;
  uint64_t lost = 0;
};

// A non-owning callable for accepted frames (no std::function allocation).
class FrameSink {
 public:
  // Borrows `f`: a temporary lambda lives until the feed() call returns, which is
  // as long as the sink is used.
  template <typename F>
  requires(!std::is_same_v<std::decay_t<F>, FrameSink>)
      FrameSink(F&& f)  // NOLINT(google-explicit-constructor): lambdas convert implicitly
      : ctx_(const_cast<void*>(static_cast<const void*>(&f))),
        fn_([](void* ctx, const FrameView& frame) {
          (*static_cast<std::remove_reference_t<F>*>(ctx))(frame);
        }) {}
  void operator()(const FrameView& frame) const { fn_(ctx_, frame); }

 private:
  void* ctx_;
  void (*fn_)(void*, const FrameView&);
};

class FrameParser {
 public:
  // Streams beyond this many are not tracked (garbage that passes a CRC by
  // chance must not grow memory without bound).
  static constexpr size_t kMaxStreams = 256;

  // With a Verifier, signed frames that fail verification are dropped and
  // counted; unsigned frames still pass (FrameView::authenticated() tells them
  // apart), since only command and parameter traffic is signed.
  explicit FrameParser(Verifier* verifier = nullptr) : verifier_(verifier) {}

  // The sink may be called several times; the views die when it returns.
  void feed(std::span<const uint8_t> bytes, FrameSink sink);
  void feed(std::span<const uint8_t> bytes, std::vector<FrameBytes>& out);

  // Forgets a partial frame (its bytes count as discarded); stats stay.
  void reset();

  size_t pendingBytes() const { return carry_len_; }
  const ParserStats& stats() const { return stats_; }
  std::span<const StreamStats> streams() const { return streams_; }
  // nullptr when (sysid, compid) has not been seen.
  const StreamStats* stream(uint8_t sysid, uint8_t compid) const;

 private:
  size_t scan(const uint8_t* p, size_t n, FrameSink& sink);
  void track(const FrameView& frame);

  Verifier* verifier_;
  ParserStats stats_;
  std::vector<StreamStats> streams_;
  size_t last_stream_ = 0;
  // Twice a frame: a partial frame (< kMaxFrameLen bytes) plus enough new bytes
  // to complete any frame that starts inside it.
  std::array<uint8_t, 2 * kMaxFrameLen> carry_{};
  size_t carry_len_ = 0;
};

}  // namespace autochroma::link
