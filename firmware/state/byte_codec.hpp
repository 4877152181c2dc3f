// Little-endian fields, byte by byte, for the state directory's files, so
// that a file does not depend on the host's layout. The reader never reads
// outside its bytes: each getter is called only after the caller has checked
// that the field fits (the parsers report what is missing and where).
#pragma once

#include <bit>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace autochroma::state {

class ByteWriter {
 public:
  void u8(uint8_t value) { out_.push_back(value); }
  void u16(uint16_t value) { unsignedLe(value, 2); }
  void u32(uint32_t value) { unsignedLe(value, 4); }
  void u64(uint64_t value) { unsignedLe(value, 8); }
  void i32(int32_t value) { u32(static_cast<uint32_t>(value)); }
  void i64(int64_t value) { u64(static_cast<uint64_t>(value)); }
  void f64(double value) { u64(std::bit_cast<uint64_t>(value)); }
  void bytes(std::span<const uint8_t> bytes) {
    for (const uint8_t b : bytes)
      out_.push_back(b);
  }
  void text(std::string_view text) {
    for (const char c : text)
      out_.push_back(static_cast<uint8_t>(c));
  }
  // A 1-byte length and the text; the caller keeps it below 256 bytes.
  void shortText(std::string_view text) {
    u8(static_cast<uint8_t>(text.size()));
    this->text(text);
  }
  // Overwrites 4 bytes already written at `at` (a CRC or a length known late).
  void patchU32(size_t at, uint32_t value) {
    for (size_t k = 0; k < 4; ++k)
      out_[at + k] = static_cast<uint8_t>((value >> (8 * k)) & 0xFFU);
  }

  size_t size() const { return out_.size(); }
  std::span<const uint8_t> view() const { return out_; }
  std::vector<uint8_t> take() && { return std::move(out_); }

 private:
  void unsignedLe(uint64_t value, int bytes) {
    for (int k = 0; k < bytes; ++k)
      out_.push_back(static_cast<uint8_t>((value >> (8 * k)) & 0xFFU));
  }
  std::vector<uint8_t> out_;
};

inline uint64_t getLe(std::span<const uint8_t> bytes, size_t at, int width) {
  uint64_t value = 0;
  for (int k = 0; k < width; ++k)
    value |= static_cast<uint64_t>(bytes[at + static_cast<size_t>(k)]) << (8 * k);
  return value;
}
inline uint16_t getU16(std::span<const uint8_t> b, size_t at) {
  return static_cast<uint16_t>(getLe(b, at, 2));
}
inline uint32_t getU32(std::span<const uint8_t> b, size_t at) {
  return static_cast<uint32_t>(getLe(b, at, 4));
}
inline uint64_t getU64(std::span<const uint8_t> b, size_t at) {
  return getLe(b, at, 8);
}
inline int32_t getI32(std::span<const uint8_t> b, size_t at) {
  return static_cast<int32_t>(getU32(b, at));
}
inline int64_t getI64(std::span<const uint8_t> b, size_t at) {
  return static_cast<int64_t>(getU64(b, at));
}
inline double getF64(std::span<const uint8_t> b, size_t at) {
  return std::bit_cast<double>(getU64(b, at));
}

// "0x1234ABCD", for CRCs in messages.
std::string hex32(uint32_t value);
// Found bytes shown in a one-line message: printable ASCII as is, others \xNN.
std::string printable(std::span<const uint8_t> bytes);

}  // namespace autochroma::state
