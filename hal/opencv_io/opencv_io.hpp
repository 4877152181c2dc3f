// OpenCV's image codecs and video I/O, behind a plugin loaded only when a
// process first needs one (an image to read, a video, a V4L2 camera).
//
// Why a plugin: Debian's libopencv_imgcodecs and libopencv_videoio bring
// about 240 shared libraries with them (GDAL and its drivers, GDCM's DICOM
// dictionaries, poppler, FFmpeg, GStreamer...). Linked into the firmware,
// they cost ~50 MB of resident memory at start, used or not, against the
// ERS-7's 64 MB; a simulated run that reads no image and opens no camera
// now never maps them. The plugin (libautochroma-opencv-io.so) holds every
// call into those two modules; this header is all the rest of the code sees,
// and nothing here includes OpenCV.
//
// The plugin is looked for, in order: $AUTOCHROMA_OPENCV_IO (a path), beside
// the executable, in ../lib/autochroma/ from it (an install), in the build
// tree it was built in, and in the install's libdir. It is loaded once and
// never unloaded (its objects' code must outlive them).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "linux/capture_device.hpp"

namespace autochroma::opencv_io {

enum class ReadMode : int32_t {
  kColor = 0,      // 3 channels, B G R (cv::IMREAD_COLOR)
  kUnchanged = 1,  // as stored (cv::IMREAD_UNCHANGED)
  kGray = 2,       // 1 channel (cv::IMREAD_GRAYSCALE)
};

// A decoded image: rows packed, 3-channel images in B G R order.
struct Image {
  int width = 0;
  int height = 0;
  int channels = 0;
  int bytes_per_channel = 1;  // 2 for 16-bit images (kUnchanged only)
  std::vector<uint8_t> pixels;
};

// A video file through videoio (FFmpeg, or OpenCV's own MJPEG reader).
class VideoFile {
 public:
  virtual ~VideoFile() = default;
  virtual bool read(Image* bgr) = 0;  // the next frame, 3 channels
  virtual bool skip() = 0;            // past the next frame without decoding it
  virtual bool rewind() = 0;
  virtual double framesPerSecond() const = 0;
  virtual std::string backend() const = 0;
};

// What the plugin provides. Errors come back as text naming what failed.
struct Api {
  uint32_t version;
  bool (*decode)(const uint8_t* bytes, size_t size, ReadMode mode, Image* out,
                 std::string* error);
  bool (*read)(const std::string& path, ReadMode mode, Image* out, std::string* error);
  hal::linux_cameras::CaptureDevice* (*new_v4l2_device)();  // owned by the caller
  VideoFile* (*open_video)(const std::string& path, std::string* error);  // owned, or null
};

inline constexpr uint32_t kApiVersion = 1;
inline constexpr const char* kEntryPoint = "autochroma_opencv_io_api";

// The plugin's API, loaded on first use; the error says where it looked.
base::Expected<const Api*> api();

// Conveniences over api().
base::Expected<Image> decode(const std::vector<uint8_t>& bytes, ReadMode mode);
base::Expected<Image> decode(const std::string& bytes, ReadMode mode);
base::Expected<Image> read(const std::string& path, ReadMode mode);

}  // namespace autochroma::opencv_io
