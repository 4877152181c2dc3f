#include "vision/color_map_file.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <stdlib.h>  // mkdtemp

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <system_error>
#include <variant>
#include <vector>

#include "base/crc32.hpp"

namespace autochroma::vision {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

const std::string kSource = "<memory>";

// Fixed offsets of the format, restated here rather than taken from the
// implementation so that a layout change there fails these tests.
constexpr size_t kVersionAt = 8;
constexpr size_t kSpaceAt = 10;
constexpr size_t kBitsAt = 11;
constexpr size_t kCountAt = 14;
constexpr size_t kNamesAt = 15;

std::vector<std::string> someNames() {
  return {"orange", "field_green", "goal-yellow", "w0"};
}

// Where the labels start for these names: after the names and the 4-byte cell count.
size_t labelsOffset(const std::vector<std::string>& names) {
  size_t offset = kNamesAt;
  for (const std::string& name : names)
    offset += 1 + name.size();
  return offset + 4;
}

std::string at(size_t offset) {
  return "at byte offset " + std::to_string(offset);
}

// Every colour and long unlabelled stretches, scattered by a multiplicative hash,
// so a round trip that drops, shifts or reorders cells cannot go unnoticed.
ColorMap patternMap(Quantizer quantizer, std::vector<std::string> names,
                    ColorSpace space = ColorSpace::kYCbCr) {
  ColorMap map(quantizer, std::move(names), space);
  const auto colors = static_cast<uint32_t>(map.colorCount());
  const std::span<Label> cells = map.mutableCells();
  for (size_t i = 0; i < cells.size(); ++i) {
    const uint32_t h = static_cast<uint32_t>(i) * 2654435761U;
    const bool unlabeled = colors == 0 || (h >> 29) < 3;
    cells[i] = unlabeled ? kUnlabeled : static_cast<Label>((h >> 8) % colors);
  }
  return map;
}

uint32_t getU32(std::span<const uint8_t> bytes, size_t offset) {
  return static_cast<uint32_t>(bytes[offset]) | (static_cast<uint32_t>(bytes[offset + 1]) << 8) |
         (static_cast<uint32_t>(bytes[offset + 2]) << 16) |
         (static_cast<uint32_t>(bytes[offset + 3]) << 24);
}

void putU32(std::vector<uint8_t>& bytes, size_t offset, uint32_t value) {
  for (size_t k = 0; k < 4; ++k)
    bytes[offset + k] = static_cast<uint8_t>(value >> (8 * k));
}

// Rewrites the trailing CRC after a test mutates bytes, so that the check under
// test fires rather than the CRC check.
void fixCrc(std::vector<uint8_t>& bytes) {
  ASSERT_GE(bytes.size(), 4U);
  const size_t crc_at = bytes.size() - 4;
  putU32(bytes, crc_at, base::crc32(std::span<const uint8_t>(bytes).first(crc_at)));
}

// A file described field by field, encoded by the test itself, so that it can
// hold values serializeColorMap never writes.
struct RawFile {
  std::string magic = "ACCOLMAP";
  uint16_t version = 1;
  uint8_t space = 0;
  std::array<uint8_t, 3> bits{1, 1, 1};
  std::optional<uint8_t> count;  // names.size() if unset
  std::vector<std::string> names;
  std::optional<uint32_t> cell_count;  // labels.size() if unset
  std::vector<uint8_t> labels = std::vector<uint8_t>(8, kUnlabeled);
};

std::vector<uint8_t> encode(const RawFile& f) {
  std::vector<uint8_t> out(f.magic.begin(), f.magic.end());
  out.push_back(static_cast<uint8_t>(f.version & 0xFF));
  out.push_back(static_cast<uint8_t>(f.version >> 8));
  out.push_back(f.space);
  out.insert(out.end(), f.bits.begin(), f.bits.end());
  out.push_back(f.count.value_or(static_cast<uint8_t>(f.names.size())));
  for (const std::string& name : f.names) {
    out.push_back(static_cast<uint8_t>(name.size()));
    out.insert(out.end(), name.begin(), name.end());
  }
  out.resize(out.size() + 4);
  putU32(out, out.size() - 4, f.cell_count.value_or(static_cast<uint32_t>(f.labels.size())));
  out.insert(out.end(), f.labels.begin(), f.labels.end());
  out.resize(out.size() + 4);
  fixCrc(out);
  return out;
}

// Parses `bytes` expecting a rejection, checks what every error must be (one
// line, starting with the source) and returns the message for further checks.
std::string parseError(std::span<const uint8_t> bytes, const std::string& source = kSource) {
  base::Expected<ColorMap> result = parseColorMap(bytes, source);
  if (result.ok()) {
    ADD_FAILURE() << "parsed " << bytes.size() << " bytes that should have been rejected";
    return "";
  }
  const std::string& message = result.error();
  EXPECT_THAT(message, StartsWith(source + ": "));
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
  return message;
}

ColorMap parseOk(std::span<const uint8_t> bytes) {
  base::Expected<ColorMap> result = parseColorMap(bytes, kSource);
  if (!result.ok()) throw std::runtime_error("unexpected parse failure: " + result.error());
  return std::move(result).value();
}

void expectSameMap(const ColorMap& expected, const ColorMap& actual) {
  EXPECT_EQ(expected.quantizer(), actual.quantizer());
  EXPECT_EQ(expected.space(), actual.space());
  EXPECT_EQ(expected.colorNames(), actual.colorNames());
  const std::span<const Label> a = expected.cells();
  const std::span<const Label> b = actual.cells();
  ASSERT_EQ(a.size(), b.size());
  // Not EXPECT_EQ on the vectors: a 2 MiB diff is no help; the first bad cell is.
  const auto [ia, ib] = std::mismatch(a.begin(), a.end(), b.begin());
  EXPECT_TRUE(ia == a.end()) << "first different cell " << (ia - a.begin()) << ": expected "
                             << int{*ia} << ", got " << int{*ib};
}

void expectNoModels(const ColorMap& map) {
  ASSERT_EQ(map.models().size(), map.colorNames().size());
  for (const ColorModel& m : map.models()) {
    EXPECT_TRUE(std::holds_alternative<std::monostate>(m));
  }
}

std::vector<uint8_t> readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& path, std::span<const uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()),
            static_cast<std::streamsize>(bytes.size()));
}

