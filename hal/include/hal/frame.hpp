// A camera frame: what hal::Camera delivers and what vision consumes.
//
// Pixels are interleaved 8-bit YCbCr (BT.601, full range 0-255, the Aibo ERS-7's
// native format), row-major, with an explicit stride so that crops and padded
// driver buffers are views rather than copies.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace autochroma::hal {

struct FrameView {
  const uint8_t* data = nullptr;  // first byte of row 0, pixel 0 (Y, Cb, Cr)
  int width_px = 0;
  int height_px = 0;
  size_t stride_bytes = 0;   // bytes from one row to the next, >= 3 * width_px
  int64_t timestamp_us = 0;  // monotonic capture time, hal::Clock's epoch
  uint32_t sequence = 0;     // increments by one per captured frame

  const uint8_t* row(int y) const { return data + static_cast<size_t>(y) * stride_bytes; }
};

// An owning frame, packed (stride = 3 * width).
struct Frame {
  std::vector<uint8_t> pixels;
  int width_px = 0;
  int height_px = 0;
  int64_t timestamp_us = 0;
  uint32_t sequence = 0;

  Frame() = default;
  Frame(int width, int height)
      : pixels(static_cast<size_t>(width) * static_cast<size_t>(height) * 3),
        width_px(width),
        height_px(height) {}

  size_t strideBytes() const { return static_cast<size_t>(width_px) * 3; }
  uint8_t* pixel(int x, int y) {
    return pixels.data() + static_cast<size_t>(y) * strideBytes() + static_cast<size_t>(x) * 3;
  }
  const uint8_t* pixel(int x, int y) const {
    return pixels.data() + static_cast<size_t>(y) * strideBytes() + static_cast<size_t>(x) * 3;
  }
  FrameView view() const {
    return FrameView{pixels.data(), width_px, height_px, strideBytes(), timestamp_us, sequence};
  }
};

}  // namespace autochroma::hal
