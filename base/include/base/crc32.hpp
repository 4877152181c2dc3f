// CRC-32 (IEEE 802.3, reflected polynomial 0xEDB88320), as in zlib and PNG.
// Used to checksum files we write; the check value of "123456789" is 0xCBF43926.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace autochroma::base {

// Continues a running CRC: pass the previous result as `crc` (0 to start).
uint32_t crc32(std::span<const uint8_t> data, uint32_t crc = 0);

}  // namespace autochroma::base
