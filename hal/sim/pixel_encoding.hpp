// The simulated cameras' last stage, shared by the pinhole renderer and the
// omnidirectional one: light on the sensor plus noise per RGB channel, clamped
// to 0..255 and encoded as BT.601 YCbCr bytes (what the ERS-7 delivers). In a
// header, inlined into the renderers' pixel loops.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "hal/ycbcr.hpp"
#include "sim/sensor_noise.hpp"

namespace autochroma::sim {

// An 8-bit channel value: rounded to nearest, clamped to 0..255.
inline uint8_t toByte(float v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// RGB (any real values; clamped to 0..255 first) to the YCbCr bytes px[0..2].
inline void encodeYcbcr(float r, float g, float b, uint8_t* px) {
  const auto ycc = hal::rgbToYcbcrExact(std::clamp(r, 0.0F, 255.0F), std::clamp(g, 0.0F, 255.0F),
                                        std::clamp(b, 0.0F, 255.0F));
  px[0] = toByte(static_cast<float>(ycc[0]));
  px[1] = toByte(static_cast<float>(ycc[1]));
  px[2] = toByte(static_cast<float>(ycc[2]));
}

// A pixel's channels: albedo * gain + highlight + sigma * noise, the noise
// drawn for r, g and b in that order, then encoded into px[0..2]. `gain` is
// the irradiance times exposure (and vignetting); `highlight` the specular
// light, in 8-bit units, already vignetted.
inline void exposePixel(const std::array<float, 3>& albedo, float gain, float highlight,
                        float sigma, SensorNoise& noise, uint8_t* px) {
  const float r = albedo[0] * gain + highlight + sigma * noise.next();
  const float g = albedo[1] * gain + highlight + sigma * noise.next();
  const float b = albedo[2] * gain + highlight + sigma * noise.next();
  encodeYcbcr(r, g, b, px);
}

}  // namespace autochroma::sim
