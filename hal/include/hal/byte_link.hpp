// A byte stream for telemetry: serial port, pty, UDP or file.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace autochroma::hal {

class ByteLink {
 public:
  virtual ~ByteLink() = default;
  // Writes what fits without blocking; returns the bytes taken (may be fewer).
  virtual size_t write(std::span<const uint8_t> bytes) = 0;
  // Reads what is available without blocking; returns the bytes read.
  virtual size_t read(std::span<uint8_t> buffer) = 0;
  virtual bool isOpen() const = 0;
};

}  // namespace autochroma::hal
