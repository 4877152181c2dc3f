#include "base/crc32.hpp"

#include <array>

namespace autochroma::base {
namespace {

// Slicing-by-4 tables: a 2 MiB colour map is checksummed on every save and load,
// and four table lookups per 32-bit word are about 3x faster than one per byte.
using Tables = std::array<std::array<uint32_t, 256>, 4>;

constexpr Tables makeTables() {
  Tables t{};
  for (uint32_t i = 0; i < 256; ++i) {
    uint32_t c = i;
    for (int k = 0; k < 8; ++k)
      c = (c & 1U) ? (0xEDB88320U ^ (c >> 1)) : (c >> 1);
    t[0][i] = c;
  }
  for (uint32_t i = 0; i < 256; ++i) {
    for (size_t s = 1; s < 4; ++s)
      t[s][i] = (t[s - 1][i] >> 8) ^ t[0][t[s - 1][i] & 0xFFU];
  }
  return t;
}

constexpr Tables kTables = makeTables();

}  // namespace

uint32_t crc32(std::span<const uint8_t> data, uint32_t crc) {
  uint32_t c = ~crc;
  size_t i = 0;
  const size_t n = data.size();
  for (; i + 4 <= n; i += 4) {
    c ^= static_cast<uint32_t>(data[i]) | (static_cast<uint32_t>(data[i + 1]) << 8) |
         (static_cast<uint32_t>(data[i + 2]) << 16) | (static_cast<uint32_t>(data[i + 3]) << 24);
    c = kTables[3][c & 0xFFU] ^ kTables[2][(c >> 8) & 0xFFU] ^ kTables[1][(c >> 16) & 0xFFU] ^
        kTables[0][c >> 24];
  }
  for (; i < n; ++i)
    c = kTables[0][(c ^ data[i]) & 0xFFU] ^ (c >> 8);
  return ~c;
}

}  // namespace autochroma::base
