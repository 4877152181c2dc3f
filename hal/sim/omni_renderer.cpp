#include "sim/omni_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <utility>

#include "sim/pixel_encoding.hpp"
#include "sim/ray.hpp"
#include "sim/sensor_noise.hpp"

namespace autochroma::sim {
namespace {

constexpr float kTwoPi = 2.0F * std::numbers::pi_v<float>;

// Sector of a robot-frame azimuth (any real angle).
int sectorOf(float azimuth, int sectors) {
  const float w = kTwoPi / static_cast<float>(sectors);
  const int k = static_cast<int>(std::floor(azimuth / w));
  return ((k % sectors) + sectors) % sectors;
}

// exposePixel under a coloured light: all the light on the pixel (the
// surface's and its highlight) times the illuminant's channel, then the noise.
inline void exposeTinted(const std::array<float, 3>& albedo, float gain, float highlight,
                         const std::array<float, 3>& illuminant, float sigma, SensorNoise& noise,
                         uint8_t* px) {
  const float r = (albedo[0] * gain + highlight) * illuminant[0] + sigma * noise.next();
  const float g = (albedo[1] * gain + highlight) * illuminant[1] + sigma * noise.next();
  const float b = (albedo[2] * gain + highlight) * illuminant[2] + sigma * noise.next();
  encodeYcbcr(r, g, b, px);
}

constexpr std::array<float, 3> kWhite{1.0F, 1.0F, 1.0F};

}  // namespace

OmniBody omniBody(const WheeledParams& params) {
  OmniBody body;
  body.radius_m = params.body_radius_m;
  body.height_m = params.body_height_m;
  return body;
}

OmniPixel projectPoint(const hal::OmniIntrinsics& omni, double x_m, double y_m, double z_m) {
  const double d = std::hypot(x_m, y_m);
  if (d <= 0.0) return {omni.center_x_px, omni.center_y_px};
  // Eq. 1: the angle from the downward vertical of the ray to the viewpoint.
  const double below = omni.viewpoint_height_m - z_m;
  const double theta = std::acos(below / std::hypot(d, below));
  // Eq. 2: where that ray meets the mirror, rho from its focus.
  const double rho = omni.horizon_radius_px / (1.0 + std::cos(theta));
  // Eq. 3, with the convention's axes: forward up the image, left to the left.
  const double r = rho * std::sin(theta);
  const double cos_phi = x_m / d;
  const double sin_phi = y_m / d;
  return {omni.center_x_px - r * sin_phi, omni.center_y_px - r * cos_phi};
}

OmniRenderer::OmniRenderer(const Scene& scene, const hal::OmniIntrinsics& omni,
                           const OmniBody& body, float light_map_cell_m)
    : scene_(scene), omni_(omni), body_(body), shader_(scene_, light_map_cell_m) {
  const int w = omni_.width_px;
  const int h = omni_.height_px;
  rays_.resize(static_cast<size_t>(w) * static_cast<size_t>(h));
  const double drop = omni_.viewpoint_height_m - body_.height_m;  // viewpoint above the plate
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      Ray& ray = rays_[static_cast<size_t>(v) * static_cast<size_t>(w) + static_cast<size_t>(u)];
      const double left = omni_.center_x_px - (u + 0.5);  // r sin(phi)
      const double fwd = omni_.center_y_px - (v + 0.5);   // r cos(phi)
      const double r = std::hypot(left, fwd);
      const double theta = 2.0 * std::atan(r / omni_.horizon_radius_px);
      const double s = std::sin(theta);
      const double cos_phi = r > 0 ? fwd / r : 1.0;
      const double sin_phi = r > 0 ? left / r : 0.0;
      ray.x = static_cast<float>(s * cos_phi);
      ray.y = static_cast<float>(s * sin_phi);
      ray.z = static_cast<float>(-std::cos(theta));
      ray.horizontal = static_cast<float>(s);
      ray.sector = static_cast<uint16_t>(
          sectorOf(static_cast<float>(std::atan2(sin_phi, cos_phi)), kSectors));
      ray.kind = PixelKind::kScene;
      if (r > omni_.rim_radius_px) {
        ray.kind = PixelKind::kOutside;
      } else if (ray.z < 0 && drop > 0) {
        // Where the ray crosses the plate's height, from the centre.
        const double radius = drop * s / std::cos(theta);
        if (radius <= body_.post_radius_m) {
          ray.kind = PixelKind::kPost;
        } else if (radius <= body_.radius_m) {
          ray.kind = PixelKind::kPlate;
        }
      }
    }
  }
  lighting_.lamps.assign(scene_.lamps.size(), 1.0F);
  own_illuminant_ = scene_.camera.illuminant;
  illuminant_ = own_illuminant_;
  near_.resize(scene_.solids.size());
  order_.resize(scene_.solids.size());
  spans_.resize(scene_.solids.size());
  sector_begin_.resize(kSectors + 1);
}

