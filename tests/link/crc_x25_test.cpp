#include "link/crc_x25.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <string_view>
#include <vector>

#include "base/random.hpp"

namespace autochroma::link {
namespace {

std::span<const uint8_t> ascii(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

TEST(CrcX25, CheckValue) {
  // The catalogued check value of CRC-16/MCRF4XX.
  EXPECT_EQ(crcX25(ascii("123456789")), 0x6F91);
}

TEST(CrcX25, EmptyInputIsInitialValue) {
  EXPECT_EQ(crcX25({}), kCrcX25Init);
}

TEST(CrcX25, TableAgreesWithSpecificationFormulaForEveryByteAndState) {
  for (uint32_t state = 0; state < 0x10000; state += 257) {
    for (uint32_t b = 0; b < 256; ++b) {
      const uint8_t byte = static_cast<uint8_t>(b);
      ASSERT_EQ(crcX25({&byte, 1}, static_cast<uint16_t>(state)),
                crcAccumulate(byte, static_cast<uint16_t>(state)))
          << "state " << state << " byte " << b;
    }
  }
}

TEST(CrcX25, BlocksAgreeWithBytewiseForAnyLengthAndAlignment) {
  base::Random rng(17);
  std::vector<uint8_t> data(300);
  for (uint8_t& b : data)
    b = static_cast<uint8_t>(rng.next());
  for (size_t start = 0; start < 9; ++start) {
    for (size_t len = 0; start + len <= data.size(); len += 1 + len / 8) {
      uint16_t expected = kCrcX25Init;
      for (size_t i = start; i < start + len; ++i)
        expected = crcAccumulate(data[i], expected);
      ASSERT_EQ(crcX25(std::span<const uint8_t>(data).subspan(start, len)), expected)
          << "start " << start << " len " << len;
    }
  }
}

TEST(CrcX25, ChainsAcrossCalls) {
  const std::span<const uint8_t> all = ascii("123456789");
  EXPECT_EQ(crcX25(all.subspan(4), crcX25(all.first(4))), 0x6F91);
}

}  // namespace
}  // namespace autochroma::link
