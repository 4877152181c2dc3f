// The colour map on disk: a versioned little-endian binary file.
//
//   offset size  field
//   0      8     magic "ACCOLMAP"
//   8      2     format version (kColorMapFileVersion)
//   10     1     colour space (ColorSpace; the map is indexed by it)
//   11     3     bits per channel, channel 0..2 (1..8 each)
//   14     1     colour count N (0..254)
//   15     N     names: each a 1-byte length L (1..63) and L bytes of [a-z0-9_-]
//   ..     4     cell count C, which must equal 2^(bits0+bits1+bits2)
//   ..     C     labels, one byte per cell in Quantizer::index order (channel 0
//                slowest), each < N or 0xFF (unlabelled)
//   ..     4     CRC-32 (IEEE) of every byte before it
//
// Multi-byte integers are little-endian and every field is encoded byte by byte,
// so the file does not depend on the host's layout. The smallest valid file is
// 31 bytes (no colours, 1 bit a channel).
//
// Saving is atomic (base::writeFileAtomically). Parsing checks, in order: the
// minimum size; magic; version; colour space (a ColorSpace value), bits, colour
// count and names; cell count against the bits ("wrong dimensions"); that the
// labels and CRC end the file exactly (missing bytes are "truncated", extra ones
// "trailing"); the CRC; and last the labels. The CRC comes before the labels so
// that storage damage is reported as a CRC mismatch; a bad label under a good
// CRC means a faulty writer. Every error is one line, "<source>: <what>", naming
// the field and the byte offset where there is one. Parsing never reads outside
// `bytes`, whatever they hold.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "vision/color_map.hpp"

namespace autochroma::vision {

inline constexpr uint16_t kColorMapFileVersion = 1;

// Throws std::invalid_argument if the map holds a name the format cannot store or a
// label that is not a colour, so that everything written can be read back.
std::vector<uint8_t> serializeColorMap(const ColorMap& map);
// `source` names the data in error messages (a path, or "<memory>").
base::Expected<ColorMap> parseColorMap(std::span<const uint8_t> bytes, const std::string& source);

// Returns (does not throw) the errors serializeColorMap would throw; the file at
// `path` is then left as it was.
base::Status saveColorMap(const ColorMap& map, const std::string& path);
base::Expected<ColorMap> loadColorMap(const std::string& path);

}  // namespace autochroma::vision