// A fresh directory per test, removed with everything in it afterwards.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::path(::testing::TempDir()) / "color_map_file_XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path_ = pattern;
  }
  ~ScratchDir() {
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const fs::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  // The directory's entries, sorted, to see what a save left behind.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(path_)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  fs::path path_;
};

// ---------------------------------------------------------------------------
// Encoding and round trips

TEST(ColorMapFile, GoldenBytesOfATinyMap) {
  ColorMap map(Quantizer{{1, 2, 1}}, {"red", "b_1"}, ColorSpace::kRgb);
  const std::vector<Label> cells = {0, 1, 0xFF, 0, 1, 1, 0xFF, 0, 0xFF, 0xFF, 1, 0, 0, 1, 0xFF, 1};
  std::copy(cells.begin(), cells.end(), map.mutableCells().begin());

  // Written out by hand; the CRC is zlib.crc32 of the 43 bytes before it.
  const std::vector<uint8_t> expected = {
      'A',  'C',  'C',  'O',  'L',  'M', 'A',  'P',  // magic
      0x01, 0x00,                                    // version 1
      0x01,                                          // ColorSpace::kRgb
      0x01, 0x02, 0x01,                              // bits
      0x02,                                          // two colours
      0x03, 'r',  'e',  'd',                         //
      0x03, 'b',  '_',  '1',                         //
      0x10, 0x00, 0x00, 0x00,                        // 16 cells
      0,    1,    0xFF, 0,    1,    1,   0xFF, 0,    0xFF, 0xFF,
      1,    0,    0,    1,    0xFF, 1,   0x8A, 0x98, 0x7C, 0x5A,  // CRC 0x5A7C988A, little-endian
  };
  EXPECT_EQ(serializeColorMap(map), expected);
  expectSameMap(map, parseOk(expected));
}

