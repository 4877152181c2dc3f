// What a real camera was asked for and what its driver accepted, setting by
// setting. Drivers adjust silently: a UVC camera rounds the exposure to its
// steps, keeps auto white balance on because it has no manual mode, or gives
// 15 frames a second in the dark. The firmware prints this at start (and
// after every reopen, since a re-plugged camera comes back with its defaults)
// so that a colour map is never learnt under settings nobody chose, and
// telemetry and reports carry it.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "linux/capture_device.hpp"

namespace autochroma::hal::linux_cameras {

struct SettingReading {
  CaptureProperty property = CaptureProperty::kWidth;
  // Both in the robot description's units (exposure in ms, not V4L2's
  // 100 us), so a reader compares them directly.
  double asked = 0.0;
  bool request_taken = false;      // the driver returned success for the set
  std::optional<double> accepted;  // read back; nothing when it has no such control

  // The read-back value is the asked one (to 0.1 %, for drivers' steps).
  bool matches() const;
  // "exposure: asked 10 ms, accepted 10 ms", "... refused, the driver keeps 33.3 ms",
  // "... the driver has no such control".
  std::string text() const;
};

struct CameraSettingsReport {
  std::string device;  // the V4L2 device or the video path
  std::vector<SettingReading> readings;

  const SettingReading* find(CaptureProperty property) const;
  // Every reading matches what was asked.
  bool allAccepted() const;
  // One line per setting, prefixed with the device, for the log.
  std::vector<std::string> lines() const;
};

// A value in the description's units from the device's, and back.
double toDeviceUnits(CaptureProperty property, double value);
double fromDeviceUnits(CaptureProperty property, double value);

}  // namespace autochroma::hal::linux_cameras
