// What the real cameras (V4L2, and a video played as one) share beyond
// hal::Camera: where the camera sits, what its device accepted, and how it
// has fared, for the log at start, telemetry and reports.
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "hal/camera.hpp"
#include "hal/joints.hpp"
#include "linux/camera_settings.hpp"

namespace autochroma::hal::linux_cameras {

// The camera on the robot with the head at zero (robot.proto's Mount). x_m
// and y_m have no place in hal::CameraPose, which the firmware's pinhole
// geometry takes from the robot's origin; they are not used here.
struct CameraMount {
  double height_m = 0.0;
  double yaw_rad = 0.0;   // about z, positive left
  double tilt_rad = 0.0;  // about y, positive up
};

// The head's current angles, read when the firmware asks for the camera's
// pose. Empty: the camera is fixed to the body (the head at zero).
using HeadReader = std::function<hal::HeadAngles()>;

// The mount plus the head: a pan/tilt head turns the camera about its own
// axes, so the angles add.
inline hal::CameraPose mountedPose(const CameraMount& mount, const HeadReader& head) {
  const hal::HeadAngles h = head ? head() : hal::HeadAngles{};
  return {mount.height_m, mount.yaw_rad + h.pan_rad, mount.tilt_rad + h.tilt_rad};
}

// Where a camera's lines go (the settings report at open and at each reopen,
// a loss, a reopen). Empty: stderr.
using CameraLog = std::function<void(const std::string& line)>;
void logLine(const CameraLog& log, const std::string& line);

struct CameraHealth {
  uint64_t frames = 0;           // delivered
  uint32_t dropped = 0;          // read but not delivered (a bad buffer or file)
  uint32_t losses = 0;           // times the device was lost (unplug, end of video)
  uint32_t reopen_attempts = 0;  // V4L2: tries to open it again
  uint32_t reopens = 0;          // ... that succeeded
  bool lost = false;             // lost now
  std::string last_problem;      // why, the last time something went wrong
};

class RealCamera : public hal::Camera {
 public:
  virtual CameraSettingsReport settings() const = 0;
  virtual CameraHealth health() const = 0;
};

}  // namespace autochroma::hal::linux_cameras