TEST(ColorMapFile, MultiByteFieldsAreLittleEndian) {
  const ColorMap map = patternMap(Quantizer{{5, 6, 7}}, someNames(), ColorSpace::kNormalizedRgb);
  const std::vector<uint8_t> bytes = serializeColorMap(map);
  const size_t labels_at = labelsOffset(someNames());
  ASSERT_EQ(bytes.size(), labels_at + (1U << 18) + 4);
  EXPECT_EQ(bytes[kVersionAt], 0x01);
  EXPECT_EQ(bytes[kVersionAt + 1], 0x00);
  EXPECT_EQ(bytes[kSpaceAt], 2);
  EXPECT_EQ(bytes[kBitsAt], 5);
  EXPECT_EQ(bytes[kBitsAt + 1], 6);
  EXPECT_EQ(bytes[kBitsAt + 2], 7);
  EXPECT_EQ(bytes[kCountAt], 4);
  // 2^18 cells = 0x00040000.
  const std::vector<uint8_t> count(bytes.begin() + static_cast<ptrdiff_t>(labels_at) - 4,
                                   bytes.begin() + static_cast<ptrdiff_t>(labels_at));
  EXPECT_EQ(count, (std::vector<uint8_t>{0x00, 0x00, 0x04, 0x00}));
  EXPECT_TRUE(std::equal(map.cells().begin(), map.cells().end(),
                         bytes.begin() + static_cast<ptrdiff_t>(labels_at)));
  const size_t crc_at = bytes.size() - 4;
  EXPECT_EQ(getU32(bytes, crc_at), base::crc32(std::span<const uint8_t>(bytes).first(crc_at)));
}

TEST(ColorMapFile, RoundTripInMemory) {
  std::vector<std::string> many;
  for (int i = 0; i < kMaxColors - 1; ++i) {
    // Appended rather than "c" + to_string(i), which trips GCC 12's -Wrestrict
    // false positive (PR 105329) at -O3.
    many.emplace_back("c");
    many.back() += std::to_string(i);
  }
  many.push_back(std::string(63, 'z'));  // the longest name allowed

  struct Case {
    Quantizer quantizer;
    std::vector<std::string> names;
    ColorSpace space;
  };
  const std::vector<Case> cases = {
      {Quantizer{{5, 6, 7}}, someNames(), ColorSpace::kYCbCr},
      {Quantizer{{7, 7, 7}}, someNames(), ColorSpace::kYCbCr},  // the default 128^3
      {Quantizer{{1, 1, 1}}, {}, ColorSpace::kRgb},
      {Quantizer{{8, 1, 3}}, many, ColorSpace::kNormalizedRgb},
      {Quantizer{{2, 2, 3}},
       {"a", "0", "_", "-", "abcdefghijklmnopqrstuvwxyz0123456789_-"},
       ColorSpace::kYCbCr},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(testing::Message()
                 << "bits " << int{c.quantizer.bits[0]} << "," << int{c.quantizer.bits[1]} << ","
                 << int{c.quantizer.bits[2]} << ", " << c.names.size() << " colours");
    const ColorMap map = patternMap(c.quantizer, c.names, c.space);
    const std::vector<uint8_t> bytes = serializeColorMap(map);
    EXPECT_EQ(bytes.size(), labelsOffset(c.names) + c.quantizer.cellCount() + 4);
    const ColorMap back = parseOk(bytes);
    expectSameMap(map, back);
    expectNoModels(back);
    EXPECT_TRUE(serializeColorMap(back) == bytes);
  }
}

TEST(ColorMapFile, PatternMapHasLabelledAndUnlabelledCells) {
  // Guards the round-trip tests against a pattern that degenerates.
  const ColorMap map = patternMap(Quantizer{{5, 6, 7}}, someNames());
  const size_t total = map.cells().size();
  EXPECT_GT(map.cellCount(kUnlabeled), total / 4);
  for (Label l = 0; l < 4; ++l)
    EXPECT_GT(map.cellCount(l), total / 10) << int{l};
}

