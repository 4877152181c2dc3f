#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>

#include "hal/ycbcr.hpp"
#include "sim/texture.hpp"

namespace autochroma::sim {
namespace {

// A standard normal approximated by the sum of four uniform bytes (Irwin-Hall):
// one 64-bit draw gives two, and sensor noise needs 100k a frame.
struct NoiseSource {
  base::Random& rng;
  uint64_t bits = 0;
  int left = 0;
  float next() {
    if (left == 0) {
      bits = rng.next();
      left = 2;
    }
    const uint32_t w = static_cast<uint32_t>(bits);
    bits >>= 32;
    --left;
    const int sum =
        static_cast<int>((w & 0xFF) + ((w >> 8) & 0xFF) + ((w >> 16) & 0xFF) + (w >> 24));
    constexpr float kInvSigma = 1.0F / 147.80F;  // sqrt(4 * (256^2 - 1) / 12)
    return static_cast<float>(sum - 510) * kInvSigma;
  }
};

uint8_t toByte(float v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

}  // namespace

Renderer::Renderer(const Scene& scene, const hal::CameraIntrinsics& camera, float light_map_cell_m)
    : scene_(scene), camera_(camera), floor_light_(scene_, light_map_cell_m), solid_light_(scene_) {
  lobes_.reserve(scene_.materials.size());
  for (const Material& m : scene_.materials)
    lobes_.emplace_back(m.specular > 0 ? SpecularLobe(m.shininess) : SpecularLobe());
  const int w = camera.width_px;
  const int h = camera.height_px;
  fx_ = static_cast<float>((w / 2.0) / std::tan(camera.fov_horizontal_rad / 2));
  fy_ = static_cast<float>((h / 2.0) / std::tan(camera.fov_vertical_rad / 2));
  cx_ = static_cast<float>(w) / 2;
  cy_ = static_cast<float>(h) / 2;
  rays_.resize(static_cast<size_t>(w) * static_cast<size_t>(h));
  vignette_.resize(rays_.size());
  const float corner2 = cx_ * cx_ + cy_ * cy_;
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const float px = static_cast<float>(u) + 0.5F;
      const float py = static_cast<float>(v) + 0.5F;
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      rays_[i] = {1.0F, (cx_ - px) / fx_, (cy_ - py) / fy_};
      const float r2 = ((px - cx_) * (px - cx_) + (py - cy_) * (py - cy_)) / corner2;
      vignette_[i] = 1.0F - scene_.vignetting * r2;
    }
  }
  boxes_.resize(scene_.solids.size());
  row_solids_.reserve(scene_.solids.size());
}

void Renderer::cull(const Vec3& origin, const Vec3& f, const Vec3& l, const Vec3& u) {
  const int w = camera_.width_px;
  const int h = camera_.height_px;
  for (size_t s = 0; s < scene_.solids.size(); ++s) {
    const Solid& solid = scene_.solids[s];
    float x0 = 1e9F, y0 = 1e9F, x1 = -1e9F, y1 = -1e9F;
    bool behind = false;
    bool all_behind = true;
    for (int c = 0; c < 8; ++c) {
      const Vec3 q{(c & 1) != 0 ? solid.aabb_max[0] : solid.aabb_min[0],
                   (c & 2) != 0 ? solid.aabb_max[1] : solid.aabb_min[1],
                   (c & 4) != 0 ? solid.aabb_max[2] : solid.aabb_min[2]};
      const Vec3 r = q - origin;
      const float a = dot(f, r);
      if (a < 0.01F) {
        behind = true;
        continue;
      }
      all_behind = false;
      const float px = cx_ - fx_ * dot(l, r) / a;
      const float py = cy_ - fy_ * dot(u, r) / a;
      x0 = std::min(x0, px);
      x1 = std::max(x1, px);
      y0 = std::min(y0, py);
      y1 = std::max(y1, py);
    }
    if (all_behind) {
      boxes_[s] = {0, 0, 0, 0};
    } else if (behind) {  // straddles the lens plane: no safe bound but the image
      boxes_[s] = {0, 0, w, h};
    } else {
      boxes_[s] = {std::max(0, static_cast<int>(std::floor(x0)) - 1),
                   std::max(0, static_cast<int>(std::floor(y0)) - 1),
                   std::min(w, static_cast<int>(std::ceil(x1)) + 1),
                   std::min(h, static_cast<int>(std::ceil(y1)) + 1)};
    }
  }
}

uint8_t Renderer::floorPatch(float x, float y) const {
  for (size_t i = 0; i < scene_.patches.size(); ++i) {
    const FloorPatch& p = scene_.patches[i];
    const float dx = x - p.cx;
    const float dy = y - p.cy;
    const float lx = p.cos_yaw * dx + p.sin_yaw * dy;
    const float ly = -p.sin_yaw * dx + p.cos_yaw * dy;
    if (std::abs(lx) <= p.half_x && std::abs(ly) <= p.half_y) return static_cast<uint8_t>(i);
  }
  return 0xFF;
}

