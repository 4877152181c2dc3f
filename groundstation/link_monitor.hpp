// Link health from the receiver's side: byte and frame rates over a sliding
// window, loss from the parser's sequence gaps, and lost-link detection after
// a silence. Time is passed in (an injected clock's now), so tests move it by
// hand and a replay runs on the log's own time.
#pragma once

#include <cstdint>
#include <deque>

#include "groundstation/vehicle_state.hpp"
#include "link/parser.hpp"
#include "link/tunnel_chunks.hpp"

namespace autochroma::groundstation {

class LinkMonitor {
 public:
  static constexpr int64_t kDefaultLostAfterUs = 3'000'000;
  static constexpr int64_t kRateWindowUs = 1'000'000;

  explicit LinkMonitor(int64_t lost_after_us = kDefaultLostAfterUs)
      : lost_after_us_(lost_after_us) {}

  // `bytes` arrived at now_us (possibly 0 bytes: a poll with nothing new).
  void onBytes(size_t bytes, int64_t now_us);
  // A frame passed its CRC at now_us: the link is alive.
  void onFrame(int64_t now_us);

  // Refreshes `health` from the counters and the clock. The link is lost once
  // nothing valid has been heard for lost_after_us; the next frame recovers it.
  void update(const link::ParserStats& parser, const link::ReassemblyStats& reassembly,
              int64_t now_us, LinkHealth& health);

  int64_t lostAfterUs() const { return lost_after_us_; }

 private:
  struct Sample {
    int64_t at_us;
    size_t bytes;
    size_t frames;
  };
  void trim(int64_t now_us);

  int64_t lost_after_us_;
  std::deque<Sample> window_;
  std::optional<int64_t> last_frame_us_;
};

}  // namespace autochroma::groundstation
