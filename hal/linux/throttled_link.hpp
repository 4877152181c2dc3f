// A ByteLink decorator that models a serial line's rate, so that the simulator
// and tests see what a 57600 or 921600 baud radio would really carry, and can
// measure link utilisation deterministically under an injected clock.
//
// The model is a UART: a transmit FIFO of `fifo_bytes` drained onto the line at
// baud / 10 bytes per second (8N1: start bit, 8 data bits, stop bit). write()
// accepts at most the FIFO's free space, which is what the line has sent since
// earlier writes plus whatever was free already; the rest is refused (returned
// as not taken), as a non-blocking UART driver would. The drain is exact
// integer arithmetic (the fraction of a byte carries over between calls), so
// a run is reproducible to the byte.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "hal/byte_link.hpp"
#include "hal/clock.hpp"

namespace autochroma::hal::linux_links {

struct ThrottleCounts {
  uint64_t offered = 0;   // bytes passed to write()
  uint64_t accepted = 0;  // bytes taken (and passed on to the inner link)
  uint64_t refused = 0;   // offered - accepted
};

class ThrottledLink final : public hal::ByteLink {
 public:
  static constexpr int kBitsPerByte = 10;          // 8N1
  static constexpr size_t kDefaultFifoBytes = 64;  // a typical UART or radio buffer

  // `inner` and `clock` must outlive the link. `baud` must be positive.
  ThrottledLink(hal::ByteLink& inner, int baud, const hal::Clock& clock,
                size_t fifo_bytes = kDefaultFifoBytes);

  size_t write(std::span<const uint8_t> bytes) override;
  // Reading is not throttled: the far side's rate is the far side's business.
  size_t read(std::span<uint8_t> buffer) override { return inner_.read(buffer); }
  bool isOpen() const override { return inner_.isOpen(); }

  const ThrottleCounts& counts() const { return counts_; }
  // Bytes still in the modelled FIFO, not yet on the line, as of the last write().
  size_t queuedBytes() const { return queued_bytes_; }
  double lineBytesPerSecond() const { return static_cast<double>(baud_) / kBitsPerByte; }
  int baud() const { return baud_; }

 private:
  // Moves the FIFO forward to the clock's now.
  void drain();

  hal::ByteLink& inner_;
  const hal::Clock& clock_;
  int64_t baud_;
  size_t fifo_bytes_;
  size_t queued_bytes_ = 0;
  int64_t last_us_;
  // Progress on the byte now on the wire, in bit-microseconds: each µs adds
  // `baud`, and a byte is done at kBitsPerByte * 1e6.
  int64_t partial_bit_us_ = 0;
  ThrottleCounts counts_;
};

}  // namespace autochroma::hal::linux_links
