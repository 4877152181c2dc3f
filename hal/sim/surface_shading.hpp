// What a camera ray meets and how that surface looks, shared by the pinhole
// renderer (renderer.hpp) and the omnidirectional one (omni_renderer.hpp).
// Each renderer casts its own rays and culls the solids its own way; both
// close a ray with the room and the floor here, and shade the point it ends
// on here: ambient, lamps with falloff, the floor's light map with shadows,
// walls' cached irradiance, textures (PALETTE too) and Phong highlights.
// Both relight here too, when the light changes (lighting_state.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "sim/light_cache.hpp"
#include "sim/lighting.hpp"
#include "sim/lighting_state.hpp"
#include "sim/ray.hpp"
#include "sim/scene.hpp"

namespace autochroma::sim {

enum class SurfaceKind : uint8_t { kRoom, kFloor, kSolid };

// Where a ray ends: at t along it, on a surface with that (unit) normal.
struct RayEnd {
  float t = 1e9F;
  Vec3 normal{0, 0, -1};
  SurfaceKind kind = SurfaceKind::kRoom;
  int solid = -1;  // index into scene.solids when kind is kSolid
};

// The room's walls and ceiling, and the floor, close every ray from `o`
// (inside the room) along `d`; the caller then lets nearer solids cut it short.
// Inline: once per pixel.
inline RayEnd closeInRoom(const Scene& scene, Vec3 o, Vec3 d) {
  RayEnd end;
  if (d.x > 0) {
    end.t = (scene.room_x_max - o.x) / d.x;
    end.normal = {-1, 0, 0};
  } else if (d.x < 0) {
    end.t = (scene.room_x_min - o.x) / d.x;
    end.normal = {1, 0, 0};
  }
  if (d.y > 0 && (scene.room_y_max - o.y) / d.y < end.t) {
    end.t = (scene.room_y_max - o.y) / d.y;
    end.normal = {0, -1, 0};
  } else if (d.y < 0 && (scene.room_y_min - o.y) / d.y < end.t) {
    end.t = (scene.room_y_min - o.y) / d.y;
    end.normal = {0, 1, 0};
  }
  if (d.z > 0 && (scene.room_height_m - o.z) / d.z < end.t) {
    end.t = (scene.room_height_m - o.z) / d.z;
    end.normal = {0, 0, -1};
  }
  if (d.z < 0 && -o.z / d.z < end.t) {
    end.t = -o.z / d.z;
    end.kind = SurfaceKind::kFloor;
    end.normal = {0, 0, 1};
  }
  return end;
}

inline constexpr uint8_t kNoPatch = 0xFF;

// The first of scene.patches covering floor point (x, y), or kNoPatch.
uint8_t floorPatchAt(const Scene& scene, float x, float y);

// The surface at a ray's end, before the camera: its material, the light on
// it, its albedo there, and its ground truth (kNoLabel and kNoObject for the
// bare floor and the room).
struct SurfacePoint {
  const Material* material = nullptr;
  float irradiance = 0;
  std::array<float, 3> albedo{};
  uint8_t label = kNoLabel;
  uint8_t object = kNoObject;
  bool glossy() const { return material->specular > 0; }
};

// The per-world lighting both renderers shade with. Takes the scene per call
// rather than keeping a reference, so the renderer that owns the scene and
// this may be moved.
class SurfaceShader {
 public:
  // Under `scene`'s light, which is the world's own: the factors of relight
  // are relative to it.
  SurfaceShader(const Scene& scene, float light_map_cell_m);

  // Puts `scene` (the one this was built from: the renderer's copy) under
  // `lighting`: its lamps' intensities and ambient light become the world's
  // times the factors, which is what the objects' per-pixel light and the
  // highlights read, and the floor's map and the walls' cache re-weight
  // their per-lamp light to match. The illuminant is the renderer's.
  void relight(Scene& scene, const LightingState& lighting);

  // The surface `end` reaches, at p = o + end.t d.
  SurfacePoint shade(const Scene& scene, const RayEnd& end, Vec3 p);
  // The Phong highlights at p on a glossy surface seen from `to_eye` (unit),
  // in 8-bit units (lighting.hpp).
  float highlight(const Scene& scene, const SurfacePoint& surface, Vec3 p, Vec3 normal,
                  Vec3 to_eye) const;

 private:
  FloorLightMap floor_light_;
  SolidLightCache solid_light_;
  std::vector<SpecularLobe> lobes_;   // per material
  std::vector<float> own_intensity_;  // per lamp, the world's
  float own_ambient_ = 0.0F;
};

}  // namespace autochroma::sim
