// YUYV (YUV 4:2:2, V4L2_PIX_FMT_YUYV: Y0 Cb Y1 Cr per pixel pair) to the
// interleaved YCbCr 4:4:4 of hal::Frame, directly: no RGB round trip, so no
// rounding twice and no clipping of colours RGB cannot hold.
//
// Ranges. UVC cameras send BT.601 *limited* range ("studio swing": Y 16..235,
// Cb and Cr 16..240 around 128), and hal::Frame is BT.601 *full* range (Y
// 0..255, chroma 128 +- 127.5, as JFIF and the ERS-7). From BT.601's
// quantisation, E'Y = (Y - 16) / 219 and E'C = (C - 128) / 224, so
//   Y_full = (Y - 16) * 255 / 219,   C_full = 128 + (C - 128) * 255 / 224,
// rounded to nearest (half away from zero) and saturated to 0..255: the
// footroom and headroom codes a camera may send (Y < 16, Y > 235) clip to 0
// and 255. Some drivers (and some sensors' "full range" modes) send full range
// already; YuvRange::kFull copies the bytes as they are.
//
// Chroma is replicated, not interpolated: both pixels of a pair take the
// pair's Cb and Cr. Interpolating across a pair boundary invents chroma that
// neither neighbour has at every colour edge, and a colour map turns those
// into pixels of a third colour (orange between red and yellow). Replicating
// keeps every pixel's colour one the camera sent, and it is what the
// simulator's 4:2:2 stage (hal/sim/sensor_stage.cpp) does, so a map learnt in
// simulation meets the same chroma structure on the robot.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "base/expected.hpp"
#include "hal/frame.hpp"

namespace autochroma::hal::linux_cameras {

enum class YuvRange : uint8_t {
  kLimited,  // BT.601 studio swing: what UVC cameras send
  kFull,     // already 0..255 (JFIF)
};

// A YUYV image in memory: `height_px` rows of `width_px` / 2 pairs, 2 bytes a
// pixel, each row starting `stride_bytes` after the previous (V4L2's
// bytesperline, which may exceed 2 * width_px). The last row may end right
// after its pixels: a buffer needs (height - 1) * stride + 2 * width bytes.
struct YuyvImage {
  std::span<const uint8_t> bytes;
  int width_px = 0;
  int height_px = 0;
  size_t stride_bytes = 0;
};

// The bytes a YUYV image of this layout needs, 0 for an empty one.
size_t yuyvBytesNeeded(int width_px, int height_px, size_t stride_bytes);

// Why the layout cannot be converted (odd or non-positive width, stride
// shorter than a row, buffer shorter than the rows need), or Ok.
base::Status checkYuyvLayout(const YuyvImage& image);

// The 256-entry tables a range maps Y and chroma codes through.
struct YuvRangeTables {
  std::array<uint8_t, 256> luma{};
  std::array<uint8_t, 256> chroma{};
};
const YuvRangeTables& yuvRangeTables(YuvRange range);

// Converts into `out`, resized to the image (its pixels reused when the size
// is unchanged, so a camera converting every frame does not allocate).
// Timestamp and sequence are left to the caller. On a bad layout `out` is
// untouched and the error says what is wrong, with the byte counts.
base::Status yuyvToYcbcr(const YuyvImage& image, YuvRange range, hal::Frame* out);

}  // namespace autochroma::hal::linux_cameras
