#include "linux/throttled_link.hpp"

#include <algorithm>
#include <cassert>

namespace autochroma::hal::linux_links {
namespace {

constexpr int64_t kBitUsPerByte = int64_t{ThrottledLink::kBitsPerByte} * 1'000'000;

}  // namespace

ThrottledLink::ThrottledLink(hal::ByteLink& inner, int baud, const hal::Clock& clock,
                             size_t fifo_bytes)
    : inner_(inner),
      clock_(clock),
      baud_(std::max(baud, 1)),
      fifo_bytes_(fifo_bytes),
      last_us_(clock.nowUs()) {
  assert(baud > 0);
}

void ThrottledLink::drain() {
  const int64_t now_us = clock_.nowUs();
  const int64_t elapsed_us = std::max<int64_t>(now_us - last_us_, 0);
  last_us_ = now_us;
  if (queued_bytes_ == 0) {
    // An idle line does not bank time: the next byte starts when it is written.
    partial_bit_us_ = 0;
    return;
  }
  // Time to empty the FIFO; beyond it the line is idle. Checking first keeps
  // elapsed_us * baud_ below queued * 1e7 + baud_, far from overflow.
  const int64_t empty_after_us =
      (static_cast<int64_t>(queued_bytes_) * kBitUsPerByte - partial_bit_us_ + baud_ - 1) / baud_;
  if (elapsed_us >= empty_after_us) {
    queued_bytes_ = 0;
    partial_bit_us_ = 0;
    return;
  }
  const int64_t progress = partial_bit_us_ + elapsed_us * baud_;
  queued_bytes_ -= static_cast<size_t>(progress / kBitUsPerByte);
  partial_bit_us_ = progress % kBitUsPerByte;
}

size_t ThrottledLink::write(std::span<const uint8_t> bytes) {
  drain();
  const size_t room = fifo_bytes_ - queued_bytes_;
  const size_t taken = inner_.write(bytes.first(std::min(room, bytes.size())));
  queued_bytes_ += taken;
  counts_.offered += bytes.size();
  counts_.accepted += taken;
  counts_.refused += bytes.size() - taken;
  return taken;
}

}  // namespace autochroma::hal::linux_links