void OmniRenderer::setLighting(const LightingState& lighting) {
  LightingState next;
  next.lamps = lighting.lamps;
  next.lamps.resize(scene_.lamps.size(), 1.0F);
  next.ambient = lighting.ambient;
  next.illuminant = lighting.illuminant;
  if (next == lighting_) return;
  if (next.lamps != lighting_.lamps || next.ambient != lighting_.ambient) {
    shader_.relight(scene_, next);
  }
  for (size_t c = 0; c < 3; ++c)
    illuminant_[c] = own_illuminant_[c] * next.illuminant[c];
  lighting_ = std::move(next);
}

void OmniRenderer::cull(float ox, float oy, float yaw) {
  const float sector_w = kTwoPi / kSectors;
  for (size_t i = 0; i < scene_.solids.size(); ++i) {
    const Solid& s = scene_.solids[i];
    const float dx = s.center[0] - ox;
    const float dy = s.center[1] - oy;
    const float centre = std::atan2(dy, dx);
    float lo = 0;
    float hi = 0;
    float nearest = 0;
    if (s.shape == Shape::kBox) {
      // The nearest point of the rotated footprint, and its corners' bearings.
      const float lx = -(s.cos_yaw * dx + s.sin_yaw * dy);
      const float ly = -(-s.sin_yaw * dx + s.cos_yaw * dy);
      const float qx = std::max(std::abs(lx) - s.half[0], 0.0F);
      const float qy = std::max(std::abs(ly) - s.half[1], 0.0F);
      nearest = std::sqrt(qx * qx + qy * qy);
      for (int c = 0; c < 4; ++c) {
        const float ax = (c & 1) != 0 ? s.half[0] : -s.half[0];
        const float ay = (c & 2) != 0 ? s.half[1] : -s.half[1];
        const float wx = dx + s.cos_yaw * ax - s.sin_yaw * ay;
        const float wy = dy + s.sin_yaw * ax + s.cos_yaw * ay;
        const float rel = std::remainder(std::atan2(wy, wx) - centre, kTwoPi);
        lo = c == 0 ? rel : std::min(lo, rel);
        hi = c == 0 ? rel : std::max(hi, rel);
      }
    } else {
      const float d = std::sqrt(dx * dx + dy * dy);
      nearest = std::max(d - s.half[0], 0.0F);
      if (d > s.half[0]) {
        hi = std::asin(s.half[0] / d);
        lo = -hi;
      }
    }
    near_[i] = nearest;
    // Close up the bearings of the corners no longer bound the footprint's
    // (the viewpoint may be over it): every sector.
    if (nearest < 0.05F) {
      spans_[i] = {0, kSectors - 1};
      continue;
    }
    const float a0 = centre + lo - yaw;
    const float a1 = centre + hi - yaw;
    const int k0 = static_cast<int>(std::floor(a0 / sector_w)) - 1;
    const int k1 = static_cast<int>(std::floor(a1 / sector_w)) + 1;
    spans_[i] = {k0, std::min(k1, k0 + kSectors - 1)};
  }
  std::iota(order_.begin(), order_.end(), uint16_t{0});
  std::stable_sort(order_.begin(), order_.end(),
                   [&](uint16_t a, uint16_t b) { return near_[a] < near_[b]; });
  std::fill(sector_begin_.begin(), sector_begin_.end(), 0U);
  const auto wrap = [](int k) {
    return static_cast<size_t>(((k % kSectors) + kSectors) % kSectors);
  };
  for (uint16_t i : order_) {
    for (int k = spans_[i][0]; k <= spans_[i][1]; ++k)
      ++sector_begin_[wrap(k) + 1];
  }
  for (int k = 0; k < kSectors; ++k)
    sector_begin_[static_cast<size_t>(k) + 1] += sector_begin_[static_cast<size_t>(k)];
  sector_items_.resize(sector_begin_[kSectors]);
  std::vector<uint32_t>& fill = fill_;
  fill.assign(sector_begin_.begin(), sector_begin_.end() - 1);
  for (uint16_t i : order_) {
    for (int k = spans_[i][0]; k <= spans_[i][1]; ++k)
      sector_items_[fill[wrap(k)]++] = i;
  }
}

