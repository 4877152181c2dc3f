#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>

#include "sim/pixel_encoding.hpp"
#include "sim/sensor_noise.hpp"

namespace autochroma::sim {

Renderer::Renderer(const Scene& scene, const hal::CameraIntrinsics& camera, float light_map_cell_m)
    : scene_(scene), camera_(camera), shader_(scene_, light_map_cell_m) {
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

  SensorNoise noise(noise_rng);
  const float sigma = scene_.noise_sigma;
  const float gain = scene_.exposure;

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

      RayEnd end = closeInRoom(scene_, o, d);
      Hit hit;
      for (uint8_t s : row_solids_) {
        if (u < boxes_[s].x0 || u >= boxes_[s].x1) continue;
        if (intersect(scene_.solids[s], o, d, 1e-4F, end.t, hit)) {
          end.t = hit.t;
          end.normal = hit.normal;
          end.solid = s;
          end.kind = SurfaceKind::kSolid;
        }
      }
      const Vec3 p = o + end.t * d;
      const SurfacePoint surface = shader_.shade(scene_, end, p);
      const float spec = surface.glossy()
                             ? shader_.highlight(scene_, surface, p, end.normal, normalized(o - p))
                             : 0.0F;
      const float vig = vignette_[i];
      exposePixel(surface.albedo, surface.irradiance * gain * vig, spec * vig, sigma, noise, px);
      out.truth[i] = surface.label;
      out.object[i] = surface.object;
      out.scored[i] = surface.label != kNoLabel && p.z <= scene_.horizon_m ? 1 : 0;
    }
  }
}

}  // namespace autochroma::sim