TEST(ColorMapFile, RoundTripOnDisk) {
  ScratchDir dir;
  for (const Quantizer q : {Quantizer{{7, 7, 7}}, Quantizer{{5, 6, 7}}}) {
    const std::string path = dir.file("map.acm");
    const ColorMap map = patternMap(q, someNames());
    const base::Status saved = saveColorMap(map, path);
    ASSERT_TRUE(saved.ok()) << saved.error();
    EXPECT_EQ(readBytes(path), serializeColorMap(map));
    base::Expected<ColorMap> loaded = loadColorMap(path);
    ASSERT_TRUE(loaded.ok()) << loaded.error();
    expectSameMap(map, loaded.value());
    expectNoModels(loaded.value());
    EXPECT_EQ(dir.entries(), std::vector<std::string>{"map.acm"});
  }
}

TEST(ColorMapFile, RemoveOnALoadedMapUnlabelsTheColour) {
  // A loaded map has no models to rebuild from, so remove() can only unlabel.
  const ColorMap map = patternMap(Quantizer{{5, 6, 7}}, someNames());
  ColorMap loaded = parseOk(serializeColorMap(map));
  loaded.remove(1);
  EXPECT_EQ(loaded.cellCount(1), 0U);
  EXPECT_EQ(loaded.cellCount(kUnlabeled), map.cellCount(kUnlabeled) + map.cellCount(1));
  EXPECT_EQ(loaded.cellCount(0), map.cellCount(0));
}

// ---------------------------------------------------------------------------
// Corruption

TEST(ColorMapFile, RejectsEveryTruncation) {
  const std::vector<uint8_t> bytes =
      serializeColorMap(patternMap(Quantizer{{5, 6, 7}}, someNames()));
  const size_t header = labelsOffset(someNames());
  std::vector<size_t> lengths;
  for (size_t n = 0; n <= header + 16; ++n)
    lengths.push_back(n);
  for (size_t n = header + 17; n < bytes.size(); n += 4099)
    lengths.push_back(n);
  for (size_t n = bytes.size() - 8; n < bytes.size(); ++n)
    lengths.push_back(n);
  for (size_t n : lengths) {
    SCOPED_TRACE(testing::Message() << "length " << n);
    const std::string message = parseError(std::span<const uint8_t>(bytes).first(n));
    EXPECT_THAT(message, HasSubstr("truncated"));
    EXPECT_THAT(message, HasSubstr(at(n)));  // where the data ran out
  }
}

TEST(ColorMapFile, ReportsWhichNameIsTruncated) {
  RawFile raw;
  raw.names = {"red", std::string(40, 'g')};
  std::vector<uint8_t> bytes = encode(raw);
  bytes.resize(kNamesAt + 4 + 1 + 20);  // mid-way through the second name
  const std::string message = parseError(bytes);
  EXPECT_THAT(message,
              HasSubstr("truncated: expected 40 bytes of name of colour 1 " + at(kNamesAt + 5)));
  EXPECT_THAT(message, HasSubstr("but the file ends " + at(kNamesAt + 25)));
}

TEST(ColorMapFile, RejectsAFlippedByteAnywhereInTheHeaderOrCrc) {
  const std::vector<uint8_t> good =
      serializeColorMap(patternMap(Quantizer{{5, 6, 7}}, someNames()));
  std::vector<size_t> offsets;
  for (size_t i = 0; i < labelsOffset(someNames()); ++i)
    offsets.push_back(i);
  for (size_t i = good.size() - 4; i < good.size(); ++i)
    offsets.push_back(i);
  for (size_t offset : offsets) {
    for (const uint8_t mask : {0xFF, 0x01, 0x80}) {
      SCOPED_TRACE(testing::Message() << "offset " << offset << " mask " << int{mask});
      std::vector<uint8_t> bytes = good;
      bytes[offset] ^= mask;
      const std::string message = parseError(bytes);
      EXPECT_THAT(message, HasSubstr("offset"));
      if (offset < 8) {
        EXPECT_THAT(message, HasSubstr("magic"));
      }
      if (offset == kVersionAt || offset == kVersionAt + 1) {
        EXPECT_THAT(message, HasSubstr("version"));
      }
      if (offset >= good.size() - 4) {
        EXPECT_THAT(message, HasSubstr("CRC mismatch"));
      }
    }
  }
}

