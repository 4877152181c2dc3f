// The envelope of the state directory's single-record files (a colour's
// model, the parameters): a versioned header that checksums itself and the
// payload, so that any damage, a truncation or a file of another kind is
// found before a byte of the payload is used.
//
//   offset size  field
//   0      8     magic, one per kind of file ("ACSTMODL", "ACSTPARM")
//   8      2     format version of that kind
//   10     2     reserved, 0
//   12     4     payload length P
//   16     4     CRC-32 (IEEE) of the payload
//   20     4     CRC-32 of bytes 0..19
//   24     P     payload
//
// Little-endian. The file is exactly 24 + P bytes. Parsing checks, in order:
// that the header is there (else "truncated"); the magic; the header's CRC
// (a flipped bit anywhere in it is reported as that, not as a strange
// version or length); the version; the length against the file (missing
// bytes "truncated", extra "trailing"); and the payload's CRC. Each error is
// one line, "<source>: byte N: <what>".
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::state {

inline constexpr size_t kSealedHeaderBytes = 24;
inline constexpr size_t kMagicBytes = 8;

// `magic` must be kMagicBytes long.
std::vector<uint8_t> seal(std::string_view magic, uint16_t version,
                          std::span<const uint8_t> payload);

struct Unsealed {
  std::span<const uint8_t> payload;  // into the parsed bytes
  uint32_t payload_crc = 0;
};

base::Expected<Unsealed> unseal(std::span<const uint8_t> bytes, std::string_view magic,
                                uint16_t version, const std::string& source);

}  // namespace autochroma::state
