// The parts both renderers share: the sensor noise, the pixel encoding, the
// room and floor closing a ray, the floor patch lookup, and the shader's
// choice of material, light and ground truth.
#include "sim/surface_shading.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "hal/ycbcr.hpp"
#include "sim/pixel_encoding.hpp"
#include "sim/sensor_noise.hpp"

namespace autochroma::sim {
namespace {

TEST(SensorNoise, StandardNormalFromTheGenerator) {
  base::Random rng(3);
  SensorNoise noise(rng);
  constexpr int kDraws = 200000;
  double sum = 0;
  double sum2 = 0;
  float largest = 0;
  for (int i = 0; i < kDraws; ++i) {
    const float x = noise.next();
    sum += x;
    sum2 += static_cast<double>(x) * x;
    largest = std::max(largest, std::abs(x));
  }
  const double mean = sum / kDraws;
  EXPECT_NEAR(mean, 0.0, 0.01);
  EXPECT_NEAR(std::sqrt(sum2 / kDraws - mean * mean), 1.0, 0.01);
  EXPECT_LE(largest, 510.0F / 147.80F);
}

TEST(SensorNoise, TwoValuesPerDrawInOrder) {
  base::Random a(11);
  base::Random b(11);
  SensorNoise noise(a);
  const uint64_t bits = b.next();
  const auto value = [](uint32_t w) {
    const int sum =
        static_cast<int>((w & 0xFF) + ((w >> 8) & 0xFF) + ((w >> 16) & 0xFF) + (w >> 24));
    return static_cast<float>(sum - 510) * (1.0F / 147.80F);
  };
  EXPECT_EQ(noise.next(), value(static_cast<uint32_t>(bits)));
  EXPECT_EQ(noise.next(), value(static_cast<uint32_t>(bits >> 32)));
  // The third value comes from the next draw.
  EXPECT_EQ(noise.next(), value(static_cast<uint32_t>(b.next())));
}

TEST(PixelEncoding, ClampsThenEncodesBt601) {
  uint8_t px[3];
  encodeYcbcr(-40.0F, 0.0F, -1.0F, px);
  EXPECT_EQ(px[0], 0);
  EXPECT_EQ(px[1], 128);
  EXPECT_EQ(px[2], 128);
  encodeYcbcr(300.0F, 255.0F, 1000.0F, px);
  EXPECT_EQ(px[0], 255);
  EXPECT_EQ(px[1], 128);
  EXPECT_EQ(px[2], 128);
  encodeYcbcr(200.0F, 40.0F, 30.0F, px);
  const auto ycc = hal::rgbToYcbcrExact(200.0F, 40.0F, 30.0F);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(px[c], toByte(static_cast<float>(ycc[static_cast<size_t>(c)]))) << c;
}

TEST(PixelEncoding, ExposureAddsHighlightAndNoiseRedFirst) {
  base::Random a(5);
  base::Random b(5);
  SensorNoise noise(a);
  SensorNoise same(b);
  uint8_t px[3];
  exposePixel({100, 50, 20}, 1.5F, 10.0F, 4.0F, noise, px);
  const float r = 100 * 1.5F + 10.0F + 4.0F * same.next();
  const float g = 50 * 1.5F + 10.0F + 4.0F * same.next();
  const float bl = 20 * 1.5F + 10.0F + 4.0F * same.next();
  uint8_t expected[3];
  encodeYcbcr(r, g, bl, expected);
  for (int c = 0; c < 3; ++c)
    EXPECT_EQ(px[c], expected[c]) << c;
}

TEST(CloseInRoom, FloorBelowWallsAroundCeilingAbove) {
  Scene scene;  // room x in [-4, 4], y in [-3, 3], 2.5 m high
  const Vec3 o{1, 0, 0.5F};
  const RayEnd down = closeInRoom(scene, o, {1, 0, -1});
  EXPECT_EQ(down.kind, SurfaceKind::kFloor);
  EXPECT_FLOAT_EQ(down.t, 0.5F);
  EXPECT_FLOAT_EQ(down.normal.z, 1.0F);
  const RayEnd ahead = closeInRoom(scene, o, {1, 0, 0});
  EXPECT_EQ(ahead.kind, SurfaceKind::kRoom);
  EXPECT_FLOAT_EQ(ahead.t, 3.0F);
  EXPECT_FLOAT_EQ(ahead.normal.x, -1.0F);
  const RayEnd left = closeInRoom(scene, o, {0.1F, 1, 0});
  EXPECT_FLOAT_EQ(left.t, 3.0F);
  EXPECT_FLOAT_EQ(left.normal.y, -1.0F);
  const RayEnd up = closeInRoom(scene, o, {0, 0, 2});
  EXPECT_FLOAT_EQ(up.t, 1.0F);
  EXPECT_FLOAT_EQ(up.normal.z, -1.0F);
}

TEST(FloorPatchAt, FirstCoveringPatchInItsOwnFrame) {
  Scene scene;
  FloorPatch small;  // a 0.2 x 0.2 m square at (1, 0)
  small.cx = 1;
  small.half_x = small.half_y = 0.1F;
  FloorPatch turned;  // 2 m x 0.2 m, turned 90 degrees: along y
  turned.cos_yaw = 0;
  turned.sin_yaw = 1;
  turned.cx = 1;
  turned.half_x = 1;
  turned.half_y = 0.1F;
  scene.patches = {small, turned};
  EXPECT_EQ(floorPatchAt(scene, 1.05F, 0.05F), 0);
  EXPECT_EQ(floorPatchAt(scene, 1.0F, 0.8F), 1);
  EXPECT_EQ(floorPatchAt(scene, 1.5F, 0.0F), kNoPatch);
}

TEST(SurfaceShader, MaterialLightAndTruthPerSurface) {
  Scene scene;
  scene.ambient = 0.5F;
  scene.materials.resize(3);
  scene.materials[kFloorMaterial].albedo = {100, 100, 100};
  scene.materials[kRoomMaterial].albedo = {200, 200, 200};
  scene.materials[2].albedo = {10, 20, 30};
  scene.materials[2].specular = 0.5F;
  FloorPatch mat;
  mat.half_x = mat.half_y = 0.5F;
  mat.label = 4;
  mat.object = 7;
  mat.material = 2;
  scene.patches = {mat};
  SurfaceShader shader(scene, 0.04F);

  RayEnd floor;
  floor.kind = SurfaceKind::kFloor;
  floor.normal = {0, 0, 1};
  const SurfacePoint on_mat = shader.shade(scene, floor, {0.1F, 0.1F, 0});
  EXPECT_EQ(on_mat.material, &scene.materials[2]);
  EXPECT_EQ(on_mat.label, 4);
  EXPECT_EQ(on_mat.object, 7);
  EXPECT_TRUE(on_mat.glossy());
  EXPECT_NEAR(on_mat.irradiance, 0.5F, 1e-5);  // ambient only: no lamps
  EXPECT_FLOAT_EQ(on_mat.albedo[2], 30.0F);
  EXPECT_FLOAT_EQ(shader.highlight(scene, on_mat, {0.1F, 0.1F, 0}, {0, 0, 1}, {0, 0, 1}), 0.0F);

  const SurfacePoint bare = shader.shade(scene, floor, {2, 2, 0});
  EXPECT_EQ(bare.material, &scene.materials[kFloorMaterial]);
  EXPECT_EQ(bare.label, kNoLabel);
  EXPECT_EQ(bare.object, kNoObject);
  EXPECT_FALSE(bare.glossy());

  RayEnd wall;
  wall.normal = {-1, 0, 0};
  const SurfacePoint room = shader.shade(scene, wall, {4, 0, 1});
  EXPECT_EQ(room.material, &scene.materials[kRoomMaterial]);
  EXPECT_EQ(room.object, kNoObject);
  EXPECT_FLOAT_EQ(room.irradiance, 0.5F);
  EXPECT_FLOAT_EQ(room.albedo[0], 200.0F);
}

}  // namespace
}  // namespace autochroma::sim
