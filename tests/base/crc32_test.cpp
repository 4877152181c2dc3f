#include "base/crc32.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "base/random.hpp"

namespace autochroma::base {
namespace {

std::span<const uint8_t> bytesOf(std::string_view s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

// Bit-at-a-time CRC-32 straight from the definition: reflected polynomial 0xEDB88320,
// initial value and final xor 0xFFFFFFFF.
uint32_t referenceCrc32(std::span<const uint8_t> data) {
  uint32_t c = 0xFFFFFFFFU;
  for (uint8_t byte : data) {
    c ^= byte;
    for (int k = 0; k < 8; ++k)
      c = (c & 1U) ? ((c >> 1) ^ 0xEDB88320U) : (c >> 1);
  }
  return c ^ 0xFFFFFFFFU;
}

std::vector<uint8_t> randomBytes(uint64_t seed, size_t n) {
  Random random(seed);
  std::vector<uint8_t> out(n);
  for (uint8_t& b : out)
    b = static_cast<uint8_t>(random.below(256));
  return out;
}

TEST(Crc32, CheckValue) {
  // The standard check value of CRC-32/ISO-HDLC (zlib, PNG).
  EXPECT_EQ(crc32(bytesOf("123456789")), 0xCBF43926U);
}

TEST(Crc32, KnownStrings) {
  EXPECT_EQ(crc32(bytesOf("The quick brown fox jumps over the lazy dog")), 0x414FA339U);
  EXPECT_EQ(crc32(bytesOf("a")), 0xE8B7BE43U);
}

TEST(Crc32, Empty) {
  // ~(~0) = 0: nothing hashed, nothing changed.
  EXPECT_EQ(crc32({}), 0U);
  // Continuing with no data returns the running value unchanged.
  EXPECT_EQ(crc32({}, 0xCBF43926U), 0xCBF43926U);
  EXPECT_EQ(crc32({}, 0x12345678U), 0x12345678U);
}

TEST(Crc32, IncrementalEqualsOneShotAtEverySplit) {
  const std::vector<uint8_t> data = randomBytes(1, 67);
  const std::span<const uint8_t> all(data);
  const uint32_t one_shot = crc32(all);
  for (size_t split = 0; split <= data.size(); ++split) {
    const uint32_t first = crc32(all.first(split));
    EXPECT_EQ(crc32(all.subspan(split), first), one_shot) << "split " << split;
  }
  // One byte at a time.
  uint32_t running = 0;
  for (size_t i = 0; i < data.size(); ++i)
    running = crc32(all.subspan(i, 1), running);
  EXPECT_EQ(running, one_shot);
  // "123456789" split in the middle.
  EXPECT_EQ(crc32(bytesOf("6789"), crc32(bytesOf("12345"))), 0xCBF43926U);
}

TEST(Crc32, MatchesBitwiseReferenceForShortLengths) {
  // Lengths 0..17 cover the byte tail alone, one to four 4-byte words, and every tail length.
  const std::vector<uint8_t> data = randomBytes(2, 17);
  for (size_t n = 0; n <= data.size(); ++n) {
    const std::span<const uint8_t> part = std::span<const uint8_t>(data).first(n);
    EXPECT_EQ(crc32(part), referenceCrc32(part)) << "length " << n;
  }
}

TEST(Crc32, MatchesBitwiseReferenceForLongAndUnalignedData) {
  const std::vector<uint8_t> data = randomBytes(3, 4096 + 3);
  for (size_t offset = 0; offset < 4; ++offset) {
    const std::span<const uint8_t> part = std::span<const uint8_t>(data).subspan(offset, 4096);
    EXPECT_EQ(crc32(part), referenceCrc32(part)) << "offset " << offset;
  }
  // All-zero and all-ones bytes exercise the tables at their extremes.
  const std::vector<uint8_t> zeros(1000, 0x00);
  const std::vector<uint8_t> ones(1000, 0xFF);
  EXPECT_EQ(crc32(zeros), referenceCrc32(zeros));
  EXPECT_EQ(crc32(ones), referenceCrc32(ones));
}

TEST(Crc32, DetectsSingleBitFlips) {
  const std::vector<uint8_t> data = randomBytes(4, 64);
  const uint32_t good = crc32(data);
  for (size_t i = 0; i < data.size(); ++i) {
    for (int bit = 0; bit < 8; ++bit) {
      std::vector<uint8_t> bad = data;
      bad[i] = static_cast<uint8_t>(bad[i] ^ (1U << bit));
      ASSERT_NE(crc32(bad), good) << "byte " << i << " bit " << bit;
    }
  }
}

}  // namespace
}  // namespace autochroma::base
