// Fits telemetry into a link of a given rate without ever blocking the control
// loop (docs/architecture.md).
//
// Messages wait in one queue per priority (traffic_kind.hpp). poll() writes
// frames, highest priority first, while the link takes them and a token bucket
// at the configured rate allows; a frame the link takes only in part is
// finished first at the next poll (bytes of two frames never interleave).
// Frames are encoded only when they are written, so their sequence numbers
// have no gaps for what the scheduler drops, and a receiver's loss count is the
// link's alone. Bulk kinds also draw on a second bucket, `bulk_share` of the
// rate, so pictures never crowd out the rest even on an idle link.
//
// Queues are bounded (bytes and items). When a new message does not fit, the
// oldest unstarted message of the lowest priority present goes first, bulk
// before anything else; if everything queued outranks the newcomer, the
// newcomer is dropped. Periodic kinds can replace their own queued, unsent
// predecessor (a newer pose makes the older worthless). Every drop and
// replacement is counted per kind.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hal/byte_link.hpp"
#include "link/frame.hpp"
#include "link/messages.hpp"
#include "link/sender.hpp"
#include "link/tunnel_chunks.hpp"
#include "telemetry/traffic_kind.hpp"

namespace autochroma::telemetry {

struct SchedulerConfig {
  // The line's capacity; 0 means unlimited (UDP, a file), and then only the
  // link's own refusals hold traffic back.
  double link_bytes_per_s = 0.0;
  double bulk_share = 0.25;  // of link_bytes_per_s, for thumbnails and maps
  double burst_s = 0.05;     // the bucket holds this much time (at least one frame)
  size_t max_queued_bytes = 64 * 1024;
  size_t max_queued_items = 512;
  int64_t utilisation_window_us = 1'000'000;
  // Whether the sender signs kIfKeyed frames (13 more bytes each).
  bool signing = false;

  // A serial line at `baud`, 8N1 (10 bits a byte); queues hold 4 s of it.
  static SchedulerConfig forBaud(int baud);
  // The transmit buffer to model under the line (ThrottledLink's FIFO): 50 ms
  // of line time. It must outlast one control step (33 ms at 30 Hz), or the
  // line idles between polls; a 64-byte UART FIFO carries only 64 bytes a
  // step, 1.9 kB/s, whatever the baud. Much more and priorities stop
  // mattering, since what sits in the buffer cannot be overtaken.
  static size_t lineBufferBytes(int baud);
};

struct KindStats {
  uint64_t queued = 0;      // messages accepted into the queue
  uint64_t sent = 0;        // messages completely written
  uint64_t frames = 0;      // frames completely written
  uint64_t bytes = 0;       // bytes written
  uint64_t dropped = 0;     // evicted or refused for room
  uint64_t superseded = 0;  // replaced by a newer message of the same kind
};

struct SchedulerStats {
  uint64_t bytes_sent = 0;
  uint64_t frames_sent = 0;
  std::array<KindStats, kTrafficKinds> kinds{};
  // Bytes sent / capacity, over the last complete window and since the first
  // poll; -1 when the rate is unlimited. Bytes count when the link takes
  // them, so a window may exceed 1 by what waits in the line's buffer.
  double utilisation = -1.0;
  double mean_utilisation = -1.0;

  const KindStats& of(TrafficKind kind) const { return kinds[static_cast<size_t>(kind)]; }
  uint64_t dropped() const;
};

class Scheduler {
 public:
  // `link` and `sender` must outlive the scheduler.
  Scheduler(hal::ByteLink& link, link::Sender& sender, SchedulerConfig config);

  // A MAVLink message. With `replace`, an unsent message of the same kind
  // and key is replaced in place.
  template <typename M>
  void enqueueMessage(TrafficKind kind, const M& message, link::Sender::Signing signing,
                      std::optional<uint32_t> replace = std::nullopt) {
    link::PayloadBuffer payload;
    const size_t n = link::encode(message, payload);
    Frame f{M::kId, M::kCrcExtra, signing,
            std::vector<uint8_t>(payload.begin(), payload.begin() + n)};
    enqueue(kind, {std::move(f)}, replace);
  }
  // A serialised protobuf envelope, as TUNNEL chunks (never signed).
  void enqueueEnvelope(TrafficKind kind, std::span<const uint8_t> envelope,
                       std::optional<uint32_t> replace = std::nullopt);

  // Writes what the link and the buckets allow at `now_us`; never waits.
  void poll(int64_t now_us);

  size_t queuedItems() const;
  // Messages of `kind` waiting (a started one included).
  size_t pending(TrafficKind kind) const;
  size_t queuedBytes() const { return queued_bytes_; }
  // Nothing queued and no frame half written.
  bool idle() const { return queuedItems() == 0 && current_.size == 0; }
  const SchedulerStats& stats() const { return stats_; }
  const SchedulerConfig& config() const { return config_; }

 private:
  struct Frame {
    uint32_t msgid = 0;
    uint8_t crc_extra = 0;
    link::Sender::Signing signing = link::Sender::Signing::kNever;
    std::vector<uint8_t> payload;
  };
  struct Item {
    TrafficKind kind;
    std::optional<uint32_t> key;
    std::vector<Frame> frames;
    size_t next_frame = 0;  // frames before it have been handed to the link
    size_t bytes_left = 0;  // wire bytes of frames not yet started
  };

  void enqueue(TrafficKind kind, std::vector<Frame> frames, std::optional<uint32_t> replace);
  size_t wireBytes(const Frame& frame) const;
  // Makes room for `bytes` more of priority `priority`; false if the
  // newcomer itself must go.
  bool makeRoom(Priority priority, size_t bytes);
  void refill(int64_t now_us);
  void updateUtilisation(int64_t now_us);
  // Writes the rest of current_; true when it is done.
  bool writeCurrent();
  std::deque<Item>* nextQueue();

  hal::ByteLink& link_;
  link::Sender& sender_;
  SchedulerConfig config_;
  link::ChunkSplitter splitter_{0, 0};
  std::array<std::deque<Item>, kPriorities> queues_;
  size_t queued_bytes_ = 0;

  link::FrameBytes current_;  // size 0: none in progress
  size_t current_offset_ = 0;
  TrafficKind current_kind_ = TrafficKind::kHeartbeat;
  bool current_ends_item_ = false;

  double tokens_ = 0.0;
  double bulk_tokens_ = 0.0;
  std::optional<int64_t> last_us_;
  std::optional<int64_t> first_us_;
  int64_t window_start_us_ = 0;
  uint64_t window_bytes_ = 0;
  SchedulerStats stats_;
};

}  // namespace autochroma::telemetry
