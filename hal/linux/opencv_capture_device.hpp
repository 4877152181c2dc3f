// The real capture device: cv::VideoCapture with the V4L2 backend
// (cv::CAP_V4L2), behind the CaptureDevice seam. Only a camera on a robot
// opens one; no test does.
#pragma once

#include <memory>

#include "linux/capture_device.hpp"

namespace autochroma::hal::linux_cameras {

std::unique_ptr<CaptureDevice> makeOpenCvCaptureDevice();

}  // namespace autochroma::hal::linux_cameras
