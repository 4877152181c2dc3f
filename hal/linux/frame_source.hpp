// Where a video camera's frames come from: a video file OpenCV's videoio
// decodes, or a list of image files. Frames arrive converted from the
// decoder's BGR to YCbCr with the BT.601 full-range matrix of hal::Frame
// (hal/ycbcr.hpp), rounded to nearest and saturated.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "hal/frame.hpp"

namespace autochroma::hal::linux_cameras {

enum class SourceStep : uint8_t {
  kFrame,     // a frame (or, for skip, one passed over)
  kBadFrame,  // a frame that could not be decoded: the problem says why
  kEnd,       // no more frames
};

class FrameSource {
 public:
  virtual ~FrameSource() = default;
  // The next frame into `out` (timestamp and sequence left to the caller).
  virtual SourceStep next(hal::Frame* out, std::string* problem) = 0;
  // Passes over the next frame, without decoding it where the format allows.
  virtual SourceStep skip() = 0;
  // Back to the first frame; false when the source cannot start again.
  virtual bool rewind() = 0;
  // The source's own frame rate (a video's), 0 when it has none.
  virtual double nativeFrameRateHz() const = 0;
  // "video file P", "17 images from DIR".
  virtual std::string what() const = 0;
};

// A video file (anything that is not a directory, a printf pattern or an
// image), a printf pattern of images, a directory of images, or one image.
// Errors begin with `field` ("camera.video.path: P: no such file").
base::Expected<std::unique_ptr<FrameSource>> openFrameSource(const std::string& path,
                                                             const std::string& field);

// The image files, in this order, as a source.
std::unique_ptr<FrameSource> imageListSource(std::vector<std::string> paths, std::string what);

// BGR bytes (rows of 3 * width, `stride` apart) into `out` as YCbCr full range.
void bgrToYcbcr(const uint8_t* bgr, int width_px, int height_px, size_t stride_bytes,
                hal::Frame* out);

}  // namespace autochroma::hal::linux_cameras
