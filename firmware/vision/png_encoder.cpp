#include "vision/png_encoder.hpp"

#include <zlib.h>

#include <array>
#include <string>

namespace autochroma::vision {
namespace {

void put32(std::vector<uint8_t>& out, uint32_t v) {
  out.push_back(static_cast<uint8_t>(v >> 24));
  out.push_back(static_cast<uint8_t>(v >> 16));
  out.push_back(static_cast<uint8_t>(v >> 8));
  out.push_back(static_cast<uint8_t>(v));
}

// length, type, data, CRC-32 of type and data (the PNG chunk layout).
void chunk(std::vector<uint8_t>& out, const char (&type)[5], std::span<const uint8_t> data) {
  put32(out, static_cast<uint32_t>(data.size()));
  const size_t type_at = out.size();
  out.insert(out.end(), type, type + 4);
  out.insert(out.end(), data.begin(), data.end());
  const uLong crc = crc32(0L, out.data() + type_at, static_cast<uInt>(4 + data.size()));
  put32(out, static_cast<uint32_t>(crc));
}

}  // namespace

base::Expected<std::vector<uint8_t>> encodePng(int width, int height, PngColor color,
                                               std::span<const uint8_t> pixels) {
  const int channels = color == PngColor::kRgb ? 3 : 1;
  // The format allows 2^31 - 1; 1 << 15 bounds the buffers of any picture we make.
  if (width <= 0 || height <= 0 || width > (1 << 15) || height > (1 << 15))
    return base::Error{"PNG: bad size " + std::to_string(width) + "x" + std::to_string(height)};
  const size_t row_bytes = static_cast<size_t>(width) * static_cast<size_t>(channels);
  if (pixels.size() != row_bytes * static_cast<size_t>(height))
    return base::Error{"PNG: " + std::to_string(pixels.size()) + " bytes for a " +
                       std::to_string(width) + "x" + std::to_string(height) + " image of " +
                       std::to_string(channels) + " channel(s)"};

  // Scanlines, each a filter-type byte (1: Sub) and the row's differences.
  std::vector<uint8_t> raw;
  raw.reserve((row_bytes + 1) * static_cast<size_t>(height));
  for (int y = 0; y < height; ++y) {
    const uint8_t* row = pixels.data() + static_cast<size_t>(y) * row_bytes;
    raw.push_back(1);
    for (size_t i = 0; i < row_bytes; ++i)
      raw.push_back(static_cast<uint8_t>(row[i] - (i >= static_cast<size_t>(channels)
                                                       ? row[i - static_cast<size_t>(channels)]
                                                       : 0)));
  }
  uLongf deflated_size = compressBound(static_cast<uLong>(raw.size()));
  std::vector<uint8_t> deflated(deflated_size);
  if (compress2(deflated.data(), &deflated_size, raw.data(), static_cast<uLong>(raw.size()), 6) !=
      Z_OK)
    return base::Error{"PNG: zlib could not deflate the image"};
  deflated.resize(deflated_size);

  std::vector<uint8_t> out = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  std::vector<uint8_t> ihdr;
  put32(ihdr, static_cast<uint32_t>(width));
  put32(ihdr, static_cast<uint32_t>(height));
  ihdr.push_back(8);                            // bit depth
  ihdr.push_back(static_cast<uint8_t>(color));  // colour type
  ihdr.push_back(0);                            // compression: deflate
  ihdr.push_back(0);                            // filter method 0
  ihdr.push_back(0);                            // no interlace
  chunk(out, "IHDR", ihdr);
  chunk(out, "IDAT", deflated);
  chunk(out, "IEND", {});
  return out;
}

}  // namespace autochroma::vision
