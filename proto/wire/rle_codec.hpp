// Run-length coding of byte rasters (segmented thumbnails, quantised grids):
// the bytes become (run - 1, value) pairs, runs of 1..256. Segmented frames
// and free-space grids are large uniform areas, so this is the cheap coder
// that pays on them; a decoder needs no tables and no state between pairs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "base/expected.hpp"

namespace autochroma::wire {

std::string encodeRle8(std::span<const uint8_t> raster);

// `expected_size` bounds the output: coded data that would expand past it, or
// stop short of it, is an error naming the byte offset of the bad pair.
base::Expected<std::vector<uint8_t>> decodeRle8(std::span<const uint8_t> coded,
                                                size_t expected_size);

// Probabilities as bytes: round(p * 254) for p in [0, 1] (clamped), and
// kUnknownCell for a NaN (no estimate).
inline constexpr uint8_t kUnknownCell = 255;
uint8_t quantizeProbability(float p);
// NaN for kUnknownCell.
float dequantizeProbability(uint8_t q);

}  // namespace autochroma::wire
