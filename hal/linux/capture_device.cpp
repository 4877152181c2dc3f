#include "linux/capture_device.hpp"

#include <cstdio>

namespace autochroma::hal::linux_cameras {

const char* propertyName(CaptureProperty p) {
  switch (p) {
    case CaptureProperty::kFourcc:
      return "pixel format";
    case CaptureProperty::kConvertRgb:
      return "convert to RGB";
    case CaptureProperty::kWidth:
      return "width";
    case CaptureProperty::kHeight:
      return "height";
    case CaptureProperty::kFrameRate:
      return "frame rate";
    case CaptureProperty::kAutoExposure:
      return "auto exposure";
    case CaptureProperty::kExposure:
      return "exposure";
    case CaptureProperty::kGain:
      return "gain";
    case CaptureProperty::kAutoWhiteBalance:
      return "auto white balance";
    case CaptureProperty::kWhiteBalanceTemperature:
      return "white balance temperature";
  }
  return "?";
}

std::string fourccText(uint32_t code) {
  std::string text;
  for (int i = 0; i < 4; ++i) {
    const auto c = static_cast<char>((code >> (8 * i)) & 0xFF);
    if (c < 0x20 || c > 0x7E) {
      char hex[16];
      std::snprintf(hex, sizeof hex, "0x%08X", code);
      return hex;
    }
    text += c;
  }
  return text;
}

}  // namespace autochroma::hal::linux_cameras
