// The simulator's camera image: one ray per pixel through a pinhole camera
// into the scene, shaded with ambient light, lamps with falloff, floor shadows,
// Phong highlights, textures (surface_shading.hpp, shared with the omni
// renderer) and vignetting, then sensor noise, and encoded as YCbCr (BT.601,
// what the ERS-7 delivers; pixel_encoding.hpp). Every pixel comes with the ground
// truth the robot never sees: the colour label and object it shows, and whether
// it is scored (labelled and below the horizon height).
//
// Deterministic: the only randomness is the sensor noise, drawn from the
// caller's generator. Speed (bench/sim_bench.cpp): the floor's lighting is a
// precomputed map, and each frame culls the solids to their image bounding
// boxes, so a pixel tests only the few objects that can cover it.
#pragma once

#include <cstdint>
#include <vector>

#include "base/random.hpp"
#include "hal/camera.hpp"
#include "hal/frame.hpp"
#include "sim/scene.hpp"
#include "sim/surface_shading.hpp"

namespace autochroma::sim {

// Where the lens is and where it looks, in the world frame.
struct ViewPose {
  double x_m = 0.0;
  double y_m = 0.0;
  double z_m = 0.18;      // lens height
  double yaw_rad = 0.0;   // robot heading plus head pan
  double tilt_rad = 0.0;  // positive up
};

struct RenderedView {
  hal::Frame frame;
  std::vector<uint8_t> truth;   // colour index per pixel, or kNoLabel
  std::vector<uint8_t> object;  // object index per pixel, or kNoObject
  std::vector<uint8_t> scored;  // 1: counts toward segmentation accuracy
};

class Renderer {
 public:
  Renderer(const Scene& scene, const hal::CameraIntrinsics& camera, float light_map_cell_m = 0.04F);

  // Renders `view`; `noise` supplies the sensor noise (pass a generator with
  // noise_sigma 0 in the scene for a clean image).
  void render(const ViewPose& view, base::Random& noise, RenderedView& out);

  const Scene& scene() const { return scene_; }
  const hal::CameraIntrinsics& camera() const { return camera_; }

 private:
  struct PixelBox {
    int x0, y0, x1, y1;  // inclusive-exclusive
  };
  void cull(const Vec3& origin, const Vec3& f, const Vec3& l, const Vec3& u);

  Scene scene_;  // a copy: small, and the renderer outlives whatever built it
  hal::CameraIntrinsics camera_;
  SurfaceShader shader_;
  float fx_ = 1, fy_ = 1, cx_ = 0, cy_ = 0;
  std::vector<Vec3> rays_;       // camera-frame ray per pixel (forward, left, up)
  std::vector<float> vignette_;  // brightness factor per pixel
  std::vector<PixelBox> boxes_;  // per solid, this frame
  std::vector<uint8_t> row_solids_;
};

}  // namespace autochroma::sim
