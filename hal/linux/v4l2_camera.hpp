// A USB (UVC) camera through V4L2, by way of OpenCV's videoio (the
// CaptureDevice seam): YUYV frames converted to YCbCr 4:4:4 full range
// (yuyv.hpp), with exposure, gain and white balance locked.
//
// Open: the device must deliver YUYV at the asked size with OpenCV's RGB
// conversion off, or open fails naming the field. The controls are set with
// the auto modes off (V4L2's exposure_auto = 1, manual; white balance auto
// off) and every setting is read back: what the driver accepted is
// settings(), logged line by line. A refused control is not fatal (some
// cameras have no white-balance temperature), but it is logged.
//
// Unplug: a failed read (or a closed device) is kLost. The camera releases the
// device and tries to open it again reopen_initial_ms later, then twice as
// long after each failure, up to reopen_max_ms, timed by the injected clock.
// grab() never sleeps: between attempts it returns kLost at once, so the
// loop goes on (and can say so). A reopen sets the format and the controls
// again, since a re-plugged camera comes back with its defaults (auto
// exposure on). The frames missed while lost show as a gap in the sequence
// numbers, one per frame period of the outage (at least one).
//
// Timestamps are the injected clock's when the read returns, not the
// driver's buffer time (OpenCV gives it only in milliseconds, and on another
// clock than the one the firmware runs on).
#pragma once

#include <memory>
#include <string>

#include "base/expected.hpp"
#include "hal/clock.hpp"
#include "linux/capture_device.hpp"
#include "linux/real_camera.hpp"
#include "linux/yuyv.hpp"

namespace autochroma::hal::linux_cameras {

struct V4l2CameraConfig {
  std::string device;  // /dev/video0, /dev/v4l/by-id/...
  int width_px = 640;
  int height_px = 480;
  double frame_rate_hz = 30.0;
  double exposure_ms = 10.0;
  int gain = 0;
  int white_balance_k = 4000;
  int reopen_initial_ms = 100;
  int reopen_max_ms = 5000;
  YuvRange range = YuvRange::kLimited;
};

class V4l2Camera final : public RealCamera {
 public:
  // Fails with one line naming the field when the device cannot be opened or
  // refuses the format. `log` receives the settings report; empty: stderr.
  static base::Expected<std::unique_ptr<V4l2Camera>> open(const V4l2CameraConfig& config,
                                                          const hal::CameraIntrinsics& intrinsics,
                                                          const CameraMount& mount,
                                                          const hal::Clock& clock,
                                                          std::unique_ptr<CaptureDevice> device,
                                                          HeadReader head = {}, CameraLog log = {});

  hal::CameraIntrinsics intrinsics() const override { return intrinsics_; }
  std::optional<hal::Frame> grab(hal::CameraStatus* status = nullptr) override;
  hal::CameraPose pose() const override { return mountedPose(mount_, head_); }
  CameraSettingsReport settings() const override { return settings_; }
  CameraHealth health() const override { return health_; }

  // When the next reopen is tried (the clock's time); meaningful while lost.
  int64_t nextReopenUs() const { return next_reopen_us_; }

 private:
  V4l2Camera(const V4l2CameraConfig& config, const hal::CameraIntrinsics& intrinsics,
             const CameraMount& mount, const hal::Clock& clock,
             std::unique_ptr<CaptureDevice> device, HeadReader head, CameraLog log);

  // Opens the device and sets format and controls; the error names the field.
  base::Status configure();
  void markLost(int64_t now_us, const std::string& why);
  bool tryReopen(int64_t now_us);
  std::optional<hal::Frame> lost(hal::CameraStatus* status);

  V4l2CameraConfig config_;
  hal::CameraIntrinsics intrinsics_;
  CameraMount mount_;
  const hal::Clock& clock_;
  std::unique_ptr<CaptureDevice> device_;
  HeadReader head_;
  CameraLog log_;

  CameraSettingsReport settings_;
  CameraHealth health_;
  uint32_t next_sequence_ = 0;
  int64_t lost_at_us_ = 0;
  int64_t next_reopen_us_ = 0;
  int64_t reopen_delay_us_ = 0;
  bool just_reopened_ = false;  // no frame read since the last reopen
};

}  // namespace autochroma::hal::linux_cameras
