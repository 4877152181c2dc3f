#include "vision/lens_rectifier.hpp"

#include <algorithm>
#include <cmath>

#include "hal/lens_distortion.hpp"

namespace autochroma::vision {

LensRectifier::LensRectifier(const hal::CameraIntrinsics& camera)
    : width_px_(camera.width_px), height_px_(camera.height_px) {
  const bool off_centre = camera.principal_dx_px != 0.0 || camera.principal_dy_px != 0.0;
  if ((!hal::hasDistortion(camera) && !off_centre) || width_px_ <= 0 || height_px_ <= 0) return;
  const hal::PinholeGeometry g = hal::pinholeGeometry(camera);
  source_.resize(static_cast<size_t>(width_px_) * static_cast<size_t>(height_px_));
  for (int y = 0; y < height_px_; ++y) {
    for (int x = 0; x < width_px_; ++x) {
      const double xn = (x + 0.5 - g.cx) / g.fx;
      const double yn = (y + 0.5 - g.cy) / g.fy;
      const double f = hal::distortionFactor(camera, xn * xn + yn * yn);
      // The sensor pixel whose centre is nearest the distorted point, about
      // the lens's own principal point.
      const auto sx =
          static_cast<int>(std::floor(g.cx + camera.principal_dx_px + g.fx * xn * f));
      const auto sy =
          static_cast<int>(std::floor(g.cy + camera.principal_dy_px + g.fy * yn * f));
      const int cx = std::clamp(sx, 0, width_px_ - 1);
      const int cy = std::clamp(sy, 0, height_px_ - 1);
      source_[static_cast<size_t>(y) * static_cast<size_t>(width_px_) + static_cast<size_t>(x)] =
          static_cast<uint32_t>(cy * width_px_ + cx);
    }
  }
}

uint32_t LensRectifier::sourceOf(int x, int y) const {
  const size_t i = static_cast<size_t>(y) * static_cast<size_t>(width_px_) + static_cast<size_t>(x);
  return identity() ? static_cast<uint32_t>(i) : source_[i];
}

hal::Frame LensRectifier::rectify(const hal::Frame& in) const {
  if (identity() || in.width_px != width_px_ || in.height_px != height_px_) return in;
  hal::Frame out(width_px_, height_px_);
  out.timestamp_us = in.timestamp_us;
  out.sequence = in.sequence;
  const uint8_t* src = in.pixels.data();
  uint8_t* dst = out.pixels.data();
  for (size_t i = 0; i < source_.size(); ++i, dst += 3) {
    const uint8_t* p = src + static_cast<size_t>(source_[i]) * 3;
    dst[0] = p[0];
    dst[1] = p[1];
    dst[2] = p[2];
  }
  return out;
}

std::vector<uint8_t> LensRectifier::rectifyMap(const std::vector<uint8_t>& in) const {
  if (identity() || in.size() != source_.size()) return in;
  std::vector<uint8_t> out(in.size());
  for (size_t i = 0; i < source_.size(); ++i)
    out[i] = in[source_[i]];
  return out;
}

}  // namespace autochroma::vision
