#include "linux/open_camera.hpp"

#include <numbers>
#include <utility>

#include "linux/opencv_capture_device.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

base::Status checkControls(const robot::Camera& c) {
  const robot::CameraControls& k = c.controls();
  const char* missing = !k.has_exposure_ms()       ? "exposure_ms"
                        : !k.has_gain()            ? "gain"
                        : !k.has_white_balance_k() ? "white_balance_k"
                                                   : nullptr;
  if (missing != nullptr) {
    return base::Error{std::string("camera.controls.") + missing +
                       ": a V4L2 camera must lock exposure, gain and white balance"};
  }
  return base::Ok{};
}

}  // namespace

V4l2CameraConfig v4l2Config(const robot::Camera& c) {
  V4l2CameraConfig v;
  v.device = c.v4l2().device();
  v.width_px = c.width_px();
  v.height_px = c.height_px();
  v.frame_rate_hz = c.frame_rate_hz();
  v.exposure_ms = c.controls().exposure_ms();
  v.gain = c.controls().gain();
  v.white_balance_k = c.controls().white_balance_k();
  v.reopen_initial_ms = c.v4l2().reopen_initial_ms();  // 0: the camera's default
  v.reopen_max_ms = c.v4l2().reopen_max_ms();
  return v;
}

VideoCameraConfig videoConfig(const robot::Camera& c) {
  VideoCameraConfig v;
  v.path = c.video().path();
  v.width_px = c.width_px();
  v.height_px = c.height_px();
  v.frame_rate_hz = c.frame_rate_hz();
  v.pacing = c.video().pacing() == robot::AS_FAST_AS_POSSIBLE ? VideoPacing::kAsFastAsPossible
                                                              : VideoPacing::kRealtime;
  v.loop = c.video().loop();
  return v;
}

CameraMount cameraMount(const robot::Camera& c) {
  return {c.mount().height_m(), c.mount().yaw_deg() * kDegToRad, c.mount().tilt_deg() * kDegToRad};
}

base::Expected<std::unique_ptr<RealCamera>> openCamera(const robot::Camera& description,
                                                       const hal::CameraIntrinsics& intrinsics,
                                                       const hal::Clock& clock,
                                                       CameraOpenOptions options) {
  if (description.pixel_format() != robot::PIXEL_FORMAT_UNSPECIFIED &&
      description.pixel_format() != robot::YUYV) {
    return base::Error{"camera.pixel_format: only YUYV is supported"};
  }
  switch (description.backend_case()) {
    case robot::Camera::kV4L2: {
      if (description.v4l2().device().empty())
        return base::Error{"camera.v4l2.device: must be set"};
      if (base::Status s = checkControls(description); !s) return base::Error{s.error()};
      V4l2CameraConfig config = v4l2Config(description);
      config.range = options.v4l2_range;
      std::unique_ptr<CaptureDevice> device;
      if (options.capture_device) {
        device = options.capture_device();
      } else {
        auto made = makeOpenCvCaptureDevice();
        if (!made) return base::Error{"camera.v4l2: " + made.error()};
        device = std::move(made).value();
      }
      auto camera =
          V4l2Camera::open(config, intrinsics, cameraMount(description), clock, std::move(device),
                           std::move(options.head), std::move(options.log));
      if (!camera) return base::Error{camera.error()};
      return std::unique_ptr<RealCamera>(std::move(camera).value());
    }
    case robot::Camera::kVideo: {
      auto camera = VideoCamera::open(videoConfig(description), intrinsics,
                                      cameraMount(description), clock, std::move(options.sleep),
                                      std::move(options.head), std::move(options.log));
      if (!camera) return base::Error{camera.error()};
      return std::unique_ptr<RealCamera>(std::move(camera).value());
    }
    case robot::Camera::kSim:
      return base::Error{
          "camera.sim: the simulator's camera is built from the world file (hal/sim), not "
          "opened as a device"};
    case robot::Camera::BACKEND_NOT_SET:
      break;
  }
  return base::Error{"camera: needs a backend: sim, v4l2 or video"};
}

}  // namespace autochroma::hal::linux_cameras
