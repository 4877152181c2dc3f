// The plugin's own parts (libautochroma-opencv-io.so, opencv_io.hpp): the
// only code of the project that calls OpenCV's imgcodecs and videoio.
#pragma once

#include <string>

#include "linux/capture_device.hpp"
#include "opencv_io/opencv_io.hpp"

namespace autochroma::hal::linux_cameras {
CaptureDevice* newOpenCvV4l2Device();
}  // namespace autochroma::hal::linux_cameras

namespace autochroma::opencv_io {
bool decodeImage(const uint8_t* bytes, size_t size, ReadMode mode, Image* out, std::string* error);
bool readImage(const std::string& path, ReadMode mode, Image* out, std::string* error);
VideoFile* openVideoFile(const std::string& path, std::string* error);
}  // namespace autochroma::opencv_io

// The entry point the loader looks up (opencv_io::kEntryPoint).
extern "C" __attribute__((visibility("default"))) const autochroma::opencv_io::Api*
autochroma_opencv_io_api();