TEST(ColorMapFile, RejectsAFlippedLabelByCrc) {
  const std::vector<uint8_t> good =
      serializeColorMap(patternMap(Quantizer{{7, 7, 7}}, someNames()));
  const size_t first = labelsOffset(someNames());
  const size_t last = good.size() - 5;
  std::vector<size_t> offsets = {first, first + 1, last - 1, last};
  for (size_t i = first + 7; i < last; i += 40009)
    offsets.push_back(i);
  for (size_t offset : offsets) {
    for (const uint8_t mask : {0xFF, 0x01}) {
      SCOPED_TRACE(testing::Message() << "offset " << offset << " mask " << int{mask});
      std::vector<uint8_t> bytes = good;
      bytes[offset] ^= mask;
      // Even when the flip makes the label invalid, the CRC is what reports it.
      EXPECT_THAT(parseError(bytes), HasSubstr("CRC mismatch"));
    }
  }
}

TEST(ColorMapFile, CrcMismatchReportsStoredAndComputedValues) {
  std::vector<uint8_t> bytes = serializeColorMap(patternMap(Quantizer{{2, 2, 3}}, someNames()));
  const size_t crc_at = bytes.size() - 4;
  bytes[crc_at - 3] ^= 0x10;
  char expected[96];
  std::snprintf(expected, sizeof(expected), "CRC mismatch: stored 0x%08X, computed 0x%08X",
                getU32(bytes, crc_at), base::crc32(std::span<const uint8_t>(bytes).first(crc_at)));
  const std::string message = parseError(bytes);
  EXPECT_THAT(message, HasSubstr(expected));
  EXPECT_THAT(message, HasSubstr(at(crc_at)));
}

TEST(ColorMapFile, RejectsWrongMagic) {
  for (const std::string magic : {"ACCOLMAQ", "accolmap", "PNG\r\n\x1a\n\x01"}) {
    RawFile raw;
    raw.magic = magic;
    EXPECT_THAT(parseError(encode(raw)), HasSubstr("bad magic " + at(0)));
  }
  EXPECT_THAT(parseError(std::vector<uint8_t>(64, 0)), HasSubstr("magic"));
  // Control characters in the found bytes are escaped, keeping the message one line.
  RawFile raw;
  raw.magic = "AC\nOLMAP";
  EXPECT_THAT(parseError(encode(raw)), HasSubstr("found \"AC\\x0AOLMAP\""));
}

TEST(ColorMapFile, RejectsUnsupportedVersionEvenWithValidCrc) {
  std::vector<uint8_t> good = serializeColorMap(patternMap(Quantizer{{2, 2, 3}}, someNames()));
  struct Case {
    uint8_t low, high;
    std::string version;
  };
  for (const Case& c :
       {Case{2, 0, "2"}, Case{0, 0, "0"}, Case{0, 1, "256"}, Case{0xFF, 0xFF, "65535"}}) {
    std::vector<uint8_t> bytes = good;
    bytes[kVersionAt] = c.low;
    bytes[kVersionAt + 1] = c.high;
    fixCrc(bytes);
    const std::string message = parseError(bytes);
    EXPECT_THAT(message, HasSubstr("unsupported version " + c.version + " (expected 1)"));
    EXPECT_THAT(message, HasSubstr(at(kVersionAt)));
  }
}

TEST(ColorMapFile, RejectsUnknownColourSpace) {
  for (const uint8_t space : {3, 0x7F, 0xFF}) {
    RawFile raw;
    raw.space = space;
    const std::string message = parseError(encode(raw));
    EXPECT_THAT(message, HasSubstr("unknown colour space " + std::to_string(space)));
    EXPECT_THAT(message, HasSubstr(at(kSpaceAt)));
  }
  for (const uint8_t space : {0, 1, 2}) {
    RawFile raw;
    raw.space = space;
    EXPECT_EQ(parseOk(encode(raw)).space(), static_cast<ColorSpace>(space));
  }
}

