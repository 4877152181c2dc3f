#include "sim/lighting.hpp"

#include <algorithm>
#include <cmath>

#include "sim/light_cache.hpp"

namespace autochroma::sim {
namespace {

float pointIrradiance(Vec3 lamp, float intensity, float falloff, Vec3 p, Vec3 n) {
  const Vec3 v = lamp - p;
  const float d2 = dot(v, v);
  const float cos_d = dot(n, v);  // cos(a) * d
  if (cos_d <= 0) return 0;
  const float inv_f2 = 1.0F / (falloff * falloff);
  return intensity * (cos_d / std::sqrt(d2)) * (1.0F + inv_f2) / (1.0F + d2 * inv_f2);
}

// Where sample i of `samples` sits along a lamp.
Vec3 samplePoint(const Lamp& lamp, int i, int samples) {
  const Vec3 c{lamp.position[0], lamp.position[1], lamp.position[2]};
  if (lamp.half_length <= 0 || samples <= 1) return c;
  const float u = (static_cast<float>(i) + 0.5F) / static_cast<float>(samples) * 2.0F - 1.0F;
  return {c.x + u * lamp.half_length, c.y, c.z};
}

}  // namespace

float lampIrradiance(const Lamp& lamp, Vec3 p, Vec3 n, int samples) {
  const int k = lamp.half_length > 0 ? std::max(samples, 1) : 1;
  float e = 0;
  for (int i = 0; i < k; ++i)
    e += pointIrradiance(samplePoint(lamp, i, k), lamp.intensity, lamp.falloff_m, p, n);
  return e / static_cast<float>(k);
}

float irradiance(const Scene& scene, Vec3 p, Vec3 n, int samples) {
  float e = scene.ambient;
  for (const Lamp& lamp : scene.lamps)
    e += lampIrradiance(lamp, p, n, samples);
  return e;
}

float specularHighlight(const Scene& scene, const Material& m, Vec3 p, Vec3 n, Vec3 to_eye) {
  if (m.specular <= 0) return 0;
  const Vec3 r = 2.0F * dot(n, to_eye) * n - to_eye;  // the mirror direction
  float s = 0;
  for (const Lamp& lamp : scene.lamps) {
    Vec3 l{lamp.position[0], lamp.position[1], lamp.position[2]};
    if (lamp.half_length > 0 && r.z > 1e-6F) {
      // The point of the tube nearest where the mirror ray reaches its height.
      const float t = (l.z - p.z) / r.z;
      l.x = std::clamp(p.x + t * r.x, l.x - lamp.half_length, l.x + lamp.half_length);
    }
    const float c = dot(r, normalized(l - p));
    // Below 0.5 the lobe of any useful shininess is already under 1e-4.
    if (c > 0.5F) s += lamp.intensity * std::pow(c, m.shininess);
  }
  return m.specular * 255.0F * s;
}

float specularHighlight(const Scene& scene, const Material& m, const SpecularLobe& lobe, Vec3 p,
                        Vec3 n, Vec3 to_eye) {
  if (m.specular <= 0) return 0;
  const Vec3 r = 2.0F * dot(n, to_eye) * n - to_eye;
  float s = 0;
  for (const Lamp& lamp : scene.lamps) {
    Vec3 l{lamp.position[0], lamp.position[1], lamp.position[2]};
    if (lamp.half_length > 0 && r.z > 1e-6F) {
      const float t = (l.z - p.z) / r.z;
      l.x = std::clamp(p.x + t * r.x, l.x - lamp.half_length, l.x + lamp.half_length);
    }
    // The lobe is 0 below a cosine of 0.5: most lamps are rejected without a
    // square root, by comparing squares.
    const Vec3 v = l - p;
    const float rv = dot(r, v);
    const float v2 = dot(v, v);
    if (rv <= 0 || rv * rv <= 0.25F * v2) continue;
    s += lamp.intensity * lobe(rv / std::sqrt(v2));
  }
  return m.specular * 255.0F * s;
}

FloorLightMap::FloorLightMap(const Scene& scene, float cell_m)
    : x0_(scene.room_x_min),
      y0_(scene.room_y_min),
      inv_cell_(1.0F / cell_m),
      ambient_(scene.ambient) {
  nx_ = static_cast<int>(std::ceil((scene.room_x_max - scene.room_x_min) * inv_cell_)) + 1;
  ny_ = static_cast<int>(std::ceil((scene.room_y_max - scene.room_y_min) * inv_cell_)) + 1;
  const size_t cells = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
  lamp_e_.assign(cells * scene.lamps.size(), 0.0F);
  constexpr int kTubeSamples = 16;  // soft tube shadows
  const Vec3 up{0, 0, 1};
  for (int j = 0; j < ny_; ++j) {
    for (int i = 0; i < nx_; ++i) {
      const Vec3 p{x0_ + static_cast<float>(i) * cell_m, y0_ + static_cast<float>(j) * cell_m, 0};
      const size_t cell =
          static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i);
      // Under an object standing on the floor no lamp reaches; a shadow ray
      // from inside it would not see it.
      bool under = false;
      for (const Solid& solid : scene.solids) {
        const Vec3 hitless{0, 0, 1};
        Hit hit;
        under = under || (solid.aabb_min[2] <= 0.01F &&
                          intersect(solid, {p.x, p.y, -1.0F}, hitless, 1e-4F, 2.0F, hit));
      }
      if (under) continue;
      for (size_t l = 0; l < scene.lamps.size(); ++l) {
        const Lamp& lamp = scene.lamps[l];
        const int k = lamp.half_length > 0 ? kTubeSamples : 1;
        float sum = 0;
        for (int s = 0; s < k; ++s) {
          const Vec3 q = samplePoint(lamp, s, k);
          if (lamp.casts_shadows && occluded(scene.solids, p, q)) continue;
          sum += pointIrradiance(q, lamp.intensity, lamp.falloff_m, p, up);
        }
        lamp_e_[l * cells + cell] = sum / static_cast<float>(k);
      }
    }
  }
  relight({});
}

