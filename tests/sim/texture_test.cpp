// Textures: PALETTE cells are one colour each, chosen by the shared cell
// hash, so a wall and the floor with the same palette and scale show the
// same colour sequence up to their brightness (seed 001's Map 2).
#include "sim/texture.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>

#include "hal/ycbcr.hpp"
#include "sim/omni_renderer.hpp"
#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

constexpr const char* kPalette =
    "texture: PALETTE texture_scale_m: 0.25 palette { r: 150 g: 30 b: 30 } "
    "palette { r: 30 g: 130 b: 45 } palette { r: 35 g: 55 b: 150 } "
    "palette { r: 150 g: 135 b: 30 }";

world::World paletteWorld() {
  const std::string text = std::string(R"(
name: "palette"
colors: "wall"
field { x_min_m: -3 x_max_m: 3 y_min_m: -3 y_max_m: 3 }
objects { label: "wall" color: "wall" geometry: BOX width_m: 5 depth_m: 0.1 height_m: 1.2
          position { x_m: 1.5 y_m: 0 z_m: 0.6 } }
wheeled { }
sim {
  ambient: 1
  room_bounds { x_min_m: -4 x_max_m: 4 y_min_m: -4 y_max_m: 4 }
  floor { )") + kPalette + R"( }
  appearance { object: "wall" brightness: 0.5 )" +
                           kPalette + R"( }
}
)";
  auto w = planning::parseWorld(text, "palette");
  EXPECT_TRUE(w) << w.error();
  return w.value();
}

TEST(Texture, PaletteCellsAreOneColourFromTheSharedHash) {
  const Scene scene = buildScene(paletteWorld()).value();
  const Material& floor = scene.materials[kFloorMaterial];
  ASSERT_EQ(floor.texture, TextureKind::kPalette);
  ASSERT_EQ(floor.palette_size, 4U);
  std::map<int, int> uses;
  for (int i = -20; i < 20; ++i) {
    for (int j = -20; j < 20; ++j) {
      // Anywhere in cell (i, j) shows the colour the hash picks for it.
      const auto a = albedoAt(floor, 0.25F * i + 0.01F, 0.25F * j + 0.01F);
      const auto b = albedoAt(floor, 0.25F * i + 0.24F, 0.25F * j + 0.13F);
      EXPECT_EQ(a, b);
      const uint32_t k = hashCell(i, j) % 4;
      EXPECT_EQ(a, floor.palette[k]);
      ++uses[static_cast<int>(k)];
    }
  }
  // All four colours, each roughly a quarter of the cells.
  ASSERT_EQ(uses.size(), 4U);
  for (const auto& [k, n] : uses)
    EXPECT_NEAR(n, 400, 80) << k;
}

TEST(Texture, WallAndFloorShowTheSameSequenceUpToBrightness) {
  const Scene scene = buildScene(paletteWorld()).value();
  const Material& floor = scene.materials[kFloorMaterial];
  const Material& wall = scene.materials[2];  // objects[0]
  EXPECT_FLOAT_EQ(wall.brightness, 0.5F);
  for (float a = -3.0F; a < 3.0F; a += 0.07F) {
    for (float b = 0.0F; b < 1.2F; b += 0.05F) {
      const auto f = albedoAt(floor, a, b);
      const auto w = albedoAt(wall, a, b);
      for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(w[static_cast<size_t>(c)], 0.5F * f[static_cast<size_t>(c)]);
    }
  }
}

// With a contrast, each cell takes one of `shades` levels, the same on the
// wall and the floor: the coloured maze's floor and walls still show one image.
TEST(Texture, PaletteShadesComeFromTheSameHashOnWallAndFloor) {
  Scene scene = buildScene(paletteWorld()).value();
  Material& floor = scene.materials[kFloorMaterial];
  Material& wall = scene.materials[2];
  for (Material* m : {&floor, &wall}) {
    m->contrast = 0.3F;
    m->shades = 4;
  }
  std::set<int> levels;
  for (float a = -3.0F; a < 3.0F; a += 0.07F) {
    for (float b = 0.0F; b < 1.2F; b += 0.05F) {
      const auto f = albedoAt(floor, a, b);
      const auto w = albedoAt(wall, a, b);
      for (int c = 0; c < 3; ++c)
        EXPECT_FLOAT_EQ(w[static_cast<size_t>(c)], 0.5F * f[static_cast<size_t>(c)]);
      // The shade: this cell's colour over its unshaded palette colour.
      floor.contrast = 0.0F;
      const auto plain = albedoAt(floor, a, b);
      floor.contrast = 0.3F;
      const float k = f[0] / plain[0];
      EXPECT_GE(k, 0.7F - 1e-5F);
      EXPECT_LE(k, 1.0F + 1e-5F);
      levels.insert(static_cast<int>(std::lround(k * 100)));
    }
  }
  EXPECT_EQ(levels, (std::set<int>{70, 80, 90, 100}));
}

TEST(Texture, RenderedWallAndFloorShareTheirColoursUpToBrightness) {
  // Under ambient light only, every floor pixel shows a palette colour and
  // every wall pixel one at half its brightness.
  const world::World w = paletteWorld();
  const Scene scene = buildScene(w).value();
  const Material& floor = scene.materials[kFloorMaterial];
  OmniRenderer renderer(scene, planning::omniIntrinsics(w), omniBody(wheeledParams(w)));
  base::Random rng(1);
  OmniView v;
  renderer.render({0, 0, 0}, rng, v);
  // The nearest of the palette's colours times `k`, and how far it is.
  const auto nearest = [&](const std::array<double, 3>& rgb, float k) {
    int best = -1;
    double best_d = 1e9;
    for (uint32_t c = 0; c < floor.palette_size; ++c) {
      const auto& p = floor.palette[c];
      const double d = std::hypot(rgb[0] - k * p[0], rgb[1] - k * p[1], rgb[2] - k * p[2]);
      if (d < best_d) {
        best_d = d;
        best = static_cast<int>(c);
      }
    }
    return std::pair{best, best_d};
  };
  std::set<int> floor_seen, wall_seen;
  int wall_pixels = 0;
  for (int y = 0; y < v.frame.height_px; ++y) {
    for (int x = 0; x < v.frame.width_px; ++x) {
      const uint8_t* px = v.frame.pixel(x, y);
      const auto rgb = hal::ycbcrToRgbExact(px[0], px[1], px[2]);
      const size_t i = static_cast<size_t>(y) * 400 + static_cast<size_t>(x);
      if (v.at(x, y) == OmniClass::kFloor) {
        const auto [c, d] = nearest(rgb, 1.0F);
        ASSERT_LT(d, 4.0) << x << "," << y;
        floor_seen.insert(c);
      } else if (v.at(x, y) == OmniClass::kObstacle && v.object[i] == 0) {
        const auto [c, d] = nearest(rgb, 0.5F);
        ASSERT_LT(d, 4.0) << x << "," << y;
        EXPECT_GT(nearest(rgb, 1.0F).second, 30.0);
        wall_seen.insert(c);
        ++wall_pixels;
      }
    }
  }
  EXPECT_GT(wall_pixels, 2000);
  EXPECT_EQ(floor_seen, (std::set<int>{0, 1, 2, 3}));
  EXPECT_EQ(wall_seen, floor_seen);
}

}  // namespace
}  // namespace autochroma::sim
