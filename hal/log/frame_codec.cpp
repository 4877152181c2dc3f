#include "log/frame_codec.hpp"

#include <zlib.h>

namespace autochroma::hal_log {
namespace {

constexpr size_t kChannels = 3;
constexpr uint64_t kMaxDeflateRatio = 1032;

// Each byte less the same channel's byte one pixel to the left (mod 256).
void leftDelta(const std::vector<uint8_t>& in, std::vector<uint8_t>& out) {
  out.resize(in.size());
  for (size_t i = 0; i < in.size() && i < kChannels; ++i)
    out[i] = in[i];
  for (size_t i = kChannels; i < in.size(); ++i)
    out[i] = static_cast<uint8_t>(in[i] - in[i - kChannels]);
}

void undoLeftDelta(std::vector<uint8_t>& bytes) {
  for (size_t i = kChannels; i < bytes.size(); ++i)
    bytes[i] = static_cast<uint8_t>(bytes[i] + bytes[i - kChannels]);
}

}  // namespace

void encodePixels(const hal::Frame& frame, PixelEncoding encoding, ByteWriter& w) {
  if (encoding == PixelEncoding::kRaw) {
    w.u8(static_cast<uint8_t>(PixelEncoding::kRaw));
    w.u32(static_cast<uint32_t>(frame.pixels.size()));
    w.bytes(frame.pixels);
    return;
  }
  // One scratch buffer per thread: recording runs once a frame in the loop.
  thread_local std::vector<uint8_t> delta;
  leftDelta(frame.pixels, delta);
  w.u8(static_cast<uint8_t>(PixelEncoding::kDeltaDeflate));
  std::vector<uint8_t>& out = w.buffer();
  const size_t size_at = out.size();
  w.u32(0);
  const size_t data_at = out.size();
  uLongf length = compressBound(static_cast<uLong>(delta.size()));
  out.resize(data_at + length);
  if (compress2(out.data() + data_at, &length, delta.data(), static_cast<uLong>(delta.size()),
                Z_BEST_SPEED) != Z_OK) {
    // Cannot happen with compressBound's room; keep the frame, raw.
    out.resize(size_at - 1);
    encodePixels(frame, PixelEncoding::kRaw, w);
    return;
  }
  out.resize(data_at + length);
  w.patchU32(size_at, static_cast<uint32_t>(length));
}

bool decodePixels(ByteReader& r, int width, int height, std::vector<uint8_t>& pixels,
                  std::string& why) {
  const uint8_t encoding = r.u8();
  const uint32_t size = r.u32();
  if (!r.ok()) return false;
  // 64-bit: two int32 sides cannot overflow it, and it is checked before
  // anything is allocated.
  const uint64_t needed = static_cast<uint64_t>(width) * static_cast<uint64_t>(height) * kChannels;
  const std::string frame = "frame " + std::to_string(width) + "x" + std::to_string(height);
  if (needed > kMaxFramePixelBytes) {
    why = frame + " needs " + std::to_string(needed) + " bytes of pixels, over the " +
          std::to_string(kMaxFramePixelBytes) + " a log allows";
    return false;
  }
  if (size > r.remaining()) {
    why = frame + ": " + std::to_string(size) + " bytes of pixels claimed, " +
          std::to_string(r.remaining()) + " left";
    return false;
  }
  const auto data = r.bytes(size);
  if (encoding == static_cast<uint8_t>(PixelEncoding::kRaw)) {
    if (size != needed) {
      why = frame + " needs " + std::to_string(needed) + " bytes of pixels, has " +
            std::to_string(size);
      return false;
    }
    pixels.assign(data.begin(), data.end());
    return true;
  }
  if (encoding != static_cast<uint8_t>(PixelEncoding::kDeltaDeflate)) {
    why = "pixel encoding " + std::to_string(encoding) + " is not one this firmware knows";
    return false;
  }
  // Deflate shrinks by at most about 1032:1, so a stream too short for its
  // frame is refused before the frame is allocated.
  if (needed > uint64_t{size} * kMaxDeflateRatio + 64) {
    why = frame + ": " + std::to_string(size) + " deflated bytes cannot hold its " +
          std::to_string(needed);
    return false;
  }
  pixels.resize(needed);
  uLongf length = static_cast<uLongf>(needed);
  const int z = uncompress(pixels.data(), &length, data.data(), static_cast<uLong>(data.size()));
  if (z != Z_OK || length != needed) {
    why = frame + ": the deflated pixels do not inflate to its " + std::to_string(needed) +
          " bytes (" + (z == Z_OK ? std::to_string(length) + " bytes" : std::string(zError(z))) +
          ")";
    pixels.clear();
    return false;
  }
  undoLeftDelta(pixels);
  return true;
}

}  // namespace autochroma::hal_log