TEST(ColorMapFile, RejectsBitsOutsideOneToEight) {
  for (size_t channel = 0; channel < 3; ++channel) {
    for (const uint8_t b : {0, 9, 0xFF}) {
      RawFile raw;
      raw.bits[channel] = b;
      const std::string message = parseError(encode(raw));
      EXPECT_THAT(message, HasSubstr("bits of channel " + std::to_string(channel) + " is " +
                                     std::to_string(b) + " " + at(kBitsAt + channel)));
    }
  }
}

TEST(ColorMapFile, RejectsColourCountAbove254) {
  RawFile raw;
  raw.count = 255;
  EXPECT_THAT(parseError(encode(raw)), HasSubstr("colour count 255 " + at(kCountAt)));
}

TEST(ColorMapFile, RejectsWrongDimensionsEvenWithValidCrc) {
  // A self-consistent file (count and label bytes agree) whose count the bits deny.
  for (const uint32_t cells : {0U, 1U, 64U, 127U, 129U}) {
    RawFile raw;
    raw.bits = {2, 2, 3};
    raw.names = {"long_enough"};  // keeps even a file of no cells above the minimum size
    raw.labels.assign(cells, kUnlabeled);
    const std::string message = parseError(encode(raw));
    EXPECT_THAT(message, HasSubstr("wrong dimensions: cell count " + std::to_string(cells) + " " +
                                   at(kNamesAt + 12)));
    EXPECT_THAT(message, HasSubstr("bits 2,2,3 need 128"));
  }
  // A huge declared count must be rejected before anything is allocated for it.
  RawFile huge;
  huge.cell_count = 0xFFFFFFFF;
  EXPECT_THAT(parseError(encode(huge)), HasSubstr("wrong dimensions: cell count 4294967295"));

  // Bits changed under a real map, CRC fixed up.
  std::vector<uint8_t> bytes = serializeColorMap(patternMap(Quantizer{{5, 6, 7}}, someNames()));
  bytes[kBitsAt + 2] = 6;
  fixCrc(bytes);
  const std::string message = parseError(bytes);
  EXPECT_THAT(message, HasSubstr("wrong dimensions"));
  EXPECT_THAT(message, HasSubstr(at(labelsOffset(someNames()) - 4)));
}

TEST(ColorMapFile, RejectsInvalidNamesEvenWithValidCrc) {
  struct Case {
    std::vector<std::string> names;
    std::string expected;
  };
  const std::vector<Case> cases = {
      {{""}, "name of colour 0 has length 0 " + at(kNamesAt)},
      {{"ok", std::string(64, 'a')}, "name of colour 1 has length 64 " + at(kNamesAt + 3)},
      {{std::string(255, 'a')}, "name of colour 0 has length 255 " + at(kNamesAt)},
      {{"Red"}, "name of colour 0 has invalid character 0x52 " + at(kNamesAt + 1)},
      {{"a b"}, "invalid character 0x20 " + at(kNamesAt + 2)},
      {{"ok", "a.b"}, "name of colour 1 has invalid character 0x2E " + at(kNamesAt + 5)},
      {{"x/y"}, "invalid character 0x2F " + at(kNamesAt + 2)},
      {{"caf\xC3\xA9"}, "invalid character 0xC3 " + at(kNamesAt + 4)},
      {{std::string("n\0l", 3)}, "invalid character 0x00 " + at(kNamesAt + 2)},
      {{"tab\n"}, "invalid character 0x0A " + at(kNamesAt + 4)},
  };
  for (const Case& c : cases) {
    RawFile raw;
    raw.names = c.names;
    EXPECT_THAT(parseError(encode(raw)), HasSubstr(c.expected));
  }
  RawFile longest;
  longest.names = {std::string(63, 'q')};
  EXPECT_EQ(parseOk(encode(longest)).colorNames(), longest.names);
}