void OmniRenderer::render(const hal::Pose2D& robot, base::Random& noise_rng, OmniView& out) {
  const int w = omni_.width_px;
  const int h = omni_.height_px;
  if (out.frame.width_px != w || out.frame.height_px != h) out.frame = hal::Frame(w, h);
  const size_t n = static_cast<size_t>(w) * static_cast<size_t>(h);
  out.truth.resize(n);
  out.object.resize(n);

  const Vec3 o{static_cast<float>(robot.x_m), static_cast<float>(robot.y_m),
               static_cast<float>(omni_.viewpoint_height_m)};
  const auto yaw = static_cast<float>(robot.theta_rad);
  const float cy = std::cos(yaw);
  const float sy = std::sin(yaw);
  cull(o.x, o.y, yaw);

  SensorNoise noise(noise_rng);
  const float sigma = scene_.noise_sigma;
  const float gain = scene_.exposure;
  // The plate is lit as one: it is small, and the robot carries it.
  const float plate_e =
      irradiance(scene_, {o.x, o.y, static_cast<float>(body_.height_m)}, {0, 0, 1}, 4) * gain;
  // A white light takes the untinted path, whose arithmetic is what it always was.
  const bool white = illuminant_ == kWhite;
  const std::array<float, 3>& tint = illuminant_;

  for (size_t i = 0; i < n; ++i) {
    const Ray& ray = rays_[i];
    uint8_t* px = out.frame.pixels.data() + 3 * i;
    out.object[i] = kNoObject;
    if (ray.kind == PixelKind::kOutside) {
      px[0] = 0;
      px[1] = 128;
      px[2] = 128;
      out.truth[i] = static_cast<uint8_t>(OmniClass::kNone);
      continue;
    }
    if (ray.kind != PixelKind::kScene) {
      const std::array<float, 3>& a =
          ray.kind == PixelKind::kPlate ? body_.plate_albedo : body_.post_albedo;
      // No highlight: adding 0 to the non-negative light changes no bit.
      if (white) {
        exposePixel(a, plate_e, 0.0F, sigma, noise, px);
      } else {
        exposeTinted(a, plate_e, 0.0F, tint, sigma, noise, px);
      }
      out.truth[i] = static_cast<uint8_t>(OmniClass::kBody);
      continue;
    }
    const Vec3 d{cy * ray.x - sy * ray.y, sy * ray.x + cy * ray.y, ray.z};

    RayEnd end = closeInRoom(scene_, o, d);
    Hit hit;
    const uint32_t last = sector_begin_[static_cast<size_t>(ray.sector) + 1];
    for (uint32_t k = sector_begin_[ray.sector]; k < last; ++k) {
      const uint16_t s = sector_items_[k];
      if (end.t * ray.horizontal < near_[s]) break;  // the rest are farther still
      if (intersect(scene_.solids[s], o, d, 1e-4F, end.t, hit)) {
        end.t = hit.t;
        end.normal = hit.normal;
        end.solid = s;
        end.kind = SurfaceKind::kSolid;
      }
    }
    const Vec3 p = o + end.t * d;
    const SurfacePoint surface = shader_.shade(scene_, end, p);
    out.object[i] = surface.object;
    const float spec =
        surface.glossy() ? shader_.highlight(scene_, surface, p, end.normal, -1.0F * d) : 0.0F;
    if (white) {
      exposePixel(surface.albedo, surface.irradiance * gain, spec, sigma, noise, px);
    } else {
      exposeTinted(surface.albedo, surface.irradiance * gain, spec, tint, sigma, noise, px);
    }
    const OmniClass truth =
        end.kind == SurfaceKind::kFloor ? OmniClass::kFloor : OmniClass::kObstacle;
    out.truth[i] = static_cast<uint8_t>(truth);
  }
}

SimOmniCamera::SimOmniCamera(OmniRenderer& renderer, const WheeledRobot& robot,
                             const hal::Clock& clock, uint64_t seed,
                             const LightingSchedule* schedule)
    : renderer_(renderer), robot_(robot), clock_(clock), noise_(seed), schedule_(schedule) {}

std::optional<hal::Frame> SimOmniCamera::grab() {
  if (failed_) return std::nullopt;
  const int64_t now = clock_.nowUs();
  if (started_ && now < next_us_) return std::nullopt;
  const double rate =
      renderer_.intrinsics().frame_rate_hz > 0 ? renderer_.intrinsics().frame_rate_hz : 10.0;
  const auto period_us = static_cast<int64_t>(std::llround(1e6 / rate));
  next_us_ = started_ ? next_us_ + period_us : now + period_us;
  if (next_us_ <= now) next_us_ = now + period_us;  // frames missed are skipped, not queued
  started_ = true;
  if (schedule_ != nullptr && !schedule_->empty()) {
    renderer_.setLighting(schedule_->at(static_cast<double>(now) * 1e-6));
  }
  renderer_.render(robot_.truePose(), noise_, view_);
  view_.frame.timestamp_us = now;
  view_.frame.sequence = sequence_++;
  return view_.frame;
}

}  // namespace autochroma::sim
