// CRC-16/MCRF4XX, the checksum MAVLink calls "X.25": reflected polynomial 0x1021
// (0x8408 reflected), initial value 0xFFFF, no final XOR. The check value of
// ASCII "123456789" is 0x6F91.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace autochroma::link {

inline constexpr uint16_t kCrcX25Init = 0xFFFF;

// One byte, the way the MAVLink specification writes it (crc_accumulate). The
// table-driven crcX25() below must agree with it; a test checks every byte value.
constexpr uint16_t crcAccumulate(uint8_t byte, uint16_t crc) {
  uint8_t tmp = static_cast<uint8_t>(byte ^ static_cast<uint8_t>(crc & 0xFFU));
  tmp = static_cast<uint8_t>(tmp ^ static_cast<uint8_t>(tmp << 4));
  return static_cast<uint16_t>((crc >> 8) ^ (static_cast<uint16_t>(tmp) << 8) ^
                               (static_cast<uint16_t>(tmp) << 3) ^ (tmp >> 4));
}

// Continues a running CRC over `data` (pass the previous result to chain calls).
uint16_t crcX25(std::span<const uint8_t> data, uint16_t crc = kCrcX25Init);

}  // namespace autochroma::link
