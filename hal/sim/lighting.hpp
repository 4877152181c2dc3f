// Illumination for the simulator: ambient light plus point and tube lamps.
//
// A lamp of intensity I gives a surface at distance d, lit at incidence angle
// a, the irradiance I cos(a) (1 + 1/f^2) / (1 + d^2/f^2): the inverse square law
// far away, bounded close up, and exactly I one metre straight below the lamp.
// A tube (fluorescent) lamp is the sum of point lamps spread along its length.
//
// The floor's irradiance, with the shadows objects cast, does not depend on the
// camera, so it is computed once per world into a grid (FloorLightMap) that the
// renderer reads with bilinear interpolation. It is linear in the lamps'
// intensities, so the map keeps one grid per lamp and a lighting state
// (lighting_state.hpp) re-weights them into the grid the renderer reads. Objects are lit per pixel
// without shadows: they are small, and their own shading carries the highlights and dark sides that
// make colour learning hard.
#pragma once

#include <vector>

#include "sim/lighting_state.hpp"
#include "sim/ray.hpp"
#include "sim/scene.hpp"

namespace autochroma::sim {

// Irradiance from one lamp at p with unit normal n; `samples` points along a
// tube (ignored for a point lamp). No shadows.
float lampIrradiance(const Lamp& lamp, Vec3 p, Vec3 n, int samples);

// Sum over the lamps, plus ambient. No shadows.
float irradiance(const Scene& scene, Vec3 p, Vec3 n, int samples);

// Phong highlights of every lamp at p seen from `to_eye` (unit), in 8-bit
// units before the material's albedo: specular * 255 * I * max(0, r.l)^shininess.
float specularHighlight(const Scene& scene, const Material& m, Vec3 p, Vec3 n, Vec3 to_eye);
// The same with the material's lobe from a table (light_cache.hpp).
class SpecularLobe;
float specularHighlight(const Scene& scene, const Material& m, const SpecularLobe& lobe, Vec3 p,
                        Vec3 n, Vec3 to_eye);

class FloorLightMap {
 public:
  FloorLightMap() = default;
  // Irradiance of the floor over the room, every cell_m, with shadows of the
  // solids from the lamps that cast them, under the scene's own light.
  FloorLightMap(const Scene& scene, float cell_m);

  float at(float x, float y) const;
  int width() const { return nx_; }
  int height() const { return ny_; }

  // The map under `lighting`, relative to the scene it was built from:
  // ambient * lighting.ambient + sum_i lighting.lamp(i) * E_i. All factors 1
  // give the scene's own map, bit for bit.
  void relight(const LightingState& lighting);

 private:
  float x0_ = 0, y0_ = 0, inv_cell_ = 1;
  int nx_ = 0, ny_ = 0;
  float ambient_ = 0;
  std::vector<float> lamp_e_;  // per lamp a grid of its irradiance, lamp-major
  std::vector<float> e_;       // the sum under the lighting in force
};

}  // namespace autochroma::sim
