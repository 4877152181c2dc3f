#include "linux/camera_settings.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace autochroma::hal::linux_cameras {
namespace {

const char* unitOf(CaptureProperty p) {
  switch (p) {
    case CaptureProperty::kWidth:
    case CaptureProperty::kHeight:
      return " px";
    case CaptureProperty::kFrameRate:
      return " Hz";
    case CaptureProperty::kExposure:
      return " ms";
    case CaptureProperty::kWhiteBalanceTemperature:
      return " K";
    default:
      return "";
  }
}

std::string valueText(CaptureProperty p, double v) {
  if (p == CaptureProperty::kFourcc) return fourccText(static_cast<uint32_t>(v));
  if (p == CaptureProperty::kAutoExposure) {
    // V4L2's exposure_auto menu.
    switch (static_cast<int>(v)) {
      case 0:
        return "0 (auto)";
      case 1:
        return "1 (manual)";
      case 2:
        return "2 (shutter priority)";
      case 3:
        return "3 (aperture priority)";
      default:
        break;
    }
  }
  if (p == CaptureProperty::kAutoWhiteBalance || p == CaptureProperty::kConvertRgb)
    return v != 0.0 ? "on" : "off";
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", v);
  return text + std::string(unitOf(p));
}

}  // namespace

bool SettingReading::matches() const {
  if (!accepted) return false;
  switch (property) {
    case CaptureProperty::kExposure:
    case CaptureProperty::kFrameRate:
    case CaptureProperty::kWhiteBalanceTemperature:
      // Values on a scale: a driver's steps may round them a little.
      return std::abs(*accepted - asked) <= 1e-3 * std::max(1.0, std::abs(asked));
    default:
      // Codes, sizes, switches and gains: exactly what was asked.
      return std::llround(*accepted) == std::llround(asked);
  }
}

std::string SettingReading::text() const {
  std::string t = std::string(propertyName(property)) + ": asked " + valueText(property, asked);
  if (!accepted) return t + ", the driver has no such control";
  if (matches()) return t + ", accepted";
  if (!request_taken) return t + ", refused; the driver keeps " + valueText(property, *accepted);
  return t + ", the driver set " + valueText(property, *accepted);
}

const SettingReading* CameraSettingsReport::find(CaptureProperty property) const {
  for (const SettingReading& r : readings) {
    if (r.property == property) return &r;
  }
  return nullptr;
}

bool CameraSettingsReport::allAccepted() const {
  for (const SettingReading& r : readings) {
    if (!r.matches()) return false;
  }
  return true;
}

std::vector<std::string> CameraSettingsReport::lines() const {
  std::vector<std::string> out;
  out.reserve(readings.size());
  for (const SettingReading& r : readings)
    out.push_back(device + ": " + r.text());
  return out;
}

double toDeviceUnits(CaptureProperty property, double value) {
  // V4L2's exposure_time_absolute counts 100 us steps.
  return property == CaptureProperty::kExposure ? value * 10.0 : value;
}

double fromDeviceUnits(CaptureProperty property, double value) {
  return property == CaptureProperty::kExposure ? value / 10.0 : value;
}

}  // namespace autochroma::hal::linux_cameras
