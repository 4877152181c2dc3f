// A frame's pixels in a sensor log (log_records.hpp's FRAME): raw, or
// compressed losslessly. The compressed form takes each byte's difference
// from the same channel of the pixel to its left (camera images change
// slowly across a row, so the differences cluster near 0) and deflates that
// at zlib's fastest level: on the simulated lab's noisy 208x160 frames about
// 2.2 times smaller, for about 1.2 ms of a 2-core VM's CPU per frame.
//
//   encoding u8 (PixelEncoding), size u32, size bytes
//     kRaw           size = width * height * 3: the YCbCr bytes
//     kDeltaDeflate  size = the deflate stream's (zlib format) length
//
// Decoding never makes more than width * height * 3 bytes, and refuses a
// frame of more than kMaxFramePixelBytes, so a short stream that claims a
// huge frame allocates nothing.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "hal/frame.hpp"
#include "log/byte_codec.hpp"
#include "log/log_format.hpp"

namespace autochroma::hal_log {

// The most pixel bytes a frame may have: the largest raw frame a chunk holds.
inline constexpr uint64_t kMaxFramePixelBytes = kMaxChunkPayload - 64;

void encodePixels(const hal::Frame& frame, PixelEncoding encoding, ByteWriter& w);
// Reads the pixels of a width x height frame into `pixels`; false with
// `why` set if they are not what the header says.
bool decodePixels(ByteReader& r, int width, int height, std::vector<uint8_t>& pixels,
                  std::string& why);

}  // namespace autochroma::hal_log
