// A colour map file written on one architecture loads on every other, and
// each writes the same bytes: checked against the golden files that amd64,
// arm64 and armhf wrote (testdata/portability/ARCH/colormap.bin), whichever
// architecture runs this. The byte order of the fields is checked at their
// offsets, not assumed from a round trip on one host.
#include <gtest/gtest.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/crc32.hpp"
#include "golden_files.hpp"
#include "portable_samples.hpp"
#include "vision/color_map_file.hpp"

namespace autochroma::portability {
namespace {

void expectSameMap(const vision::ColorMap& got, const vision::ColorMap& want) {
  EXPECT_EQ(got.quantizer(), want.quantizer());
  EXPECT_EQ(got.space(), want.space());
  EXPECT_EQ(got.colorNames(), want.colorNames());
  const std::span<const vision::Label> g = got.cells();
  const std::span<const vision::Label> w = want.cells();
  ASSERT_EQ(g.size(), w.size());
  EXPECT_TRUE(std::equal(g.begin(), g.end(), w.begin()));
}

TEST(ColorMapPortability, WritesTheBytesEveryArchitectureWrote) {
  const std::vector<uint8_t> written = vision::serializeColorMap(patternedColorMap());
  for (const std::string& arch : kArchitectures) {
    const std::vector<uint8_t> golden = readBytes(goldenPath(arch, "colormap.bin"));
    ASSERT_FALSE(golden.empty()) << goldenPath(arch, "colormap.bin") << " is missing";
    EXPECT_EQ(firstDifference(written, golden), "") << "written here vs " << arch << "'s";
  }
}

TEST(ColorMapPortability, LoadsTheMapEveryArchitectureWrote) {
  for (const std::string& arch : kArchitectures) {
    auto loaded = vision::loadColorMap(goldenPath(arch, "colormap.bin"));
    ASSERT_TRUE(loaded) << loaded.error();
    SCOPED_TRACE(arch);
    expectSameMap(loaded.value(), patternedColorMap());
  }
}

// The header's fields at the offsets color_map_file.hpp gives, least
// significant byte first.
TEST(ColorMapPortability, MultiByteFieldsAreLittleEndian) {
  const std::vector<uint8_t> bytes = readBytes(goldenPath("amd64", "colormap.bin"));
  ASSERT_GE(bytes.size(), 64U);
  EXPECT_EQ(bytes[8], 0x01);  // version 1
  EXPECT_EQ(bytes[9], 0x00);
  // Four names of 5, 6, 6 and 11 bytes, each after its length byte.
  const size_t cell_count_at = 15 + (1 + 5) + (1 + 6) + (1 + 6) + (1 + 11);
  const std::vector<uint8_t> cell_count(bytes.begin() + cell_count_at,
                                        bytes.begin() + cell_count_at + 4);
  EXPECT_EQ(cell_count, (std::vector<uint8_t>{0x00, 0x10, 0x00, 0x00}));  // 4096
  EXPECT_EQ(bytes.size(), cell_count_at + 4 + 4096 + 4);
  const uint32_t crc = base::crc32(std::span<const uint8_t>(bytes).first(bytes.size() - 4));
  const std::vector<uint8_t> stored(bytes.end() - 4, bytes.end());
  EXPECT_EQ(stored, (std::vector<uint8_t>{static_cast<uint8_t>(crc), static_cast<uint8_t>(crc >> 8),
                                          static_cast<uint8_t>(crc >> 16),
                                          static_cast<uint8_t>(crc >> 24)}));
}

TEST(ColorMapPortability, ParsesAtAnyAlignment) {
  const std::vector<uint8_t> bytes = readBytes(goldenPath("amd64", "colormap.bin"));
  for (size_t offset = 0; offset < 8; ++offset) {
    const Misaligned copy(bytes, offset);
    auto parsed = vision::parseColorMap({copy.data(), copy.size()}, "<misaligned>");
    ASSERT_TRUE(parsed) << parsed.error();
    SCOPED_TRACE("offset " + std::to_string(offset));
    expectSameMap(parsed.value(), patternedColorMap());
  }
}

}  // namespace
}  // namespace autochroma::portability
