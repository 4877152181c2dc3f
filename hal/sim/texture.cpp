#include "sim/texture.hpp"

#include <cmath>

namespace autochroma::sim {

uint32_t hashCell(int32_t i, int32_t j) {
  uint32_t h = static_cast<uint32_t>(i) * 0x8DA6B343U ^ static_cast<uint32_t>(j) * 0xD8163841U;
  h ^= h >> 15;
  h *= 0x2C1B3C6DU;
  h ^= h >> 12;
  return h;
}

std::array<int32_t, 2> textureCell(const Material& m, float a, float b) {
  return {static_cast<int32_t>(std::floor(a / m.scale_m)),
          static_cast<int32_t>(std::floor(b / m.scale_m))};
}

namespace {

std::array<float, 3> texture(const Material& m, float a, float b) {
  switch (m.texture) {
    case TextureKind::kSolid:
      return m.albedo;
    case TextureKind::kChecker: {
      const auto [i, j] = textureCell(m, a, b);
      return ((i + j) & 1) != 0 ? m.albedo2 : m.albedo;
    }
    case TextureKind::kCarpet: {
      const auto [i, j] = textureCell(m, a, b);
      const int shade = static_cast<int>(hashCell(i, j) % static_cast<uint32_t>(m.shades));
      const float k =
          m.shades > 1 ? static_cast<float>(shade) / static_cast<float>(m.shades - 1) : 0.0F;
      const float f = 1.0F - m.contrast * k;
      return {m.albedo[0] * f, m.albedo[1] * f, m.albedo[2] * f};
    }
    case TextureKind::kPalette: {
      if (m.palette_size == 0) return m.albedo;
      const auto [i, j] = textureCell(m, a, b);
      const auto& c = m.palette[hashCell(i, j) % m.palette_size];
      if (m.contrast <= 0) return c;
      // The shade from other bits of the same hash: walls and floor sharing
      // a palette still show one image, shades included.
      const int shades = m.shades > 1 ? m.shades : 4;
      const int shade = static_cast<int>((hashCell(i, j) >> 8) % static_cast<uint32_t>(shades));
      const float f =
          1.0F - m.contrast * static_cast<float>(shade) / static_cast<float>(shades - 1);
      return {c[0] * f, c[1] * f, c[2] * f};
    }
  }
  return m.albedo;
}

}  // namespace

std::array<float, 3> albedoAt(const Material& m, float a, float b) {
  const std::array<float, 3> c = texture(m, a, b);
  const float k = m.brightness;
  return {c[0] * k, c[1] * k, c[2] * k};
}

}  // namespace autochroma::sim
