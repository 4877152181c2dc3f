// The simulated catadioptric omnidirectional camera of seed 001 (Nayar's
// parabolic mirror, hal/include/hal/omni_camera.hpp for the image
// convention). One ray per pixel from the mirror's effective viewpoint, the
// robot's centre at viewpoint_height_m: a pixel at distance r from the image
// centre sees at theta = 2 atan(r / h) from the downward vertical, at the
// azimuth phi the convention gives it; pixels beyond the rim are black.
//
// Shading is the pinhole renderer's, from the same code (surface_shading.hpp,
// pixel_encoding.hpp): ambient, lamps with falloff, the floor's light map
// with shadows, walls' cached irradiance, Phong highlights, textures (PALETTE
// too), exposure, the illuminant's colour (sim.illuminant_gain times a
// lighting schedule's factors, on all the light as the pinhole renderer
// applies it), sensor noise, YCbCr, and the relighting when the light
// changes (setLighting). No vignetting. The robot's own top fills the
// centre: a P2DX-red plate (a disc of the body's radius at its height) with
// the camera's dark post in the middle.
//
// Every pixel comes with its ground truth (OmniClass): free floor, obstacle
// (anything that is not floor: walls, solids, the room), the robot's body, or
// nothing (beyond the rim).
//
// Image coordinates are continuous: pixel (i, j) covers [i, i+1) x [j, j+1)
// and is sampled at its centre (i + 0.5, j + 0.5).
//
// Speed: each frame sorts the solids by their distance from the viewpoint and
// lists them per 0.5-degree azimuth sector they cover; a ray tests only its
// sector's list, nearest first, and stops at the first solid farther than
// what it already hit (bench/sim_bench.cpp: BM_OmniRender).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "base/random.hpp"
#include "hal/clock.hpp"
#include "hal/frame.hpp"
#include "hal/omni_camera.hpp"
#include "hal/pose.hpp"
#include "sim/lighting_schedule.hpp"
#include "sim/lighting_state.hpp"
#include "sim/scene.hpp"
#include "sim/surface_shading.hpp"
#include "sim/wheeled_robot.hpp"

namespace autochroma::sim {

enum class OmniClass : uint8_t { kNone = 0, kFloor = 1, kObstacle = 2, kBody = 3 };

// The robot's top as the camera sees it.
struct OmniBody {
  double radius_m = 0.25;  // a disc centred under the mirror
  double height_m = 0.25;
  double post_radius_m = 0.04;                     // the camera's post, in the middle
  std::array<float, 3> plate_albedo{175, 30, 28};  // P2DX red
  std::array<float, 3> post_albedo{32, 32, 36};
};

OmniBody omniBody(const WheeledParams& params);

struct OmniView {
  hal::Frame frame;
  std::vector<uint8_t> truth;   // OmniClass per pixel, row-major
  std::vector<uint8_t> object;  // object index per pixel, or kNoObject
  OmniClass at(int u, int v) const {
    return static_cast<OmniClass>(truth[static_cast<size_t>(v) * frame.width_px + u]);
  }
};

struct OmniPixel {
  double u_px = 0.0;
  double v_px = 0.0;
};

// Where a point at (x, y) in the robot's frame and z above the floor appears,
// from the mirror's geometry (eqs. 1-3 of seed 001): the ray from the point to
// the viewpoint meets the parabola rho = h / (1 + cos(theta)) at radius
// rho sin(theta), in continuous image coordinates. Not clipped to the rim.
OmniPixel projectPoint(const hal::OmniIntrinsics& omni, double x_m, double y_m, double z_m);
inline OmniPixel projectGround(const hal::OmniIntrinsics& omni, double x_m, double y_m) {
  return projectPoint(omni, x_m, y_m, 0.0);
}

class OmniRenderer {
 public:
  OmniRenderer(const Scene& scene, const hal::OmniIntrinsics& omni, const OmniBody& body = {},
               float light_map_cell_m = 0.04F);

  // Renders the view of a robot at `robot`; `noise` supplies the sensor noise.
  void render(const hal::Pose2D& robot, base::Random& noise, OmniView& out);

  // Frames from now on are rendered under `lighting`'s lamp, ambient and
  // illuminant factors, relative to the scene's own light
  // (Renderer::setLighting). Under a white light (every channel's factor 1
  // on the world's own white) a frame is bit for bit what it was before the
  // renderer had an illuminant.
  void setLighting(const LightingState& lighting);
  const LightingState& lighting() const { return lighting_; }

  // Where a floor point (robot frame) appears.
  OmniPixel projectGround(double x_robot_m, double y_robot_m) const {
    return sim::projectGround(omni_, x_robot_m, y_robot_m);
  }
  const hal::OmniIntrinsics& intrinsics() const { return omni_; }
  const OmniBody& body() const { return body_; }
  const Scene& scene() const { return scene_; }

 private:
  enum class PixelKind : uint8_t { kOutside, kPlate, kPost, kScene };
  struct Ray {
    float x, y, z;     // unit direction, robot frame (forward, left, up)
    float horizontal;  // sqrt(x^2 + y^2)
    uint16_t sector;   // robot-frame azimuth sector
    PixelKind kind;
  };
  void cull(float ox, float oy, float yaw);

  static constexpr int kSectors = 720;
  Scene scene_;
  hal::OmniIntrinsics omni_;
  OmniBody body_;
  SurfaceShader shader_;
  LightingState lighting_;
  std::array<float, 3> own_illuminant_{};  // the world's sim.illuminant_gain
  std::array<float, 3> illuminant_{};      // the light's colour now: own times lighting_'s
  std::vector<Ray> rays_;
  // This frame's culling: per solid its nearest horizontal distance, and per
  // sector the solids covering it, nearest first (begin/end into items).
  std::vector<float> near_;
  std::vector<uint16_t> order_;
  std::vector<std::array<int, 2>> spans_;  // per solid: first and last sector, robot frame
  std::vector<uint32_t> sector_begin_;
  std::vector<uint32_t> fill_;
  std::vector<uint16_t> sector_items_;
};

// hal::OmniCamera over the renderer, on the wheeled robot's true pose. A frame
// is ready every 1 / frame_rate_hz of the clock (the first grab always has
// one), stamped with the clock and numbered. With a lighting schedule, each
// frame is rendered under the light in force at the clock's time.
class SimOmniCamera final : public hal::OmniCamera {
 public:
  SimOmniCamera(OmniRenderer& renderer, const WheeledRobot& robot, const hal::Clock& clock,
                uint64_t seed, const LightingSchedule* schedule = nullptr);

  hal::OmniIntrinsics intrinsics() const override { return renderer_.intrinsics(); }
  std::optional<hal::Frame> grab() override;

  // The ground truth of the last frame grabbed.
  const OmniView& lastView() const { return view_; }
  // Frames from now on are never ready (a dropout); false restores them.
  void setFailure(bool failed) { failed_ = failed; }

 private:
  OmniRenderer& renderer_;
  const WheeledRobot& robot_;
  const hal::Clock& clock_;
  base::Random noise_;
  const LightingSchedule* schedule_;
  OmniView view_;
  uint32_t sequence_ = 0;
  int64_t next_us_ = 0;
  bool started_ = false;
  bool failed_ = false;
};

}  // namespace autochroma::sim
