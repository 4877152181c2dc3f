// The renderer's lighting caches against the lighting they stand for: the
// specular lobe table against std::pow, and a cached wall's irradiance
// against the per-pixel sum over lamps.
#include "sim/light_cache.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "base/random.hpp"
#include "sim/lighting.hpp"

namespace autochroma::sim {
namespace {

TEST(SpecularLobe, MatchesPowWhereTheLobeMatters) {
  for (const float shininess : {14.0F, 30.0F, 80.0F}) {
    const SpecularLobe lobe(shininess);
    for (float c = 0.5F; c <= 1.0F; c += 0.0013F)
      EXPECT_NEAR(lobe(c), std::pow(c, shininess), 2e-4F) << shininess << " at " << c;
    EXPECT_EQ(lobe(0.49F), 0.0F);
    EXPECT_EQ(lobe(-1.0F), 0.0F);
    EXPECT_NEAR(lobe(1.0F), 1.0F, 1e-6F);
  }
}

Scene corridorScene() {
  Scene scene;
  scene.ambient = 0.2F;
  Solid wall;
  wall.shape = Shape::kBox;
  wall.center = {0.0F, 1.05F, 1.25F};
  wall.half = {5.5F, 0.05F, 1.25F};
  // Turned a little, so the cache's frame is not the world's.
  wall.cos_yaw = std::cos(0.1F);
  wall.sin_yaw = std::sin(0.1F);
  scene.solids.push_back(wall);
  Solid small = wall;
  small.half = {0.1F, 0.1F, 0.1F};
  scene.solids.push_back(small);
  for (const float x : {-3.75F, -1.25F, 1.25F, 3.75F}) {
    Lamp tube;
    tube.position = {x, 0.0F, 2.5F};
    tube.intensity = 7.5F;
    tube.half_length = 0.6F;
    tube.falloff_m = 1.0F;
    scene.lamps.push_back(tube);
  }
  return scene;
}

TEST(SolidLightCache, AWallsCachedLightIsWithinAPercentOfTheDirectSum) {
  const Scene scene = corridorScene();
  SolidLightCache cache(scene);
  ASSERT_TRUE(cache.cached(0));
  EXPECT_FALSE(cache.cached(1)) << "small objects are lit per pixel";
  const Solid& w = scene.solids[0];
  // The wall's face toward the corridor: local -y.
  const Vec3 n{w.sin_yaw, -w.cos_yaw, 0.0F};
  base::Random rng(5);
  for (int i = 0; i < 2000; ++i) {
    const float u = static_cast<float>(rng.uniform() * 2 - 1) * w.half[0];
    const float z = static_cast<float>(rng.uniform()) * 2.5F;
    const Vec3 p{w.center[0] + w.cos_yaw * u + w.sin_yaw * w.half[1],
                 w.center[1] + w.sin_yaw * u - w.cos_yaw * w.half[1], z};
    const float direct = irradiance(scene, p, n, 2);
    EXPECT_NEAR(cache.at(scene, 0, p, n, 2), direct, 0.01F * direct + 1e-3F) << u << ", " << z;
  }
}

TEST(SolidLightCache, ALookupDoesNotDependOnWhatWasLookedUpBefore) {
  const Scene scene = corridorScene();
  const Solid& w = scene.solids[0];
  const Vec3 n{w.sin_yaw, -w.cos_yaw, 0.0F};
  const auto onWall = [&](float u, float z) {
    return Vec3{w.center[0] + w.cos_yaw * u + w.sin_yaw * w.half[1],
                w.center[1] + w.sin_yaw * u - w.cos_yaw * w.half[1], z};
  };
  SolidLightCache a(scene);
  SolidLightCache b(scene);
  // One point looked up after different neighbours filled the cache.
  (void)a.at(scene, 0, onWall(0.51F, 1.01F), n, 2);
  (void)b.at(scene, 0, onWall(0.58F, 1.08F), n, 2);
  EXPECT_EQ(a.at(scene, 0, onWall(0.54F, 1.04F), n, 2), b.at(scene, 0, onWall(0.54F, 1.04F), n, 2));
}

}  // namespace
}  // namespace autochroma::sim
