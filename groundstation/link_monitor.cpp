#include "groundstation/link_monitor.hpp"

namespace autochroma::groundstation {

void LinkMonitor::onBytes(size_t bytes, int64_t now_us) {
  if (bytes == 0) return;
  window_.push_back({now_us, bytes, 0});
  trim(now_us);
}

void LinkMonitor::onFrame(int64_t now_us) {
  window_.push_back({now_us, 0, 1});
  last_frame_us_ = now_us;
  trim(now_us);
}

void LinkMonitor::trim(int64_t now_us) {
  while (!window_.empty() && window_.front().at_us <= now_us - kRateWindowUs)
    window_.pop_front();
}

void LinkMonitor::update(const link::ParserStats& parser, const link::ReassemblyStats& reassembly,
                         int64_t now_us, LinkHealth& health) {
  trim(now_us);
  size_t bytes = 0;
  size_t frames = 0;
  for (const Sample& s : window_) {
    bytes += s.bytes;
    frames += s.frames;
  }
  // A window shorter than a second at the start of a link would overstate
  // nothing: rates are per the full window, as a meter that just switched on.
  const double window_s = static_cast<double>(kRateWindowUs) * 1e-6;
  health.bytes_per_s = static_cast<double>(bytes) / window_s;
  health.frames_per_s = static_cast<double>(frames) / window_s;
  health.bytes = parser.bytes_in;
  health.frames = parser.frames_ok;
  health.frames_lost = parser.frames_lost;
  const uint64_t expected = parser.frames_ok + parser.frames_lost;
  health.loss_percent =
      expected == 0 ? 0.0 : 100.0 * static_cast<double>(parser.frames_lost) / expected;
  health.crc_errors = parser.crc_errors;
  health.bad_signatures = parser.signature_failures;
  health.dropped_chunks = reassembly.dropped_timeout + reassembly.dropped_overflow +
                          reassembly.malformed_chunks + reassembly.oversized_chunks;
  health.last_heard_us = last_frame_us_;
  const bool silent = last_frame_us_ && now_us - *last_frame_us_ >= lost_after_us_;
  if (silent && !health.lost) health.lost_since_us = *last_frame_us_;
  health.lost = silent;
}

}  // namespace autochroma::groundstation
