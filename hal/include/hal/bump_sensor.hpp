// A contact bumper round the body, as on a P2DX's bumper ring: it says that
// the body is touching something and roughly where. A robot with no better
// sensing (no laser, no model of what the camera sees) finds walls with it.
#pragma once

#include <cstdint>

namespace autochroma::hal {

struct BumpReading {
  bool pressed = false;      // the body touched something since the last read
  double bearing_rad = 0.0;  // where, robot frame (0 ahead, + to the left), while pressed
  uint32_t presses = 0;      // contacts begun since the sensor started
};

class BumpSensor {
 public:
  virtual ~BumpSensor() = default;
  virtual BumpReading read() = 0;
};

}  // namespace autochroma::hal