TEST(ColorMapFile, RejectsLabelsThatAreNotColoursEvenWithValidCrc) {
  RawFile raw;
  raw.names = {"red", "green", "blue"};
  raw.bits = {2, 2, 3};
  raw.labels.assign(128, 0);
  raw.labels[5] = 3;  // the first bad one, reported
  raw.labels[9] = 0xFE;
  const std::string message = parseError(encode(raw));
  EXPECT_THAT(message, HasSubstr("label 3 " + at(labelsOffset(raw.names) + 5) + " (cell 5)"));
  EXPECT_THAT(message, HasSubstr("3 colours"));

  RawFile none;  // no colours: only 0xFF is allowed
  none.labels[7] = 0;
  EXPECT_THAT(parseError(encode(none)), HasSubstr("label 0 " + at(labelsOffset({}) + 7)));
  none.labels[7] = kUnlabeled;
  EXPECT_EQ(parseOk(encode(none)).cellCount(kUnlabeled), 8U);
}

TEST(ColorMapFile, RejectsTrailingBytes) {
  const std::vector<uint8_t> good =
      serializeColorMap(patternMap(Quantizer{{2, 2, 3}}, someNames()));
  for (const size_t extra : {1, 4, 100}) {
    std::vector<uint8_t> bytes = good;
    bytes.resize(bytes.size() + extra, 0);
    // Even a CRC over everything, as a wrong writer might compute it, does not help.
    fixCrc(bytes);
    const std::string message = parseError(bytes);
    EXPECT_THAT(message,
                HasSubstr(std::to_string(extra) +
                          (extra == 1 ? " trailing byte " : " trailing bytes ") + at(good.size())));
  }
}

TEST(ColorMapFile, ChecksInTheDocumentedOrder) {
  // Each file below fails two checks; the earlier one in the header comment wins.
  RawFile raw;
  raw.magic = "XXXXXXXX";
  raw.version = 2;
  EXPECT_THAT(parseError(encode(raw)), HasSubstr("magic"));

  raw = RawFile{};
  raw.version = 2;
  raw.space = 9;
  EXPECT_THAT(parseError(encode(raw)), HasSubstr("version"));

  raw = RawFile{};
  raw.names = {"BAD"};
  raw.cell_count = 7;
  EXPECT_THAT(parseError(encode(raw)), HasSubstr("invalid character"));

  raw = RawFile{};
  raw.cell_count = 7;  // 8 label bytes follow, so the size is off too
  EXPECT_THAT(parseError(encode(raw)), HasSubstr("wrong dimensions"));

  std::vector<uint8_t> bytes = encode(RawFile{});
  bytes.push_back(0);  // trailing byte and, unfixed, a CRC that no longer matches
  EXPECT_THAT(parseError(bytes), HasSubstr("trailing"));

  raw = RawFile{};
  raw.labels[0] = 7;
  bytes = encode(raw);
  bytes[bytes.size() - 1] ^= 1;  // bad label and bad CRC
  EXPECT_THAT(parseError(bytes), HasSubstr("CRC mismatch"));
}

TEST(ColorMapFile, ErrorsStartWithTheSource) {
  const std::vector<uint8_t> junk(40, 'x');
  EXPECT_THAT(parseError(junk, "/maps/field.acm"), StartsWith("/maps/field.acm: bad magic"));
  EXPECT_THAT(parseError({}, "/maps/field.acm"), StartsWith("/maps/field.acm: truncated"));
}

// ---------------------------------------------------------------------------
// Maps the format cannot hold

TEST(ColorMapFile, RefusesToWriteWhatItCouldNotRead) {
  ScratchDir dir;
  const std::string path = dir.file("map.acm");

  const ColorMap bad_name(Quantizer{{1, 1, 1}}, {"red", "Dark Blue"});
  EXPECT_THROW(static_cast<void>(serializeColorMap(bad_name)), std::invalid_argument);
  base::Status saved = saveColorMap(bad_name, path);
  ASSERT_FALSE(saved.ok());
  EXPECT_THAT(saved.error(), StartsWith(path + ": "));
  EXPECT_THAT(saved.error(), HasSubstr("name of colour 1 \"Dark Blue\" has invalid character"));

  ColorMap bad_label(Quantizer{{1, 1, 1}}, {"red"});
  bad_label.mutableCells()[3] = 1;
  EXPECT_THROW(static_cast<void>(serializeColorMap(bad_label)), std::invalid_argument);
  saved = saveColorMap(bad_label, path);
  ASSERT_FALSE(saved.ok());
  EXPECT_THAT(saved.error(), HasSubstr("cell 3 has label 1"));

  const ColorMap too_long(Quantizer{{1, 1, 1}}, {std::string(64, 'a')});
  EXPECT_THROW(static_cast<void>(serializeColorMap(too_long)), std::invalid_argument);
  const ColorMap empty_name(Quantizer{{1, 1, 1}}, {""});
  EXPECT_THROW(static_cast<void>(serializeColorMap(empty_name)), std::invalid_argument);

  EXPECT_TRUE(dir.entries().empty());
}

