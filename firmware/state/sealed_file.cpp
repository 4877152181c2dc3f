#include "state/sealed_file.hpp"

#include <cassert>

#include "base/crc32.hpp"
#include "state/byte_codec.hpp"

namespace autochroma::state {
namespace {

constexpr size_t kVersionAt = 8;
constexpr size_t kLengthAt = 12;
constexpr size_t kPayloadCrcAt = 16;
constexpr size_t kHeaderCrcAt = 20;

base::Error at(const std::string& source, size_t offset, const std::string& what) {
  return base::Error{source + ": byte " + std::to_string(offset) + ": " + what};
}

}  // namespace

std::vector<uint8_t> seal(std::string_view magic, uint16_t version,
                          std::span<const uint8_t> payload) {
  assert(magic.size() == kMagicBytes);
  ByteWriter w;
  w.text(magic);
  w.u16(version);
  w.u16(0);
  w.u32(static_cast<uint32_t>(payload.size()));
  w.u32(base::crc32(payload));
  w.u32(base::crc32(w.view()));
  w.bytes(payload);
  return std::move(w).take();
}

base::Expected<Unsealed> unseal(std::span<const uint8_t> bytes, std::string_view magic,
                                uint16_t version, const std::string& source) {
  if (bytes.size() < kSealedHeaderBytes)
    return at(source, bytes.size(),
              "truncated: " + std::to_string(bytes.size()) + " bytes, the header needs " +
                  std::to_string(kSealedHeaderBytes));
  const auto found_magic = bytes.first(kMagicBytes);
  if (std::string_view(reinterpret_cast<const char*>(found_magic.data()), kMagicBytes) != magic)
    return at(source, 0,
              "bad magic \"" + printable(found_magic) + "\" (expected \"" + std::string(magic) +
                  "\"): not this kind of file");
  const uint32_t header_crc = base::crc32(bytes.first(kHeaderCrcAt));
  if (getU32(bytes, kHeaderCrcAt) != header_crc)
    return at(source, kHeaderCrcAt,
              "header CRC-32 " + hex32(getU32(bytes, kHeaderCrcAt)) + " does not match " +
                  hex32(header_crc) + " of bytes 0..19: the header is damaged");
  if (getU16(bytes, kVersionAt) != version)
    return at(source, kVersionAt,
              "format version " + std::to_string(getU16(bytes, kVersionAt)) +
                  " is not supported (expected " + std::to_string(version) + ")");
  const uint64_t length = getU32(bytes, kLengthAt);
  const uint64_t expected = kSealedHeaderBytes + length;
  if (bytes.size() < expected)
    return at(source, bytes.size(),
              "truncated: the header promises " + std::to_string(length) +
                  " bytes of payload, the file ends " + std::to_string(expected - bytes.size()) +
                  " bytes short");
  if (bytes.size() > expected)
    return at(source, expected,
              std::to_string(bytes.size() - expected) + " trailing bytes after the payload");
  Unsealed out;
  out.payload = bytes.subspan(kSealedHeaderBytes);
  out.payload_crc = base::crc32(out.payload);
  if (getU32(bytes, kPayloadCrcAt) != out.payload_crc)
    return at(source, kSealedHeaderBytes,
              "payload CRC-32 " + hex32(out.payload_crc) + " does not match " +
                  hex32(getU32(bytes, kPayloadCrcAt)) + " in the header: the payload is damaged");
  return out;
}

}  // namespace autochroma::state
