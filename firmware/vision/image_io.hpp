// Reading camera-like images from disk and writing pictures, through OpenCV's
// codecs. Errors name the file and what went wrong.
#pragma once

#include <string>

#include "base/expected.hpp"
#include "hal/frame.hpp"
#include "vision/visualize.hpp"

namespace autochroma::vision {

// Any format OpenCV decodes (PNG, JPEG, PPM, ...), converted to a YCbCr frame.
base::Expected<hal::Frame> readImageAsFrame(const std::string& path);

// Writes a PNG (atomically, like every file the robot writes).
base::Status writePng(const RgbImage& image, const std::string& path);

}  // namespace autochroma::vision
