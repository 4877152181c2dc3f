// The simulator's camera image: one ray per pixel through the lens (a pinhole
// bent by the intrinsics' radial distortion: each pixel's ray is the inverse
// of the distortion model, in a table built once) into the scene, shaded with
// ambient light, lamps with falloff, floor shadows, Phong highlights, textures
// (surface_shading.hpp, shared with the omni renderer), the light's colour and
// the lens shading per channel; then the sensor (sensor_stage.hpp): motion
// blur, shot and read noise, clipping, BT.601 YCbCr (what the ERS-7 delivers)
// and 4:2:2 chroma. The defects are the scene's CameraModel. Every pixel comes
// with the ground truth the robot never sees, for the ray of that (distorted)
// pixel: the colour label and object it shows, and whether it is scored
// (labelled and below the horizon height).
//
// Deterministic: the only randomness is the sensor noise, drawn from the
// caller's generator. Speed (bench/sim_bench.cpp): the floor's lighting is a
// precomputed map, and each frame culls the solids to their bounding boxes in
// the pinhole image, so a pixel tests only the few objects that can cover it.
//
// The light can change between frames (setLighting, a world's lighting
// schedule): the precomputed light is kept per lamp and re-weighted, and the
// light's colour is folded into the per-pixel lens shading table again, so a
// change costs a pass over those tables and frames under a steady light cost
// what they did before.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "base/random.hpp"
#include "hal/camera.hpp"
#include "hal/frame.hpp"
#include "sim/lighting_state.hpp"
#include "sim/scene.hpp"
#include "sim/sensor_stage.hpp"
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

  // Renders `view`; `noise` supplies the sensor noise, `streak` how far the
  // image moved during the exposure (none: a still camera).
  void render(const ViewPose& view, base::Random& noise, RenderedView& out,
              const MotionStreak& streak = {});

  // The streak of a lens that went from `before` to `after` in dt_s, over the
  // camera's exposure time: the head's angular velocity times the shutter,
  // in pixels at the image's centre. None without motion blur.
  MotionStreak streakBetween(const ViewPose& before, const ViewPose& after, double dt_s) const;

  // Frames from now on are rendered under `lighting`, relative to the
  // scene's own light (the one the renderer was built with): lamp
  // intensities, ambient light and the illuminant's colour. All factors 1
  // render exactly what a fresh renderer does; a state equal to the one in
  // force costs nothing.
  void setLighting(const LightingState& lighting);
  const LightingState& lighting() const { return lighting_; }

  // The scene under the lighting in force.
  const Scene& scene() const { return scene_; }
  const hal::CameraIntrinsics& camera() const { return camera_; }

 private:
  struct PixelBox {
    float x0, y0, x1, y1;  // in pinhole pixels, inclusive-exclusive
  };
  void cull(const Vec3& origin, const Vec3& f, const Vec3& l, const Vec3& u);
  void fillShading();

  Scene scene_;  // a copy: small, and the renderer outlives whatever built it
  hal::CameraIntrinsics camera_;
  SurfaceShader shader_;
  float fx_ = 1, fy_ = 1, cx_ = 0, cy_ = 0;
  std::vector<Vec3> rays_;                     // camera-frame ray per pixel (forward, left, up)
  std::vector<float> pinhole_x_, pinhole_y_;   // where each pixel's ray meets the pinhole image
  std::vector<float> row_y0_, row_y1_;         // each row's extent in pinhole y
  std::vector<std::array<float, 3>> lens_;     // lens shading per pixel
  std::vector<std::array<float, 3>> shading_;  // lens shading times illuminant, per pixel
  std::array<float, 3> own_illuminant_{};      // the world's
  LightingState lighting_;
  std::vector<PixelBox> boxes_;  // per solid, this frame
  std::vector<uint8_t> row_solids_;
  std::vector<float> light_, blurred_;  // linear RGB on the sensor, 3 per pixel
};

}  // namespace autochroma::sim