void FloorLightMap::relight(const LightingState& lighting) {
  const size_t cells = static_cast<size_t>(nx_) * static_cast<size_t>(ny_);
  // Lamp by lamp, each cell adding in the lamps' order: the sum the map
  // was first made with, so all factors 1 reproduce it exactly.
  e_.assign(cells, ambient_ * lighting.ambient);
  const size_t lamps = cells > 0 ? lamp_e_.size() / cells : 0;
  for (size_t l = 0; l < lamps; ++l) {
    const float f = lighting.lamp(l);
    const float* grid = lamp_e_.data() + l * cells;
    for (size_t k = 0; k < cells; ++k)
      e_[k] += f * grid[k];
  }
}

float FloorLightMap::at(float x, float y) const {
  if (e_.empty()) return 0;
  const float fx = std::clamp((x - x0_) * inv_cell_, 0.0F, static_cast<float>(nx_ - 1));
  const float fy = std::clamp((y - y0_) * inv_cell_, 0.0F, static_cast<float>(ny_ - 1));
  const int i = std::min(static_cast<int>(fx), nx_ - 2 < 0 ? 0 : nx_ - 2);
  const int j = std::min(static_cast<int>(fy), ny_ - 2 < 0 ? 0 : ny_ - 2);
  const float ax = fx - static_cast<float>(i);
  const float ay = fy - static_cast<float>(j);
  const size_t k = static_cast<size_t>(j) * static_cast<size_t>(nx_) + static_cast<size_t>(i);
  const size_t right = nx_ > 1 ? 1 : 0;
  const size_t down = ny_ > 1 ? static_cast<size_t>(nx_) : 0;
  const float top = e_[k] + ax * (e_[k + right] - e_[k]);
  const float bottom = e_[k + down] + ax * (e_[k + down + right] - e_[k + down]);
  return top + ay * (bottom - top);
}

}  // namespace autochroma::sim
