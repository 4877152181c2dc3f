// The camera: frames in YCbCr with timestamp and sequence number, its format and
// intrinsics, and where it looks given the head joints.
#pragma once

#include <cstdint>
#include <optional>

#include "hal/frame.hpp"
#include "hal/pose.hpp"

namespace autochroma::hal {

enum class PixelFormat : uint8_t {
  kYCbCr444 = 0,  // interleaved Y, Cb, Cr bytes, BT.601 full range (hal::Frame)
};

// The ERS-7 lens's radial distortion where a world file says nothing
// (docs/simulator.md: a mild barrel, about 5 px at the image corners).
inline constexpr double kErs7DistortionK1 = -0.08;
inline constexpr double kErs7DistortionK2 = 0.0;

struct CameraIntrinsics {
  PixelFormat format = PixelFormat::kYCbCr444;
  int width_px = 208;  // Aibo ERS-7 defaults
  int height_px = 160;
  double fov_horizontal_rad = 0.99309;  // 56.9 degrees
  double fov_vertical_rad = 0.78889;    // 45.2 degrees
  double frame_rate_hz = 30.0;
  // Radial distortion (Brown-Conrady, hal/lens_distortion.hpp): 0 is a pinhole.
  // A calibration fills them; frames are rectified where they enter the
  // firmware (vision::LensRectifier), so the code downstream sees a pinhole.
  double distortion_k1 = 0.0;
  double distortion_k2 = 0.0;
  // Where the lens's principal point lies from the image centre, in pixels
  // (a calibration's cx, cy; right and down positive). The rectifier moves it
  // to the centre, where the firmware's pinhole has it. 0 in the simulator.
  double principal_dx_px = 0.0;
  double principal_dy_px = 0.0;
};

// Camera pose in the robot frame (x forward, y left, z up), from the head joints.
struct CameraPose {
  double height_m = 0.0;  // above the floor
  double pan_rad = 0.0;   // about z, positive left
  double tilt_rad = 0.0;  // about y, positive up
};

enum class CameraStatus : uint8_t { kOk, kNoFrame, kLost };

class Camera {
 public:
  virtual ~Camera() = default;
  virtual CameraIntrinsics intrinsics() const = 0;
  // The next frame, or nothing with a status saying why. A frame's sequence
  // number increases by one per frame; a gap means frames were lost.
  virtual std::optional<Frame> grab(CameraStatus* status = nullptr) = 0;
  virtual CameraPose pose() const = 0;
};

}  // namespace autochroma::hal
