#include "sim/light_cache.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/lighting.hpp"

namespace autochroma::sim {

SpecularLobe::SpecularLobe(float shininess) : table_(kSteps + 1) {
  for (int i = 0; i <= kSteps; ++i) {
    const double c = 0.5 + 0.5 * static_cast<double>(i) / kSteps;
    table_[static_cast<size_t>(i)] =
        static_cast<float>(std::pow(c, static_cast<double>(shininess)));
  }
}

float SpecularLobe::operator()(float c) const {
  if (c <= 0.5F) return 0.0F;
  const float t = std::min((c - 0.5F) * 2.0F * kSteps, static_cast<float>(kSteps));
  const int i = std::min(static_cast<int>(t), kSteps - 1);
  const float f = t - static_cast<float>(i);
  return table_[static_cast<size_t>(i)] * (1.0F - f) + table_[static_cast<size_t>(i) + 1] * f;
}

SolidLightCache::SolidLightCache(const Scene& scene, float cell_m, float min_side_m)
    : cell_m_(cell_m),
      inv_cell_(1.0F / cell_m),
      faces_(scene.solids.size()),
      lamps_(scene.lamps),
      ambient_(scene.ambient) {
  for (size_t s = 0; s < scene.solids.size(); ++s) {
    const Solid& solid = scene.solids[s];
    if (solid.shape != Shape::kBox) continue;
    const float longest = 2.0F * std::max({solid.half[0], solid.half[1], solid.half[2]});
    if (longest < min_side_m) continue;
    std::vector<Face>& faces = faces_[s];
    faces.resize(6);
    for (int axis = 0; axis < 3; ++axis) {
      // The face's two in-plane axes, in order.
      const int a = (axis + 1) % 3;
      const int b = (axis + 2) % 3;
      for (int side = 0; side < 2; ++side) {
        Face& f = faces[static_cast<size_t>(axis * 2 + side)];
        f.nu =
            static_cast<int>(std::ceil(2.0F * solid.half[static_cast<size_t>(a)] * inv_cell_)) + 1;
        f.nv =
            static_cast<int>(std::ceil(2.0F * solid.half[static_cast<size_t>(b)] * inv_cell_)) + 1;
        const size_t nodes = static_cast<size_t>(f.nu) * static_cast<size_t>(f.nv);
        f.e.assign(nodes, std::numeric_limits<float>::quiet_NaN());
        f.parts.assign(nodes * lamps_.size(), 0.0F);
      }
    }
  }
}

float SolidLightCache::at(const Scene& scene, int index, Vec3 p, Vec3 n, int samples) {
  if (!cached(index)) return irradiance(scene, p, n, samples);
  const Solid& s = scene.solids[static_cast<size_t>(index)];
  // The point in the box's frame, and the face it lies on: the axis along
  // which it is nearest the box's surface, relative to the half extent.
  const float dx = p.x - s.center[0];
  const float dy = p.y - s.center[1];
  const float local[3] = {s.cos_yaw * dx + s.sin_yaw * dy, -s.sin_yaw * dx + s.cos_yaw * dy,
                          p.z - s.center[2]};
  int axis = 0;
  float best = -1.0F;
  for (int k = 0; k < 3; ++k) {
    const float r = std::abs(local[k]) / std::max(s.half[static_cast<size_t>(k)], 1e-6F);
    if (r > best) {
      best = r;
      axis = k;
    }
  }
  const int a = (axis + 1) % 3;
  const int b = (axis + 2) % 3;
  Face& f =
      faces_[static_cast<size_t>(index)][static_cast<size_t>(axis * 2 + (local[axis] > 0 ? 1 : 0))];
  // Bilinear between the four grid nodes around the point. Each node is lit
  // at its own position, so what it holds does not depend on which pixel
  // asked first: renders stay deterministic whatever the order.
  const float fu = std::clamp((local[a] + s.half[static_cast<size_t>(a)]) * inv_cell_, 0.0F,
                              static_cast<float>(f.nu - 1));
  const float fv = std::clamp((local[b] + s.half[static_cast<size_t>(b)]) * inv_cell_, 0.0F,
                              static_cast<float>(f.nv - 1));
  const int u0 = std::min(static_cast<int>(fu), f.nu - 2);
  const int v0 = std::min(static_cast<int>(fv), f.nv - 2);
  const float tu = fu - static_cast<float>(u0);
  const float tv = fv - static_cast<float>(v0);
  const auto node = [&](int u, int v) {
    const size_t k = static_cast<size_t>(v) * static_cast<size_t>(f.nu) + static_cast<size_t>(u);
    float& e = f.e[k];
    if (std::isnan(e)) {
      float c[3] = {local[0], local[1], local[2]};
      c[a] = static_cast<float>(u) * cell_m_ - s.half[static_cast<size_t>(a)];
      c[b] = static_cast<float>(v) * cell_m_ - s.half[static_cast<size_t>(b)];
      const Vec3 w{s.center[0] + s.cos_yaw * c[0] - s.sin_yaw * c[1],
                   s.center[1] + s.sin_yaw * c[0] + s.cos_yaw * c[1], s.center[2] + c[2]};
      float* parts = f.parts.data() + k * lamps_.size();
      for (size_t l = 0; l < lamps_.size(); ++l)
        parts[l] = lampIrradiance(lamps_[l], w, n, samples);
      e = combine(parts);
    }
    return e;
  };
  return (node(u0, v0) * (1 - tu) + node(u0 + 1, v0) * tu) * (1 - tv) +
         (node(u0, v0 + 1) * (1 - tu) + node(u0 + 1, v0 + 1) * tu) * tv;
}

float SolidLightCache::combine(const float* parts) const {
  // In the lamps' order from the ambient light, as irradiance() sums: all
  // factors 1 give its value exactly.
  float e = ambient_ * lighting_.ambient;
  for (size_t l = 0; l < lamps_.size(); ++l)
    e += lighting_.lamp(l) * parts[l];
  return e;
}

void SolidLightCache::relight(const LightingState& lighting) {
  lighting_ = lighting;
  for (std::vector<Face>& faces : faces_) {
    for (Face& f : faces) {
      for (size_t k = 0; k < f.e.size(); ++k) {
        if (!std::isnan(f.e[k])) f.e[k] = combine(f.parts.data() + k * lamps_.size());
      }
    }
  }
}

}  // namespace autochroma::sim
