// The seam between the V4L2 camera and OpenCV's videoio: the few calls the
// camera makes of a cv::VideoCapture, so that tests drive the camera with a
// fake device (synthetic YUYV buffers, failed reads, refused controls, an
// unplug) and never open /dev/video*. opencv_capture_device.hpp is the real
// one.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

namespace autochroma::hal::linux_cameras {

// The properties the camera sets and reads back, in V4L2's units as OpenCV
// passes them through (cv::CAP_PROP_* with the V4L2 backend).
enum class CaptureProperty : uint8_t {
  kFourcc,                   // CAP_PROP_FOURCC: the pixel format, a FOURCC code
  kConvertRgb,               // CAP_PROP_CONVERT_RGB: 0 delivers the driver's raw buffer
  kWidth,                    // CAP_PROP_FRAME_WIDTH, pixels
  kHeight,                   // CAP_PROP_FRAME_HEIGHT, pixels
  kFrameRate,                // CAP_PROP_FPS, frames per second
  kAutoExposure,             // CAP_PROP_AUTO_EXPOSURE: V4L2's exposure_auto menu, 1 = manual
  kExposure,                 // CAP_PROP_EXPOSURE: exposure_time_absolute, in 100 us
  kGain,                     // CAP_PROP_GAIN: the driver's units
  kAutoWhiteBalance,         // CAP_PROP_AUTO_WB: 0 = off
  kWhiteBalanceTemperature,  // CAP_PROP_WB_TEMPERATURE: kelvin
};

const char* propertyName(CaptureProperty p);

// One raw frame as the driver delivered it: YUYV with these dimensions and
// row stride. The bytes stay valid until the device's next read or release.
struct RawFrame {
  std::span<const uint8_t> bytes;
  int width_px = 0;
  int height_px = 0;
  size_t stride_bytes = 0;
};

inline constexpr uint32_t fourcc(char a, char b, char c, char d) {
  return static_cast<uint32_t>(static_cast<uint8_t>(a)) |
         static_cast<uint32_t>(static_cast<uint8_t>(b)) << 8 |
         static_cast<uint32_t>(static_cast<uint8_t>(c)) << 16 |
         static_cast<uint32_t>(static_cast<uint8_t>(d)) << 24;
}
inline constexpr uint32_t kFourccYuyv = fourcc('Y', 'U', 'Y', 'V');
// "YUYV", or the code in hex when it is not printable.
std::string fourccText(uint32_t code);

class CaptureDevice {
 public:
  virtual ~CaptureDevice() = default;
  // Opens the device (a path such as /dev/video0); false when it cannot.
  virtual bool open(const std::string& device) = 0;
  virtual bool isOpened() const = 0;
  virtual void release() = 0;
  // Whether the driver took the request (it may still have adjusted the
  // value: read it back with get()).
  virtual bool set(CaptureProperty property, double value) = 0;
  // The driver's current value; negative when it has no such control.
  virtual double get(CaptureProperty property) const = 0;
  // Blocks until the next frame; false when the read fails (unplugged, the
  // stream stopped). OpenCV's own timeout bounds the wait.
  virtual bool read(RawFrame* frame) = 0;
};

}  // namespace autochroma::hal::linux_cameras
