#include "sim/renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>

#include "hal/lens_distortion.hpp"

namespace autochroma::sim {

Renderer::Renderer(const Scene& scene, const hal::CameraIntrinsics& camera, float light_map_cell_m)
    : scene_(scene), camera_(camera), shader_(scene_, light_map_cell_m) {
  const int w = camera.width_px;
  const int h = camera.height_px;
  const hal::PinholeGeometry g = hal::pinholeGeometry(camera);
  fx_ = static_cast<float>(g.fx);
  fy_ = static_cast<float>(g.fy);
  cx_ = static_cast<float>(g.cx);
  cy_ = static_cast<float>(g.cy);
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  rays_.resize(n);
  pinhole_x_.resize(n);
  pinhole_y_.resize(n);
  lens_.resize(n);
  row_y0_.assign(static_cast<size_t>(h), 1e9F);
  row_y1_.assign(static_cast<size_t>(h), -1e9F);
  const float corner2 = cx_ * cx_ + cy_ * cy_;
  const CameraModel& model = scene_.camera;
  const bool distorted = hal::hasDistortion(camera);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const double px = u + 0.5;
      const double py = v + 0.5;
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      // The pixel's distorted normalised coordinates, back to the pinhole's.
      double xn = (px - g.cx) / g.fx;
      double yn = (py - g.cy) / g.fy;
      if (distorted) {
        const double rd = std::hypot(xn, yn);
        if (rd > 0) {
          const double scale = hal::undistortRadius(camera, rd) / rd;
          xn *= scale;
          yn *= scale;
        }
      }
      rays_[i] = {1.0F, static_cast<float>(-xn), static_cast<float>(-yn)};
      pinhole_x_[i] = static_cast<float>(g.cx + g.fx * xn);
      pinhole_y_[i] = static_cast<float>(g.cy + g.fy * yn);
      row_y0_[static_cast<size_t>(v)] = std::min(row_y0_[static_cast<size_t>(v)], pinhole_y_[i]);
      row_y1_[static_cast<size_t>(v)] = std::max(row_y1_[static_cast<size_t>(v)], pinhole_y_[i]);
      // Lens shading falls with the square of the distance from the centre,
      // on the sensor (the distorted image), to the corner's value there.
      const auto dx = static_cast<float>(px) - cx_;
      const auto dy = static_cast<float>(py) - cy_;
      const float r2 = (dx * dx + dy * dy) / corner2;
      for (size_t c = 0; c < 3; ++c)
        lens_[i][c] = 1.0F - (1.0F - model.corner_illumination[c]) * r2;
    }
  }
  own_illuminant_ = model.illuminant;
  lighting_.lamps.assign(scene_.lamps.size(), 1.0F);
  fillShading();
  boxes_.resize(scene_.solids.size());
  row_solids_.reserve(scene_.solids.size());
  light_.resize(3 * n);
}

void Renderer::fillShading() {
  const std::array<float, 3>& illuminant = scene_.camera.illuminant;
  shading_.resize(lens_.size());
  for (size_t i = 0; i < lens_.size(); ++i) {
    for (size_t c = 0; c < 3; ++c)
      shading_[i][c] = lens_[i][c] * illuminant[c];
  }
}

void Renderer::setLighting(const LightingState& lighting) {
  // One factor per lamp of the scene, so that states that mean the same
  // compare equal.
  LightingState next = lighting;
  next.lamps.resize(scene_.lamps.size(), 1.0F);
  if (next == lighting_) return;
  if (next.lamps != lighting_.lamps || next.ambient != lighting_.ambient) {
    shader_.relight(scene_, next);
  }
  if (next.illuminant != lighting_.illuminant) {
    for (size_t c = 0; c < 3; ++c)
      scene_.camera.illuminant[c] = own_illuminant_[c] * next.illuminant[c];
    fillShading();
  }
  lighting_ = std::move(next);
}

MotionStreak Renderer::streakBetween(const ViewPose& before, const ViewPose& after,
                                     double dt_s) const {
  const double exposure_s = scene_.camera.exposure_time_s;
  if (exposure_s <= 0 || !(dt_s > 0)) return {};
  double dyaw = std::remainder(after.yaw_rad - before.yaw_rad, 2 * std::numbers::pi);
  const double dtilt = after.tilt_rad - before.tilt_rad;
  const double share = std::min(1.0, exposure_s / dt_s);
  // Turning left moves the picture right; tilting up moves it down.
  return {static_cast<float>(fx_ * dyaw * share), static_cast<float>(fy_ * dtilt * share)};
}

void Renderer::cull(const Vec3& origin, const Vec3& f, const Vec3& l, const Vec3& u) {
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
    } else if (behind) {  // straddles the lens plane: no safe bound at all
      boxes_[s] = {-1e9F, -1e9F, 1e9F, 1e9F};
    } else {
      boxes_[s] = {x0 - 1, y0 - 1, x1 + 1, y1 + 1};
    }
  }
}

void Renderer::render(const ViewPose& view, base::Random& noise_rng, RenderedView& out,
                      const MotionStreak& streak) {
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

  const float gain = scene_.exposure;
  for (int v = 0; v < h; ++v) {
    row_solids_.clear();
    const float ry0 = row_y0_[static_cast<size_t>(v)];
    const float ry1 = row_y1_[static_cast<size_t>(v)];
    for (size_t s = 0; s < boxes_.size(); ++s) {
      if (ry1 >= boxes_[s].y0 && ry0 < boxes_[s].y1) row_solids_.push_back(static_cast<uint8_t>(s));
    }
    for (int u = 0; u < w; ++u) {
      const size_t i = static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u);
      const Vec3 c = rays_[i];
      const Vec3 d = c.x * fwd + (c.y * left + c.z * up);
      const float bx = pinhole_x_[i];
      const float by = pinhole_y_[i];

      RayEnd end = closeInRoom(scene_, o, d);
      Hit hit;
      for (uint8_t s : row_solids_) {
        const PixelBox& box = boxes_[s];
        if (bx < box.x0 || bx >= box.x1 || by < box.y0 || by >= box.y1) continue;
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
      float* light = &light_[3 * i];
      for (size_t k = 0; k < 3; ++k)
        light[k] = (surface.albedo[k] * surface.irradiance + spec) * gain * shading_[i][k];
      out.truth[i] = surface.label;
      out.object[i] = surface.object;
      out.scored[i] = surface.label != kNoLabel && p.z <= scene_.horizon_m ? 1 : 0;
    }
  }
  const bool blurred = scene_.camera.exposure_time_s > 0 && streak.lengthPx() >= 0.5F;
  if (blurred) blurAlongStreak(light_, w, h, streak, blurred_);
  readOutSensor(blurred ? blurred_ : light_, scene_.camera, noise_rng, out.frame);
  if (scene_.camera.chroma_subsampling) subsampleChroma(out.frame);
}

}  // namespace autochroma::sim