// ---------------------------------------------------------------------------
// Files

TEST(ColorMapFile, SaveReplacesAnExistingFileAtomically) {
  ScratchDir dir;
  const std::string path = dir.file("map.acm");
  const ColorMap first = patternMap(Quantizer{{5, 6, 7}}, someNames());
  const ColorMap second = patternMap(Quantizer{{7, 7, 7}}, {"ball", "line"}, ColorSpace::kRgb);
  ASSERT_TRUE(saveColorMap(first, path).ok());
  const base::Status saved = saveColorMap(second, path);
  ASSERT_TRUE(saved.ok()) << saved.error();

  EXPECT_EQ(readBytes(path), serializeColorMap(second));
  base::Expected<ColorMap> loaded = loadColorMap(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  expectSameMap(second, loaded.value());
  // No temporary files left over, only the target.
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"map.acm"});
  for (const std::string& name : dir.entries())
    EXPECT_THAT(name, Not(HasSubstr(".tmp.")));

  // Also over a file that is not a colour map at all.
  writeBytes(path, std::vector<uint8_t>(10, 'j'));
  ASSERT_TRUE(saveColorMap(first, path).ok());
  EXPECT_EQ(readBytes(path), serializeColorMap(first));
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"map.acm"});
}

TEST(ColorMapFile, SaveIntoAMissingDirectoryFailsAndLeavesNothing) {
  ScratchDir dir;
  const std::string path = dir.file("missing/map.acm");
  const base::Status saved = saveColorMap(patternMap(Quantizer{{2, 2, 3}}, someNames()), path);
  ASSERT_FALSE(saved.ok());
  EXPECT_THAT(saved.error(), HasSubstr(path));
  EXPECT_EQ(saved.error().find('\n'), std::string::npos);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(ColorMapFile, FailedLoadChangesNothing) {
  ScratchDir dir;
  const std::string good_path = dir.file("good.acm");
  const std::string bad_path = dir.file("bad.acm");
  const ColorMap map = patternMap(Quantizer{{5, 6, 7}}, someNames());
  ASSERT_TRUE(saveColorMap(map, good_path).ok());
  std::vector<uint8_t> bad = serializeColorMap(map);
  bad[bad.size() / 2] ^= 0x40;
  writeBytes(bad_path, bad);
  const std::vector<uint8_t> good_before = readBytes(good_path);
  const std::vector<std::string> entries_before = dir.entries();

  // The caller's map is only replaced on success.
  ColorMap current = parseOk(good_before);
  base::Expected<ColorMap> loaded = loadColorMap(bad_path);
  ASSERT_FALSE(loaded.ok());
  EXPECT_THAT(loaded.error(), StartsWith(bad_path + ": CRC mismatch"));
  if (loaded.ok()) current = std::move(loaded).value();
  expectSameMap(map, current);

  EXPECT_EQ(readBytes(bad_path), bad);
  EXPECT_EQ(readBytes(good_path), good_before);
  EXPECT_EQ(dir.entries(), entries_before);

  // A missing file is an error naming it, and is not created.
  const std::string missing = dir.file("none.acm");
  base::Expected<ColorMap> none = loadColorMap(missing);
  ASSERT_FALSE(none.ok());
  EXPECT_THAT(none.error(), HasSubstr(missing));
  EXPECT_EQ(dir.entries(), entries_before);

  // So is a directory where a file should be.
  EXPECT_FALSE(loadColorMap(dir.path().string()).ok());
}

}  // namespace
}  // namespace autochroma::vision
