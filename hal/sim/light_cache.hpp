// Per-pixel lighting that does not depend on the camera, computed once.
//
// SpecularLobe: x^shininess for the cosines that matter (0.5 to 1), as a
// table with linear interpolation. std::pow per lamp per glossy pixel was a
// quarter of a corridor frame.
//
// SolidLightCache: the irradiance of large boxes (a corridor's walls, goals)
// depends only on the point and the face, not on the camera, so it is kept on
// a grid over each face and filled the first time a cell is seen. Small
// objects are lit per pixel as before: their faces span few cells, and their
// shading is what colour learning must cope with. Each node keeps every
// lamp's share as well as their sum, so that a change of the light
// (relight) re-weights the nodes already filled instead of emptying them.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/lighting_state.hpp"
#include "sim/ray.hpp"
#include "sim/scene.hpp"

namespace autochroma::sim {

class SpecularLobe {
 public:
  SpecularLobe() = default;
  explicit SpecularLobe(float shininess);
  // c^shininess for c in [0.5, 1]; 0 below 0.5 (under 1e-4 for shininess >= 14).
  float operator()(float c) const;

 private:
  static constexpr int kSteps = 1024;
  std::vector<float> table_;  // kSteps + 1 values over [0.5, 1]
};

class SolidLightCache {
 public:
  SolidLightCache() = default;
  // Caches boxes whose largest face side is at least min_side_m, every cell_m,
  // lit by the scene's lamps and ambient light as they are now (the world's own).
  SolidLightCache(const Scene& scene, float cell_m = 0.05F, float min_side_m = 0.5F);

  // Irradiance at p on solid `index` (normal n), with `samples` per tube: from
  // the cache when the solid has one, else computed here from `scene`'s lamps
  // (which the caller relights along with this cache).
  float at(const Scene& scene, int index, Vec3 p, Vec3 n, int samples);

  // The cache under `lighting`, relative to the light it was built with. All
  // factors 1 give the sums it had, bit for bit.
  void relight(const LightingState& lighting);

  bool cached(int index) const {
    return static_cast<size_t>(index) < faces_.size() &&
           !faces_[static_cast<size_t>(index)].empty();
  }

 private:
  struct Face {
    int nu = 0, nv = 0;
    std::vector<float> e;      // per node the sum under the light in force; NaN until computed
    std::vector<float> parts;  // per node each lamp's share at its own intensity
  };
  float combine(const float* parts) const;

  float cell_m_ = 0.05F;
  float inv_cell_ = 20.0F;
  std::vector<std::vector<Face>> faces_;  // per solid: 6 faces (-x, +x, -y, +y, -z, +z), or none
  // The light the shares are computed with (the scene's at construction),
  // and the factors on it in force.
  std::vector<Lamp> lamps_;
  float ambient_ = 0.0F;
  LightingState lighting_;
};

}  // namespace autochroma::sim