void Renderer::render(const ViewPose& view, base::Random& noise_rng, RenderedView& out) {
  const int w = camera_.width_px;
  const int h = camera_.height_px;
  if (out.frame.width_px != w || out.frame.height_px != h) out.frame = hal::Frame(w, h);
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  out.truth.resize(n);
  out.object.resize(n);
  out.scored.resize(n);

  const auto cy = static_cast<float>(std::cos(view.yaw_rad));
  const auto sy = static_cast<float>(std::sin(view.yaw_rad));
  const auto ct = static_cast<float>(std::cos(view.tilt_rad));
  const auto st = static_cast<float>(std::sin(view.tilt_rad));
  const Vec3 fwd{ct * cy, ct * sy, st};
  const Vec3 left{-sy, cy, 0};
  const Vec3 up{-st * cy, -st * sy, ct};
  const Vec3 o{static_cast<float>(view.x_m), static_cast<float>(view.y_m),
               static_cast<float>(view.z_m)};
  cull(o, fwd, left, up);

  NoiseSource noise{noise_rng};
  const float sigma = scene_.noise_sigma;
  const float gain = scene_.exposure;
  const Material& floor_material = scene_.materials[kFloorMaterial];
  const Material& room_material = scene_.materials[kRoomMaterial];

  for (int v = 0; v < h; ++v) {
    row_solids_.clear();
    for (size_t s = 0; s < boxes_.size(); ++s) {
      if (v >= boxes_[s].y0 && v < boxes_[s].y1) row_solids_.push_back(static_cast<uint8_t>(s));
    }
    uint8_t* px = out.frame.pixel(0, v);
    for (int u = 0; u < w; ++u, px += 3) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      const Vec3 c = rays_[i];
      const Vec3 d = c.x * fwd + (c.y * left + c.z * up);

      // The room's walls and ceiling close every ray.
      float t = 1e9F;
      Vec3 normal{0, 0, -1};
      if (d.x > 0) {
        t = (scene_.room_x_max - o.x) / d.x;
        normal = {-1, 0, 0};
      } else if (d.x < 0) {
        t = (scene_.room_x_min - o.x) / d.x;
        normal = {1, 0, 0};
      }
      if (d.y > 0 && (scene_.room_y_max - o.y) / d.y < t) {
        t = (scene_.room_y_max - o.y) / d.y;
        normal = {0, -1, 0};
      } else if (d.y < 0 && (scene_.room_y_min - o.y) / d.y < t) {
        t = (scene_.room_y_min - o.y) / d.y;
        normal = {0, 1, 0};
      }
      if (d.z > 0 && (scene_.room_height_m - o.z) / d.z < t) {
        t = (scene_.room_height_m - o.z) / d.z;
        normal = {0, 0, -1};
      }
      enum class Kind : uint8_t { kRoom, kFloor, kSolid } kind = Kind::kRoom;
      if (d.z < 0 && -o.z / d.z < t) {
        t = -o.z / d.z;
        kind = Kind::kFloor;
        normal = {0, 0, 1};
      }
      int solid = -1;
      Hit hit;
      for (uint8_t s : row_solids_) {
        if (u < boxes_[s].x0 || u >= boxes_[s].x1) continue;
        if (intersect(scene_.solids[s], o, d, 1e-4F, t, hit)) {
          t = hit.t;
          normal = hit.normal;
          solid = s;
          kind = Kind::kSolid;
        }
      }
      const Vec3 p = o + t * d;

      const Material* m = &room_material;
      float e = 0;
      uint8_t label = kNoLabel;
      uint8_t object = kNoObject;
      std::array<float, 3> albedo{};
      switch (kind) {
        case Kind::kFloor: {
          const uint8_t patch = floorPatch(p.x, p.y);
          m = &floor_material;
          if (patch != 0xFF) {
            const FloorPatch& fp = scene_.patches[patch];
            m = &scene_.materials[fp.material];
            label = fp.label;
            object = fp.object;
          }
          e = floor_light_.at(p.x, p.y);
          albedo = albedoAt(*m, p.x, p.y);
          break;
        }
        case Kind::kSolid: {
          const Solid& s = scene_.solids[static_cast<size_t>(solid)];
          m = &scene_.materials[s.material];
          label = s.label;
          object = s.object;
          e = solid_light_.at(scene_, solid, p, normal, 2);
          albedo = albedoAt(*m, p.x + p.y, p.z);
          break;
        }
        case Kind::kRoom:
          e = irradiance(scene_, p, normal, 1);
          albedo = albedoAt(*m, p.x + p.y, p.z);
          break;
      }
      float spec = 0;
      if (m->specular > 0) {
        const Vec3 to_eye = normalized(o - p);
        spec =
            specularHighlight(scene_, *m, lobes_[static_cast<size_t>(m - scene_.materials.data())],
                              p, normal, to_eye);
      }
      const float vig = vignette_[i];
      const float k = e * gain * vig;
      const float r = albedo[0] * k + spec * vig + sigma * noise.next();
      const float g = albedo[1] * k + spec * vig + sigma * noise.next();
      const float b = albedo[2] * k + spec * vig + sigma * noise.next();
      const auto ycc = hal::rgbToYcbcrExact(
          std::clamp(r, 0.0F, 255.0F), std::clamp(g, 0.0F, 255.0F), std::clamp(b, 0.0F, 255.0F));
      px[0] = toByte(static_cast<float>(ycc[0]));
      px[1] = toByte(static_cast<float>(ycc[1]));
      px[2] = toByte(static_cast<float>(ycc[2]));
      out.truth[i] = label;
      out.object[i] = object;
      out.scored[i] = label != kNoLabel && p.z <= scene_.horizon_m ? 1 : 0;
    }
  }
}

}  // namespace autochroma::sim
