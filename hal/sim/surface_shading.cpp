#include "sim/surface_shading.hpp"

#include <cmath>

#include "sim/texture.hpp"

namespace autochroma::sim {

uint8_t floorPatchAt(const Scene& scene, float x, float y) {
  for (size_t i = 0; i < scene.patches.size(); ++i) {
    const FloorPatch& p = scene.patches[i];
    const float dx = x - p.cx;
    const float dy = y - p.cy;
    const float lx = p.cos_yaw * dx + p.sin_yaw * dy;
    const float ly = -p.sin_yaw * dx + p.cos_yaw * dy;
    if (std::abs(lx) <= p.half_x && std::abs(ly) <= p.half_y) return static_cast<uint8_t>(i);
  }
  return kNoPatch;
}

SurfaceShader::SurfaceShader(const Scene& scene, float light_map_cell_m)
    : floor_light_(scene, light_map_cell_m), solid_light_(scene), own_ambient_(scene.ambient) {
  lobes_.reserve(scene.materials.size());
  for (const Material& m : scene.materials)
    lobes_.emplace_back(m.specular > 0 ? SpecularLobe(m.shininess) : SpecularLobe());
  own_intensity_.reserve(scene.lamps.size());
  for (const Lamp& lamp : scene.lamps)
    own_intensity_.push_back(lamp.intensity);
}

void SurfaceShader::relight(Scene& scene, const LightingState& lighting) {
  for (size_t i = 0; i < scene.lamps.size() && i < own_intensity_.size(); ++i)
    scene.lamps[i].intensity = own_intensity_[i] * lighting.lamp(i);
  scene.ambient = own_ambient_ * lighting.ambient;
  floor_light_.relight(lighting);
  solid_light_.relight(lighting);
}

SurfacePoint SurfaceShader::shade(const Scene& scene, const RayEnd& end, Vec3 p) {
  SurfacePoint s;
  s.material = &scene.materials[kRoomMaterial];
  switch (end.kind) {
    case SurfaceKind::kFloor: {
      const uint8_t patch = floorPatchAt(scene, p.x, p.y);
      s.material = &scene.materials[kFloorMaterial];
      if (patch != kNoPatch) {
        const FloorPatch& fp = scene.patches[patch];
        s.material = &scene.materials[fp.material];
        s.label = fp.label;
        s.object = fp.object;
      }
      s.irradiance = floor_light_.at(p.x, p.y);
      s.albedo = albedoAt(*s.material, p.x, p.y);
      break;
    }
    case SurfaceKind::kSolid: {
      const Solid& solid = scene.solids[static_cast<size_t>(end.solid)];
      s.material = &scene.materials[solid.material];
      s.label = solid.label;
      s.object = solid.object;
      s.irradiance = solid_light_.at(scene, end.solid, p, end.normal, 2);
      s.albedo = albedoAt(*s.material, p.x + p.y, p.z);
      break;
    }
    case SurfaceKind::kRoom:
      s.irradiance = irradiance(scene, p, end.normal, 1);
      s.albedo = albedoAt(*s.material, p.x + p.y, p.z);
      break;
  }
  return s;
}

float SurfaceShader::highlight(const Scene& scene, const SurfacePoint& surface, Vec3 p, Vec3 normal,
                               Vec3 to_eye) const {
  const auto material = static_cast<size_t>(surface.material - scene.materials.data());
  return specularHighlight(scene, *surface.material, lobes_[material], p, normal, to_eye);
}

}  // namespace autochroma::sim
