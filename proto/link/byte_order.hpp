// Little-endian field access for MAVLink payloads (the wire is little-endian
// whatever the host is), plus the big-endian 64-bit word a .tlog record starts with.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>

namespace autochroma::link::wire {

inline void putU8(uint8_t* p, size_t at, uint8_t v) {
  p[at] = v;
}
inline void putU16(uint8_t* p, size_t at, uint16_t v) {
  p[at] = static_cast<uint8_t>(v);
  p[at + 1] = static_cast<uint8_t>(v >> 8);
}
inline void putU32(uint8_t* p, size_t at, uint32_t v) {
  for (size_t k = 0; k < 4; ++k)
    p[at + k] = static_cast<uint8_t>(v >> (8 * k));
}
inline void putI16(uint8_t* p, size_t at, int16_t v) {
  putU16(p, at, static_cast<uint16_t>(v));
}
inline void putI32(uint8_t* p, size_t at, int32_t v) {
  putU32(p, at, static_cast<uint32_t>(v));
}
inline void putF32(uint8_t* p, size_t at, float v) {
  putU32(p, at, std::bit_cast<uint32_t>(v));
}

inline uint8_t getU8(const uint8_t* p, size_t at) {
  return p[at];
}
inline uint16_t getU16(const uint8_t* p, size_t at) {
  return static_cast<uint16_t>(p[at] | (p[at + 1] << 8));
}
inline uint32_t getU32(const uint8_t* p, size_t at) {
  uint32_t v = 0;
  for (size_t k = 0; k < 4; ++k)
    v |= static_cast<uint32_t>(p[at + k]) << (8 * k);
  return v;
}
inline int16_t getI16(const uint8_t* p, size_t at) {
  return static_cast<int16_t>(getU16(p, at));
}
inline int32_t getI32(const uint8_t* p, size_t at) {
  return static_cast<int32_t>(getU32(p, at));
}
inline float getF32(const uint8_t* p, size_t at) {
  return std::bit_cast<float>(getU32(p, at));
}

// 48-bit little-endian (the signing timestamp).
inline void putU48(uint8_t* p, size_t at, uint64_t v) {
  for (size_t k = 0; k < 6; ++k)
    p[at + k] = static_cast<uint8_t>(v >> (8 * k));
}
inline uint64_t getU48(const uint8_t* p, size_t at) {
  uint64_t v = 0;
  for (size_t k = 0; k < 6; ++k)
    v |= static_cast<uint64_t>(p[at + k]) << (8 * k);
  return v;
}

inline void putU64BigEndian(uint8_t* p, uint64_t v) {
  for (size_t k = 0; k < 8; ++k)
    p[k] = static_cast<uint8_t>(v >> (8 * (7 - k)));
}
inline uint64_t getU64BigEndian(const uint8_t* p) {
  uint64_t v = 0;
  for (size_t k = 0; k < 8; ++k)
    v = (v << 8) | p[k];
  return v;
}

}  // namespace autochroma::link::wire
