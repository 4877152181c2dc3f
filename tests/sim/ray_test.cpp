// Ray-primitive intersection: distances and normals of the shapes worlds are
// made of, including rotated boxes, caps and rays that start inside.
#include "sim/ray.hpp"

#include <gtest/gtest.h>

#include <numbers>

namespace autochroma::sim {
namespace {

Solid box(float cx, float cy, float cz, float hx, float hy, float hz, float yaw = 0) {
  Solid s;
  s.shape = Shape::kBox;
  s.center = {cx, cy, cz};
  s.cos_yaw = std::cos(yaw);
  s.sin_yaw = std::sin(yaw);
  s.half = {hx, hy, hz};
  return s;
}

TEST(Ray, HitsTheNearFaceOfABox) {
  const Solid s = box(3, 0, 0.5F, 0.5F, 1, 0.5F);
  Hit hit;
  ASSERT_TRUE(intersect(s, {0, 0, 0.5F}, {1, 0, 0}, 1e-4F, 100, hit));
  EXPECT_NEAR(hit.t, 2.5F, 1e-5F);
  EXPECT_NEAR(hit.normal.x, -1, 1e-6F);
  // Beside it, above it and behind the origin: misses.
  EXPECT_FALSE(intersect(s, {0, 1.5F, 0.5F}, {1, 0, 0}, 1e-4F, 100, hit));
  EXPECT_FALSE(intersect(s, {0, 0, 1.2F}, {1, 0, 0}, 1e-4F, 100, hit));
  EXPECT_FALSE(intersect(s, {0, 0, 0.5F}, {-1, 0, 0}, 1e-4F, 100, hit));
  // Farther than t_max: not a hit.
  EXPECT_FALSE(intersect(s, {0, 0, 0.5F}, {1, 0, 0}, 1e-4F, 2.0F, hit));
}

TEST(Ray, RotatedBoxShowsItsRotatedFace) {
  // A thin box turned 90 degrees: its long side now runs along x.
  const Solid s = box(0, 2, 0.5F, 1, 0.1F, 0.5F, std::numbers::pi_v<float> / 2);
  Hit hit;
  ASSERT_TRUE(intersect(s, {0, 0, 0.5F}, {0, 1, 0}, 1e-4F, 100, hit));
  EXPECT_NEAR(hit.t, 1.0F, 1e-5F);  // the long half (1 m) now lies along y
  EXPECT_NEAR(hit.normal.y, -1, 1e-5F);
}

TEST(Ray, StartingInsideASolidDoesNotHitIt) {
  const Solid s = box(0, 0, 0, 1, 1, 1);
  Hit hit;
  EXPECT_FALSE(intersect(s, {0, 0, 0}, {1, 0, 0}, 1e-4F, 100, hit));
}

TEST(Ray, CylinderSideAndCap) {
  Solid s;
  s.shape = Shape::kCylinder;
  s.center = {2, 0, 0.3F};
  s.half = {0.1F, 0.1F, 0.05F};
  Hit hit;
  ASSERT_TRUE(intersect(s, {0, 0, 0.3F}, {1, 0, 0}, 1e-4F, 100, hit));
  EXPECT_NEAR(hit.t, 1.9F, 1e-5F);
  EXPECT_NEAR(hit.normal.x, -1, 1e-5F);
  // From straight above: the top cap, normal up.
  ASSERT_TRUE(intersect(s, {2, 0, 1}, {0, 0, -1}, 1e-4F, 100, hit));
  EXPECT_NEAR(hit.t, 0.65F, 1e-5F);
  EXPECT_NEAR(hit.normal.z, 1, 1e-6F);
  // Just over the top edge: a miss.
  EXPECT_FALSE(intersect(s, {0, 0, 0.36F}, {1, 0, 0}, 1e-4F, 100, hit));
}

TEST(Ray, SphereNormalIsRadial) {
  Solid s;
  s.shape = Shape::kSphere;
  s.center = {1, 1, 0.04F};
  s.half = {0.04F, 0.04F, 0.04F};
  Hit hit;
  ASSERT_TRUE(intersect(s, {0, 1, 0.04F}, {1, 0, 0}, 1e-4F, 100, hit));
  EXPECT_NEAR(hit.t, 0.96F, 1e-5F);
  EXPECT_NEAR(hit.normal.x, -1, 1e-5F);
  EXPECT_FALSE(intersect(s, {0, 1.05F, 0.04F}, {1, 0, 0}, 1e-4F, 100, hit));
}

TEST(Ray, OccludedSegments) {
  const std::vector<Solid> solids{box(1, 0, 0.5F, 0.2F, 0.2F, 0.5F)};
  EXPECT_TRUE(occluded(solids, {0, 0, 0}, {2, 0, 1}));
  EXPECT_FALSE(occluded(solids, {0, 1, 0}, {2, 1, 1}));
  // The segment ends before the box.
  EXPECT_FALSE(occluded(solids, {0, 0, 0.2F}, {0.5F, 0, 0.2F}));
}

}  // namespace
}  // namespace autochroma::sim
