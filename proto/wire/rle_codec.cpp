#include "wire/rle_codec.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace autochroma::wire {

std::string encodeRle8(std::span<const uint8_t> raster) {
  std::string out;
  size_t i = 0;
  while (i < raster.size()) {
    const uint8_t value = raster[i];
    size_t run = 1;
    while (run < 256 && i + run < raster.size() && raster[i + run] == value)
      ++run;
    out.push_back(static_cast<char>(run - 1));
    out.push_back(static_cast<char>(value));
    i += run;
  }
  return out;
}

base::Expected<std::vector<uint8_t>> decodeRle8(std::span<const uint8_t> coded,
                                                size_t expected_size) {
  if (coded.size() % 2 != 0) {
    return base::Error{"RLE8: odd length " + std::to_string(coded.size()) +
                       " (expected (run - 1, value) pairs)"};
  }
  std::vector<uint8_t> out;
  out.reserve(expected_size);
  for (size_t at = 0; at < coded.size(); at += 2) {
    const size_t run = static_cast<size_t>(coded[at]) + 1;
    if (out.size() + run > expected_size) {
      return base::Error{"RLE8: byte offset " + std::to_string(at) + ": run of " +
                         std::to_string(run) + " overflows the " + std::to_string(expected_size) +
                         "-byte raster"};
    }
    out.insert(out.end(), run, coded[at + 1]);
  }
  if (out.size() != expected_size) {
    return base::Error{"RLE8: decodes to " + std::to_string(out.size()) + " bytes, expected " +
                       std::to_string(expected_size)};
  }
  return out;
}

uint8_t quantizeProbability(float p) {
  if (std::isnan(p)) return kUnknownCell;
  const float clamped = std::clamp(p, 0.0f, 1.0f);
  return static_cast<uint8_t>(std::lround(clamped * 254.0f));
}

float dequantizeProbability(uint8_t q) {
  if (q == kUnknownCell) return std::numeric_limits<float>::quiet_NaN();
  return static_cast<float>(q) / 254.0f;
}

}  // namespace autochroma::wire
