#include "linux/yuyv.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace autochroma::hal::linux_cameras {
namespace {

uint8_t saturate(long v) {
  return static_cast<uint8_t>(std::clamp(v, 0L, 255L));
}

YuvRangeTables makeTables(YuvRange range) {
  YuvRangeTables t;
  for (int code = 0; code < 256; ++code) {
    if (range == YuvRange::kFull) {
      t.luma[code] = static_cast<uint8_t>(code);
      t.chroma[code] = static_cast<uint8_t>(code);
      continue;
    }
    t.luma[code] = saturate(std::lround((code - 16) * 255.0 / 219.0));
    // The offset from 128 is rounded (half away from zero), not the sum, so
    // the scale stays symmetric: C 16 and 240 (offsets -127.5 and +127.5)
    // reach 0 and 255 alike.
    t.chroma[code] = saturate(128 + std::lround((code - 128) * 255.0 / 224.0));
  }
  return t;
}

std::string layoutText(const YuyvImage& image) {
  return "YUYV " + std::to_string(image.width_px) + "x" + std::to_string(image.height_px) +
         " (stride " + std::to_string(image.stride_bytes) + " bytes)";
}

}  // namespace

size_t yuyvBytesNeeded(int width_px, int height_px, size_t stride_bytes) {
  if (width_px <= 0 || height_px <= 0) return 0;
  return static_cast<size_t>(height_px - 1) * stride_bytes + static_cast<size_t>(width_px) * 2;
}

base::Status checkYuyvLayout(const YuyvImage& image) {
  if (image.width_px <= 0 || image.height_px <= 0)
    return base::Error{layoutText(image) + ": the width and height must be positive"};
  if (image.width_px % 2 != 0)
    return base::Error{layoutText(image) + ": the width must be even (pixels come in pairs)"};
  const size_t row_bytes = static_cast<size_t>(image.width_px) * 2;
  if (image.stride_bytes < row_bytes) {
    return base::Error{layoutText(image) + ": the stride is shorter than a row of " +
                       std::to_string(row_bytes) + " bytes"};
  }
  // (height - 1) * stride must not overflow before it is compared.
  if (image.stride_bytes >
      (std::numeric_limits<size_t>::max() - row_bytes) / static_cast<size_t>(image.height_px)) {
    return base::Error{layoutText(image) + ": the stride is too large"};
  }
  const size_t needed = yuyvBytesNeeded(image.width_px, image.height_px, image.stride_bytes);
  if (image.bytes.size() < needed) {
    return base::Error{layoutText(image) + ": the buffer holds " +
                       std::to_string(image.bytes.size()) + " bytes, the rows need " +
                       std::to_string(needed)};
  }
  return base::Ok{};
}

const YuvRangeTables& yuvRangeTables(YuvRange range) {
  static const YuvRangeTables limited = makeTables(YuvRange::kLimited);
  static const YuvRangeTables full = makeTables(YuvRange::kFull);
  return range == YuvRange::kFull ? full : limited;
}

base::Status yuyvToYcbcr(const YuyvImage& image, YuvRange range, hal::Frame* out) {
  if (base::Status layout = checkYuyvLayout(image); !layout) return layout;
  if (out->width_px != image.width_px || out->height_px != image.height_px) {
    *out = hal::Frame(image.width_px, image.height_px);
  }
  const YuvRangeTables& t = yuvRangeTables(range);
  for (int y = 0; y < image.height_px; ++y) {
    const uint8_t* src = image.bytes.data() + static_cast<size_t>(y) * image.stride_bytes;
    uint8_t* dst = out->pixel(0, y);
    for (int pair = 0; pair < image.width_px / 2; ++pair, src += 4, dst += 6) {
      const uint8_t cb = t.chroma[src[1]];
      const uint8_t cr = t.chroma[src[3]];
      dst[0] = t.luma[src[0]];
      dst[1] = cb;
      dst[2] = cr;
      dst[3] = t.luma[src[2]];
      dst[4] = cb;
      dst[5] = cr;
    }
  }
  return base::Ok{};
}

}  // namespace autochroma::hal::linux_cameras
