// Little-endian encoding byte by byte, so a log does not depend on the
// host's layout or alignment. The reader is bounds-checked: every get fails
// (and stays failed) rather than read past the end, so a parser built on it
// cannot overrun whatever bytes it is handed.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <vector>

namespace autochroma::hal_log {

class ByteWriter {
 public:
  explicit ByteWriter(std::vector<uint8_t>& out) : out_(out) {}
  void u8(uint8_t v) { out_.push_back(v); }
  void u16(uint16_t v) { unsignedLe(v, 2); }
  void u32(uint32_t v) { unsignedLe(v, 4); }
  void u64(uint64_t v) { unsignedLe(v, 8); }
  void i32(int32_t v) { u32(static_cast<uint32_t>(v)); }
  void i64(int64_t v) { u64(static_cast<uint64_t>(v)); }
  // IEEE 754 bit patterns: a replay must see exactly the values recorded.
  void f32(float v) { u32(std::bit_cast<uint32_t>(v)); }
  void f64(double v) { u64(std::bit_cast<uint64_t>(v)); }
  void bytes(std::span<const uint8_t> b) { out_.insert(out_.end(), b.begin(), b.end()); }
  size_t size() const { return out_.size(); }
  // For encoders that write into the buffer directly (a compressor).
  std::vector<uint8_t>& buffer() { return out_; }
  // Overwrites a u32 written earlier (a length known only afterwards).
  void patchU32(size_t at, uint32_t v) {
    for (size_t k = 0; k < 4; ++k)
      out_[at + k] = static_cast<uint8_t>(v >> (8 * k));
  }

 private:
  void unsignedLe(uint64_t v, int n) {
    for (int k = 0; k < n; ++k)
      out_.push_back(static_cast<uint8_t>(v >> (8 * k)));
  }
  std::vector<uint8_t>& out_;
};

class ByteReader {
 public:
  explicit ByteReader(std::span<const uint8_t> in) : in_(in) {}
  bool ok() const { return ok_; }
  size_t offset() const { return at_; }
  size_t remaining() const { return in_.size() - at_; }

  uint8_t u8() { return static_cast<uint8_t>(unsignedLe(1)); }
  uint16_t u16() { return static_cast<uint16_t>(unsignedLe(2)); }
  uint32_t u32() { return static_cast<uint32_t>(unsignedLe(4)); }
  uint64_t u64() { return unsignedLe(8); }
  int32_t i32() { return static_cast<int32_t>(u32()); }
  int64_t i64() { return static_cast<int64_t>(u64()); }
  float f32() { return std::bit_cast<float>(u32()); }
  double f64() { return std::bit_cast<double>(u64()); }
  // The next n bytes, or an empty span (and the reader failed) if fewer remain.
  std::span<const uint8_t> bytes(size_t n) {
    if (!ok_ || n > remaining()) {
      ok_ = false;
      return {};
    }
    const auto out = in_.subspan(at_, n);
    at_ += n;
    return out;
  }

 private:
  uint64_t unsignedLe(int n) {
    if (!ok_ || static_cast<size_t>(n) > remaining()) {
      ok_ = false;
      return 0;
    }
    uint64_t v = 0;
    for (int k = 0; k < n; ++k)
      v |= static_cast<uint64_t>(in_[at_ + static_cast<size_t>(k)]) << (8 * k);
    at_ += static_cast<size_t>(n);
    return v;
  }
  std::span<const uint8_t> in_;
  size_t at_ = 0;
  bool ok_ = true;
};

}  // namespace autochroma::hal_log
