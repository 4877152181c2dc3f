// The real capture device: cv::VideoCapture with the V4L2 backend
// (cv::CAP_V4L2), behind the CaptureDevice seam, made by the OpenCV I/O
// plugin (hal/opencv_io/opencv_io.hpp says why a plugin). Only a camera on a
// robot opens one; no test does. The error says why the plugin is missing.
#pragma once

#include <memory>

#include "base/expected.hpp"
#include "linux/capture_device.hpp"

namespace autochroma::hal::linux_cameras {

base::Expected<std::unique_ptr<CaptureDevice>> makeOpenCvCaptureDevice();

}  // namespace autochroma::hal::linux_cameras
