#include "link/crc_x25.hpp"

#include <array>

namespace autochroma::link {
namespace {

// Slicing-by-8: table k gives the CRC change of a byte followed by k zero
// bytes, so eight bytes cost eight independent lookups instead of a chain of
// eight dependent ones. The parser checks every byte it accepts, and this is
// about three times faster than one lookup per byte.
using Tables = std::array<std::array<uint16_t, 256>, 8>;

constexpr Tables makeTables() {
  Tables t{};
  for (unsigned i = 0; i < 256; ++i)
    t[0][i] = crcAccumulate(static_cast<uint8_t>(i), 0);
  for (size_t k = 1; k < t.size(); ++k) {
    for (unsigned i = 0; i < 256; ++i)
      t[k][i] = static_cast<uint16_t>((t[k - 1][i] >> 8) ^ t[0][t[k - 1][i] & 0xFFU]);
  }
  return t;
}

constexpr Tables kTables = makeTables();

}  // namespace

// crcAccumulate is linear in the CRC state, so accumulate(b, crc) ==
// (crc >> 8) ^ accumulate(b ^ (crc & 0xFF), 0), which is what table 0 holds.
uint16_t crcX25(std::span<const uint8_t> data, uint16_t crc) {
  const uint8_t* p = data.data();
  size_t n = data.size();
  for (; n >= 8; n -= 8, p += 8) {
    // The 16-bit state only reaches the first two bytes of the block.
    const unsigned lo = (crc ^ p[0]) & 0xFFU;
    const unsigned hi = ((crc >> 8) ^ p[1]) & 0xFFU;
    crc = static_cast<uint16_t>(kTables[7][lo] ^ kTables[6][hi] ^ kTables[5][p[2]] ^
                                kTables[4][p[3]] ^ kTables[3][p[4]] ^ kTables[2][p[5]] ^
                                kTables[1][p[6]] ^ kTables[0][p[7]]);
  }
  for (; n > 0; --n, ++p)
    crc = static_cast<uint16_t>((crc >> 8) ^ kTables[0][(crc ^ *p) & 0xFFU]);
  return crc;
}

}  // namespace autochroma::link
