#include "linux/opencv_capture_device.hpp"

#include "opencv_io/opencv_io.hpp"

namespace autochroma::hal::linux_cameras {

base::Expected<std::unique_ptr<CaptureDevice>> makeOpenCvCaptureDevice() {
  const auto plugin = opencv_io::api();
  if (!plugin) return base::Error{plugin.error()};
  return std::unique_ptr<CaptureDevice>(plugin.value()->new_v4l2_device());
}

}  // namespace autochroma::hal::linux_cameras
