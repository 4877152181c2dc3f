// A catadioptric omnidirectional camera: an orthographic camera looking up at a
// parabolic mirror (Nayar's model, seed 001 section 2.1.1), mounted on a
// wheeled robot and giving a 360-degree view of the ground around it.
//
// Image convention (shared by the simulator and the firmware's bird-eye view):
// the image shows the world as seen from above, not mirrored. The robot's
// forward direction (x) points up the image and its left (y) points left, so a
// direction at azimuth phi (counter-clockwise from forward) and at angle theta
// from the downward vertical lands at
//   r = h * sin(theta) / (1 + cos(theta))   (= h * tan(theta / 2), eqs. 2-3)
//   u = center_x - r * sin(phi),  v = center_y - r * cos(phi).
// h is the radius of the 90-degree incidence circle: the horizon. The mirror's
// rim bounds what is seen; the robot's own top fills the centre and is masked.
// Coordinates are continuous, with pixel (i, j)'s centre at (i + 0.5, j + 0.5)
// as in the pinhole renderer: the default centre (200, 200) is the corner the
// four middle pixels of the 400x400 image share.
#pragma once

#include <cstdint>
#include <optional>

#include "hal/frame.hpp"

namespace autochroma::hal {

struct OmniIntrinsics {
  int width_px = 400;
  int height_px = 400;
  double center_x_px = 200.0;
  double center_y_px = 200.0;
  double horizon_radius_px = 150.0;   // h: where rays leave horizontally
  double rim_radius_px = 195.0;       // beyond: the mirror's edge, no image
  double body_mask_radius_px = 40.0;  // inside: the robot itself, never floor
  double viewpoint_height_m = 0.80;   // the mirror's effective viewpoint above the floor
  double frame_rate_hz = 10.0;
};

class OmniCamera {
 public:
  virtual ~OmniCamera() = default;
  virtual OmniIntrinsics intrinsics() const = 0;
  // The next frame (YCbCr, hal::Frame), or nothing when none is ready.
  virtual std::optional<Frame> grab() = 0;
};

}  // namespace autochroma::hal
