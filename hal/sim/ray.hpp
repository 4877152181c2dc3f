// Ray-primitive intersection for the simulator's renderer: the few shapes a
// colour-coded world is made of. Rays are o + t d with d not necessarily unit
// length; t is in units of d. Everything is float: a 208x160 frame is 33k rays
// and the renderer must reach 300 frames/s on one core.
#pragma once

#include <cmath>

#include "sim/scene.hpp"

namespace autochroma::sim {

struct Vec3 {
  float x = 0, y = 0, z = 0;
};

inline Vec3 operator+(Vec3 a, Vec3 b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
inline Vec3 operator-(Vec3 a, Vec3 b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
inline Vec3 operator*(float s, Vec3 a) {
  return {s * a.x, s * a.y, s * a.z};
}
inline float dot(Vec3 a, Vec3 b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
inline Vec3 normalized(Vec3 a) {
  return (1.0F / std::sqrt(dot(a, a))) * a;
}

struct Hit {
  float t = 0;
  Vec3 normal;  // unit, world frame, facing the ray origin
};

// The nearest t in (t_min, t_max) where the ray enters `solid`; false if none.
// A ray starting inside a solid does not hit it.
inline bool intersect(const Solid& s, Vec3 o, Vec3 d, float t_min, float t_max, Hit& hit) {
  // Into the solid's frame: translate, then rotate by -yaw about z.
  const float rx = o.x - s.center[0];
  const float ry = o.y - s.center[1];
  const Vec3 lo{s.cos_yaw * rx + s.sin_yaw * ry, -s.sin_yaw * rx + s.cos_yaw * ry,
                o.z - s.center[2]};
  const Vec3 ld{s.cos_yaw * d.x + s.sin_yaw * d.y, -s.sin_yaw * d.x + s.cos_yaw * d.y, d.z};
  const auto toWorld = [&](Vec3 n) {
    return Vec3{s.cos_yaw * n.x - s.sin_yaw * n.y, s.sin_yaw * n.x + s.cos_yaw * n.y, n.z};
  };
  switch (s.shape) {
    case Shape::kBox: {
      float t0 = t_min;
      float t1 = t_max;
      int axis = -1;
      float sign = 0;
      const float org[3] = {lo.x, lo.y, lo.z};
      const float dir[3] = {ld.x, ld.y, ld.z};
      for (int i = 0; i < 3; ++i) {
        const float h = s.half[static_cast<size_t>(i)];
        if (std::abs(dir[i]) < 1e-12F) {
          if (org[i] < -h || org[i] > h) return false;
          continue;
        }
        const float inv = 1.0F / dir[i];
        float ta = (-h - org[i]) * inv;
        float tb = (h - org[i]) * inv;
        const float face = inv < 0 ? 1.0F : -1.0F;  // the face entered first
        if (ta > tb) std::swap(ta, tb);
        if (ta > t0) {
          t0 = ta;
          axis = i;
          sign = face;
        }
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
      }
      if (axis < 0) return false;  // origin inside, or entry before t_min
      Vec3 n;
      (axis == 0 ? n.x : axis == 1 ? n.y : n.z) = sign;
      hit = {t0, toWorld(n)};
      return true;
    }
    case Shape::kCylinder: {
      const float r = s.half[0];
      const float h = s.half[2];
      bool found = false;
      float best = t_max;
      Vec3 n;
      // The side: x^2 + y^2 = r^2 in the horizontal plane.
      const float a = ld.x * ld.x + ld.y * ld.y;
      if (a > 1e-12F) {
        const float b = lo.x * ld.x + lo.y * ld.y;
        const float c = lo.x * lo.x + lo.y * lo.y - r * r;
        const float disc = b * b - a * c;
        if (disc >= 0) {
          const float t = (-b - std::sqrt(disc)) / a;
          const float z = lo.z + t * ld.z;
          if (t > t_min && t < best && z >= -h && z <= h) {
            best = t;
            found = true;
            n = {(lo.x + t * ld.x) / r, (lo.y + t * ld.y) / r, 0};
          }
        }
      }
      // The caps.
      if (std::abs(ld.z) > 1e-12F) {
        const float cap = ld.z < 0 ? h : -h;
        const float t = (cap - lo.z) / ld.z;
        const float x = lo.x + t * ld.x;
        const float y = lo.y + t * ld.y;
        if (t > t_min && t < best && x * x + y * y <= r * r) {
          best = t;
          found = true;
          n = {0, 0, ld.z < 0 ? 1.0F : -1.0F};
        }
      }
      if (!found) return false;
      hit = {best, toWorld(n)};
      return true;
    }
    case Shape::kSphere: {
      const float r = s.half[0];
      const float a = dot(ld, ld);
      const float b = dot(lo, ld);
      const float c = dot(lo, lo) - r * r;
      const float disc = b * b - a * c;
      if (disc < 0 || c < 0) return false;
      const float t = (-b - std::sqrt(disc)) / a;
      if (t <= t_min || t >= t_max) return false;
      hit = {t, (1.0F / r) * (lo + t * ld)};  // rotation about z leaves it radial
      hit.normal = toWorld(hit.normal);
      return true;
    }
  }
  return false;
}

// Whether any solid blocks the segment from p to q (shadow rays).
inline bool occluded(const std::vector<Solid>& solids, Vec3 p, Vec3 q) {
  const Vec3 d = q - p;
  Hit hit;
  for (const Solid& s : solids) {
    if (intersect(s, p, d, 1e-4F, 1.0F - 1e-4F, hit)) return true;
  }
  return false;
}

}  // namespace autochroma::sim
