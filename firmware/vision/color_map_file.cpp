#include "vision/color_map_file.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "base/atomic_file.hpp"
#include "base/crc32.hpp"

namespace autochroma::vision {
namespace {

constexpr std::array<uint8_t, 8> kMagic = {'A', 'C', 'C', 'O', 'L', 'M', 'A', 'P'};
constexpr size_t kVersionOffset = 8;
constexpr size_t kSpaceOffset = 10;
constexpr size_t kBitsOffset = 11;
constexpr size_t kCountOffset = 14;
constexpr size_t kNamesOffset = 15;
constexpr size_t kCrcSize = 4;
constexpr size_t kMaxNameLength = 63;
// No names and the smallest map (1 bit a channel, 8 cells): anything shorter
// cannot be a colour map, and checking this first lets the fixed-offset header
// fields below be read without further bounds checks.
constexpr size_t kMinFileSize = kNamesOffset + 4 + 8 + kCrcSize;

bool validNameChar(uint8_t c) {
  return (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
}

bool knownSpace(uint8_t space) {
  switch (static_cast<ColorSpace>(space)) {
    case ColorSpace::kYCbCr:
    case ColorSpace::kRgb:
    case ColorSpace::kNormalizedRgb:
      return true;
  }
  return false;
}

std::string hex(uint32_t value, int digits) {
  char buffer[16];
  std::snprintf(buffer, sizeof(buffer), "0x%0*X", digits, value);
  return buffer;
}

// Shows found bytes in an error without breaking the one-line message.
std::string printable(std::span<const uint8_t> bytes) {
  std::string out;
  for (uint8_t b : bytes) {
    if (b >= 0x20 && b < 0x7F && b != '\\' && b != '"') {
      out += static_cast<char>(b);
    } else {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\x%02X", b);
      out += buffer;
    }
  }
  return out;
}

uint16_t getU16(std::span<const uint8_t> bytes, size_t at) {
  return static_cast<uint16_t>(bytes[at] | (bytes[at + 1] << 8));
}

uint32_t getU32(std::span<const uint8_t> bytes, size_t at) {
  return static_cast<uint32_t>(bytes[at]) | (static_cast<uint32_t>(bytes[at + 1]) << 8) |
         (static_cast<uint32_t>(bytes[at + 2]) << 16) |
         (static_cast<uint32_t>(bytes[at + 3]) << 24);
}

// Fills a buffer sized in advance, one byte at a time in file order. (Growing a
// vector with insert() instead trips a GCC 12 -Wstringop-overflow false positive.)
class Writer {
 public:
  explicit Writer(size_t size) : out_(size) {}

  void u8(uint8_t value) { out_[at_++] = value; }
  void u16(uint16_t value) {
    u8(static_cast<uint8_t>(value & 0xFFU));
    u8(static_cast<uint8_t>(value >> 8));
  }
  void u32(uint32_t value) {
    for (int shift = 0; shift < 32; shift += 8)
      u8(static_cast<uint8_t>((value >> shift) & 0xFFU));
  }
  template <typename Bytes>
  void bytes(const Bytes& bytes) {
    for (const auto b : bytes)
      u8(static_cast<uint8_t>(b));
  }
  size_t size() const { return at_; }
  const std::vector<uint8_t>& data() const { return out_; }
  std::vector<uint8_t> take() && {
    assert(at_ == out_.size());
    return std::move(out_);
  }

 private:
  std::vector<uint8_t> out_;
  size_t at_ = 0;
};

// Why `name` cannot be stored, or nothing if it can. Shared by the writer and
// the reader so that everything the writer emits is readable.
std::optional<std::string> nameProblem(std::string_view name) {
  if (name.empty() || name.size() > kMaxNameLength) {
    return "has length " + std::to_string(name.size()) + " (expected 1.." +
           std::to_string(kMaxNameLength) + ")";
  }
  for (size_t i = 0; i < name.size(); ++i) {
    const auto c = static_cast<uint8_t>(name[i]);
    if (!validNameChar(c)) {
      return "has invalid character " + hex(c, 2) + " at index " + std::to_string(i) +
             " (allowed: a-z 0-9 _ -)";
    }
  }
  return std::nullopt;
}

// The reasons serializeColorMap would write a file parseColorMap rejects.
std::optional<std::string> unsavable(const ColorMap& map) {
  const auto& names = map.colorNames();
  for (size_t i = 0; i < names.size(); ++i) {
    if (auto problem = nameProblem(names[i])) {
      return "name of colour " + std::to_string(i) + " \"" +
             printable({reinterpret_cast<const uint8_t*>(names[i].data()), names[i].size()}) +
             "\" " + *problem;
    }
  }
  const std::span<const Label> cells = map.cells();
  const auto count = static_cast<unsigned>(map.colorCount());
  const auto bad = std::find_if(cells.begin(), cells.end(),
                                [count](Label l) { return l >= count && l != kUnlabeled; });
  if (bad != cells.end()) {
    return "cell " + std::to_string(bad - cells.begin()) + " has label " + std::to_string(*bad) +
           ", which is not one of the " + std::to_string(count) + " colours";
  }
  return std::nullopt;
}

}  // namespace

std::vector<uint8_t> serializeColorMap(const ColorMap& map) {
  if (auto problem = unsavable(map)) {
    throw std::invalid_argument("serializeColorMap: " + *problem);
  }
  const std::span<const Label> cells = map.cells();
  size_t names_size = 0;
  for (const std::string& name : map.colorNames())
    names_size += 1 + name.size();
  Writer out(kNamesOffset + names_size + 4 + cells.size() + kCrcSize);

  out.bytes(kMagic);
  out.u16(kColorMapFileVersion);
  out.u8(static_cast<uint8_t>(map.space()));
  out.bytes(map.quantizer().bits);
  out.u8(static_cast<uint8_t>(map.colorCount()));
  for (const std::string& name : map.colorNames()) {
    out.u8(static_cast<uint8_t>(name.size()));
    out.bytes(name);
  }
  out.u32(static_cast<uint32_t>(cells.size()));
  out.bytes(cells);
  out.u32(base::crc32(std::span<const uint8_t>(out.data()).first(out.size())));
  return std::move(out).take();
}

base::Expected<ColorMap> parseColorMap(std::span<const uint8_t> bytes, const std::string& source) {
  const size_t size = bytes.size();
  auto fail = [&source](const std::string& what) { return base::Error{source + ": " + what}; };
  auto at = [](size_t offset) { return " at byte offset " + std::to_string(offset); };
  auto truncated = [&](const std::string& what, size_t offset, size_t needed) {
    return fail("truncated: expected " + std::to_string(needed) +
                (needed == 1 ? " byte of " : " bytes of ") + what + at(offset) +
                ", but the file ends at byte offset " + std::to_string(size));
  };

  if (size < kMinFileSize) {
    return fail("truncated: file ends at byte offset " + std::to_string(size) +
                ", a colour map file is at least " + std::to_string(kMinFileSize) + " bytes");
  }
  if (!std::equal(kMagic.begin(), kMagic.end(), bytes.begin())) {
    return fail("bad magic at byte offset 0: expected \"ACCOLMAP\", found \"" +
                printable(bytes.first(kMagic.size())) + "\"");
  }
  const uint16_t version = getU16(bytes, kVersionOffset);
  if (version != kColorMapFileVersion) {
    return fail("unsupported version " + std::to_string(version) + " (expected " +
                std::to_string(kColorMapFileVersion) + ")" + at(kVersionOffset));
  }
  const uint8_t space = bytes[kSpaceOffset];
  if (!knownSpace(space)) {
    return fail("unknown colour space " + std::to_string(space) + at(kSpaceOffset) +
                " (expected 0 ycbcr, 1 rgb or 2 nrgb)");
  }
  Quantizer quantizer;
  for (size_t channel = 0; channel < 3; ++channel) {
    const uint8_t b = bytes[kBitsOffset + channel];
    if (b < 1 || b > 8) {
      return fail("bits of channel " + std::to_string(channel) + " is " + std::to_string(b) +
                  at(kBitsOffset + channel) + " (expected 1..8)");
    }
    quantizer.bits[channel] = b;
  }
  const uint8_t count = bytes[kCountOffset];
  if (count > kMaxColors) {
    return fail("colour count " + std::to_string(count) + at(kCountOffset) + " (expected 0.." +
                std::to_string(kMaxColors) + ")");
  }

  size_t offset = kNamesOffset;
  std::vector<std::string> names;
  names.reserve(count);
  for (size_t i = 0; i < count; ++i) {
    const std::string which = "name of colour " + std::to_string(i);
    if (offset >= size) return truncated(which + " length", offset, 1);
    const size_t length = bytes[offset];
    if (length < 1 || length > kMaxNameLength) {
      return fail(which + " has length " + std::to_string(length) + at(offset) + " (expected 1.." +
                  std::to_string(kMaxNameLength) + ")");
    }
    ++offset;
    if (size - offset < length) return truncated(which, offset, length);
    for (size_t k = 0; k < length; ++k) {
      const uint8_t c = bytes[offset + k];
      if (!validNameChar(c)) {
        return fail(which + " has invalid character " + hex(c, 2) + at(offset + k) +
                    " (allowed: a-z 0-9 _ -)");
      }
    }
    names.emplace_back(reinterpret_cast<const char*>(bytes.data() + offset), length);
    if (std::find(names.begin(), names.end() - 1, names.back()) != names.end() - 1) {
      return fail(which + " '" + names.back() + "'" + at(offset) + " repeats an earlier colour");
    }
    offset += length;
  }

  if (size - offset < 4) return truncated("cell count", offset, 4);
  const uint32_t cell_count = getU32(bytes, offset);
  if (cell_count != quantizer.cellCount()) {
    return fail("wrong dimensions: cell count " + std::to_string(cell_count) + at(offset) +
                ", but bits " + std::to_string(quantizer.bits[0]) + "," +
                std::to_string(quantizer.bits[1]) + "," + std::to_string(quantizer.bits[2]) +
                " need " + std::to_string(quantizer.cellCount()));
  }
  offset += 4;
  const size_t labels_offset = offset;
  // Sizes are exact from here on: the labels and the CRC end the file.
  const size_t crc_offset = labels_offset + cell_count;
  const size_t end = crc_offset + kCrcSize;
  if (size < end) {
    return truncated(std::to_string(cell_count) + " labels and CRC", labels_offset,
                     end - labels_offset);
  }
  if (size > end) {
    const size_t extra = size - end;
    return fail(std::to_string(extra) + (extra == 1 ? " trailing byte" : " trailing bytes") +
                at(end) + ", after the CRC");
  }

  // The CRC comes before the labels so that a corrupted file is reported as
  // corrupt, rather than as whichever damaged label happens to come first; a
  // bad label under a good CRC means the writer was wrong, not the storage.
  const uint32_t stored = getU32(bytes, crc_offset);
  const uint32_t computed = base::crc32(bytes.first(crc_offset));
  if (stored != computed) {
    return fail("CRC mismatch: stored " + hex(stored, 8) + ", computed " + hex(computed, 8) +
                " (CRC" + at(crc_offset) + ")");
  }

  const std::span<const uint8_t> labels = bytes.subspan(labels_offset, cell_count);
  const auto bad = std::find_if(labels.begin(), labels.end(),
                                [count](uint8_t l) { return l >= count && l != kUnlabeled; });
  if (bad != labels.end()) {
    const auto cell = static_cast<size_t>(bad - labels.begin());
    return fail("label " + std::to_string(*bad) + at(labels_offset + cell) + " (cell " +
                std::to_string(cell) + ") is not one of the " + std::to_string(count) +
                " colours or 0xFF (unlabelled)");
  }

  ColorMap map(quantizer, std::move(names), static_cast<ColorSpace>(space));
  std::copy(labels.begin(), labels.end(), map.mutableCells().begin());
  return map;
}

base::Status saveColorMap(const ColorMap& map, const std::string& path) {
  // Checked here as well as in serializeColorMap so that a bad map is an error
  // the caller can report, not an exception, and the old file stays.
  if (auto problem = unsavable(map)) return base::Error{path + ": cannot save: " + *problem};
  return base::writeFileAtomically(path, serializeColorMap(map));
}

base::Expected<ColorMap> loadColorMap(const std::string& path) {
  base::Expected<std::string> content = base::readFile(path);
  // readFile's message already names the path and the OS reason.
  if (!content) return base::Error{content.error()};
  const std::string& data = content.value();
  return parseColorMap({reinterpret_cast<const uint8_t*>(data.data()), data.size()}, path);
}

}  // namespace autochroma::vision
