// One serialised protobuf envelope carried as a series of TUNNEL messages.
//
// payload_type kTunnelTypeProtobufChunk (0xAC00 = 44032: in the >= 32768 range
// MAVLink leaves to private use; "AC" for autochroma). Each TUNNEL payload
// (128 bytes, of which payload_length are valid) is:
//   0  uint16 message_id    rolling per sender; identifies one envelope
//   2  uint16 chunk_index   0 .. chunk_count-1
//   4  uint16 chunk_count   >= 1
//   6  uint32 total_length  envelope bytes
//   10 data                 118 bytes in every chunk but the last, which holds
//                           the rest (0 for an empty envelope)
// all little-endian. A future layout gets a new payload_type, not a version byte.
//
// The Reassembler tolerates reordering and duplicates. A lost chunk loses only
// its own envelope, when that envelope times out. Memory is bounded: when a new
// envelope does not fit (too many in flight, or too many bytes), the oldest
// incomplete envelopes are dropped to make room, since newer telemetry is
// worth more; an envelope larger than the whole budget is refused. Every drop
// is counted.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "link/messages.hpp"

namespace autochroma::link {

inline constexpr uint16_t kTunnelTypeProtobufChunk = 0xAC00;
inline constexpr size_t kChunkHeaderLen = 10;
inline constexpr size_t kChunkDataCapacity = Tunnel::kPayloadCapacity - kChunkHeaderLen;
inline constexpr size_t kMaxChunkCount = 0xFFFF;
inline constexpr size_t kMaxEnvelopeBytes = kMaxChunkCount * kChunkDataCapacity;

struct ChunkHeader {
  uint16_t message_id = 0;
  uint16_t chunk_index = 0;
  uint16_t chunk_count = 0;
  uint32_t total_length = 0;
};

// Checks a TUNNEL against the layout above; the error names the field.
base::Expected<ChunkHeader> parseChunkHeader(const Tunnel& tunnel);

class ChunkSplitter {
 public:
  ChunkSplitter(uint8_t target_system, uint8_t target_component)
      : target_system_(target_system), target_component_(target_component) {}

  // The TUNNELs for one envelope, in order; the next call uses the next id.
  base::Expected<std::vector<Tunnel>> split(std::span<const uint8_t> envelope);

  uint16_t nextMessageId() const { return next_id_; }

 private:
  uint8_t target_system_;
  uint8_t target_component_;
  uint16_t next_id_ = 0;
};

struct ReassemblerLimits {
  size_t max_in_flight = 8;              // incomplete envelopes kept at once
  size_t max_buffered_bytes = 1u << 20;  // their total_length summed
  int64_t timeout_us = 2'000'000;        // since the envelope's last new chunk
};

struct ReassemblyStats {
  uint64_t chunks_accepted = 0;
  uint64_t duplicate_chunks = 0;
  uint64_t malformed_chunks = 0;  // bad header, or disagrees with its envelope
  uint64_t foreign_chunks = 0;    // another payload_type: not ours, ignored
  uint64_t oversized_chunks = 0;  // of an envelope larger than max_buffered_bytes
  uint64_t completed = 0;
  uint64_t dropped_timeout = 0;   // envelopes
  uint64_t dropped_overflow = 0;  // envelopes evicted to make room
};

class Reassembler {
 public:
  explicit Reassembler(ReassemblerLimits limits = {}) : limits_(limits) {}

  // One TUNNEL from (sysid, compid), received at now_us. Returns the envelope
  // when this chunk completes it.
  std::optional<std::vector<uint8_t>> add(uint8_t sysid, uint8_t compid, const Tunnel& tunnel,
                                          int64_t now_us);

  // Drops envelopes idle for longer than the timeout (add() calls this too).
  void expire(int64_t now_us);

  size_t inFlight() const { return pending_.size(); }
  size_t bufferedBytes() const { return buffered_bytes_; }
  const ReassemblyStats& stats() const { return stats_; }

 private:
  struct Pending {
    uint64_t key;
    ChunkHeader header;
    std::vector<uint8_t> data;
    std::vector<bool> have;
    size_t received = 0;
    int64_t last_us = 0;
  };
  struct Completed {
    uint64_t key;
    int64_t at_us;
  };

  bool recentlyCompleted(uint64_t key) const;
  void rememberCompleted(uint64_t key, int64_t now_us);
  void drop(size_t index);

  ReassemblerLimits limits_;
  std::vector<Pending> pending_;  // oldest first
  size_t buffered_bytes_ = 0;
  // Late duplicates of a finished envelope must not start a new one that can
  // only time out, so finished keys are kept for one timeout.
  std::vector<Completed> completed_;
  ReassemblyStats stats_;
};

}  // namespace autochroma::link
