// The omnidirectional camera against its own geometry: floor points render
// where projectGround (the mirror's equations, not the renderer's ray table)
// says; beyond the rim is nothing, the centre is the robot; walls hide the
// floor behind them; lighting and noise as configured; deterministic.
#include "sim/omni_renderer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "hal/ycbcr.hpp"
#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

constexpr double kPi = std::numbers::pi;

// A wall across +x (face at x = 2.45), small red squares on a grey floor,
// ambient light only unless a test adds a lamp.
constexpr const char* kWorld = R"(
name: "omni"
colors: "wall" colors: "mark"
field { x_min_m: -3 x_max_m: 3 y_min_m: -3 y_max_m: 3 }
objects { label: "wall" color: "wall" geometry: BOX width_m: 5 depth_m: 0.1 height_m: 1.2
          position { x_m: 2.5 y_m: 0 z_m: 0.6 } }
objects { label: "m0" color: "mark" geometry: PLANE width_m: 0.2 height_m: 0.2 position { x_m: 1.0 y_m: 0.5 } }
objects { label: "m1" color: "mark" geometry: PLANE width_m: 0.2 height_m: 0.2 position { x_m: -0.8 y_m: 0.3 } }
objects { label: "m2" color: "mark" geometry: PLANE width_m: 0.2 height_m: 0.2 position { x_m: 0.4 y_m: -1.2 } }
objects { label: "m3" color: "mark" geometry: PLANE width_m: 0.2 height_m: 0.2 position { x_m: 1.9 y_m: -0.9 } }
objects { label: "m4" color: "mark" geometry: PLANE width_m: 0.2 height_m: 0.2 position { x_m: -1.5 y_m: -1.6 } }
objects { label: "m5" color: "mark" geometry: PLANE width_m: 0.2 height_m: 0.2 position { x_m: 0.0 y_m: 2.1 } }
wheeled { }
sim {
  ambient: 0.8
  noise_sigma: NOISE
  room_bounds { x_min_m: -4 x_max_m: 4 y_min_m: -4 y_max_m: 4 }
  LAMP
  floor { albedo { r: 120 g: 120 b: 120 } }
  room { albedo { r: 60 g: 60 b: 60 } }
  appearance { object: "wall" albedo { r: 90 g: 140 b: 200 } }
  appearance { object: "m0" albedo { r: 230 g: 20 b: 20 } }
  appearance { object: "m1" albedo { r: 230 g: 20 b: 20 } }
  appearance { object: "m2" albedo { r: 230 g: 20 b: 20 } }
  appearance { object: "m3" albedo { r: 230 g: 20 b: 20 } }
  appearance { object: "m4" albedo { r: 230 g: 20 b: 20 } }
  appearance { object: "m5" albedo { r: 230 g: 20 b: 20 } }
}
)";
constexpr int kMarks = 6;
constexpr int kFirstMark = 1;  // objects[1..6]

world::World testWorld(double noise = 0.0, const std::string& lamp = "") {
  std::string text = kWorld;
  text.replace(text.find("NOISE"), 5, std::to_string(noise));
  text.replace(text.find("LAMP"), 4, lamp);
  auto w = planning::parseWorld(text, "omni");
  EXPECT_TRUE(w) << w.error();
  return w.value();
}

struct Fixture {
  explicit Fixture(const world::World& w)
      : scene(buildScene(w).value()),
        omni(planning::omniIntrinsics(w)),
        renderer(scene, omni, omniBody(wheeledParams(w))) {}
  OmniView render(const hal::Pose2D& pose, uint64_t seed = 1) {
    base::Random rng(seed);
    OmniView out;
    renderer.render(pose, rng, out);
    return out;
  }
  Scene scene;
  hal::OmniIntrinsics omni;
  OmniRenderer renderer;
};

hal::Pose2D toRobot(const hal::Pose2D& robot, double x, double y) {
  const double c = std::cos(robot.theta_rad);
  const double s = std::sin(robot.theta_rad);
  const double dx = x - robot.x_m;
  const double dy = y - robot.y_m;
  return {c * dx + s * dy, -s * dx + c * dy, 0};
}

TEST(OmniRenderer, FloorPointsLandWhereProjectGroundSays) {
  const world::World w = testWorld();
  Fixture f(w);
  for (const hal::Pose2D& pose :
       {hal::Pose2D{0, 0, 0}, hal::Pose2D{0.3, -0.2, kPi / 6}, hal::Pose2D{0.5, 0.9, -2.0}}) {
    const OmniView v = f.render(pose);
    for (int m = 0; m < kMarks; ++m) {
      SCOPED_TRACE("pose theta " + std::to_string(pose.theta_rad) + ", mark " + std::to_string(m));
      const world::Vec3& c = w.objects(kFirstMark + m).position();
      const hal::Pose2D local = toRobot(pose, c.x_m(), c.y_m());
      const OmniPixel want = f.renderer.projectGround(local.x_m, local.y_m);
      double su = 0, sv = 0;
      int n = 0;
      for (int y = 0; y < v.frame.height_px; ++y) {
        for (int x = 0; x < v.frame.width_px; ++x) {
          if (v.object[static_cast<size_t>(y) * v.frame.width_px + x] != kFirstMark + m) continue;
          EXPECT_EQ(v.at(x, y), OmniClass::kFloor);
          su += x + 0.5;
          sv += y + 0.5;
          ++n;
        }
      }
      ASSERT_GE(n, 4);
      EXPECT_NEAR(su / n, want.u_px, 1.0);
      EXPECT_NEAR(sv / n, want.v_px, 1.0);
      // The pixel holding the point shows the mark: red.
      const uint8_t* px = v.frame.pixel(static_cast<int>(want.u_px), static_cast<int>(want.v_px));
      const auto rgb = hal::ycbcrToRgbExact(px[0], px[1], px[2]);
      EXPECT_GT(rgb[0], 150);
      EXPECT_LT(rgb[1], 40);
    }
  }
}

TEST(OmniRenderer, FollowsTheImageConvention) {
  const hal::OmniIntrinsics omni;
  // Forward is up, left is left, straight down is the centre.
  const OmniPixel ahead = projectGround(omni, 1.0, 0.0);
  EXPECT_NEAR(ahead.u_px, omni.center_x_px, 1e-9);
  EXPECT_LT(ahead.v_px, omni.center_y_px);
  const OmniPixel left = projectGround(omni, 0.0, 1.0);
  EXPECT_LT(left.u_px, omni.center_x_px);
  EXPECT_NEAR(left.v_px, omni.center_y_px, 1e-9);
  const OmniPixel below = projectGround(omni, 0.0, 0.0);
  EXPECT_DOUBLE_EQ(below.u_px, omni.center_x_px);
  EXPECT_DOUBLE_EQ(below.v_px, omni.center_y_px);
  // r = h tan(theta / 2): a point as far away as the viewpoint is high is
  // seen at 45 degrees; a point at the viewpoint's height on the horizon (r = h).
  EXPECT_NEAR(omni.center_y_px - projectGround(omni, 0.8, 0).v_px, 150.0 * std::tan(kPi / 8), 1e-9);
  EXPECT_NEAR(omni.center_y_px - projectPoint(omni, 3.0, 0, 0.8).v_px, 150.0, 1e-9);
}

TEST(OmniRenderer, BeyondTheRimIsBlackAndNothingTheCentreIsTheRobot) {
  Fixture f(testWorld(3.0));
  const OmniView v = f.render({0, 0, 0});
  const hal::OmniIntrinsics& o = f.omni;
  int none = 0;
  for (int y = 0; y < v.frame.height_px; ++y) {
    for (int x = 0; x < v.frame.width_px; ++x) {
      const double r = std::hypot(x + 0.5 - o.center_x_px, y + 0.5 - o.center_y_px);
      if (r > o.rim_radius_px) {
        ASSERT_EQ(v.at(x, y), OmniClass::kNone) << x << "," << y;
        const uint8_t* px = v.frame.pixel(x, y);
        ASSERT_EQ(px[0], 0);
        ASSERT_EQ(px[1], 128);
        ASSERT_EQ(px[2], 128);
        ++none;
      } else {
        ASSERT_NE(v.at(x, y), OmniClass::kNone) << x << "," << y;
      }
      if (r < o.body_mask_radius_px * 0.6) {
        ASSERT_EQ(v.at(x, y), OmniClass::kBody);
      }
    }
  }
  EXPECT_GT(none, 30000);
  // The camera's post in the middle is dark, the plate around it P2DX red.
  const auto centre = hal::ycbcrToRgbExact(v.frame.pixel(200, 200)[0], v.frame.pixel(200, 200)[1],
                                           v.frame.pixel(200, 200)[2]);
  EXPECT_LT(centre[0], 50);
  const uint8_t* plate = v.frame.pixel(200, 180);
  const auto red = hal::ycbcrToRgbExact(plate[0], plate[1], plate[2]);
  EXPECT_GT(red[0], 100);
  EXPECT_LT(red[1], 50);
}

TEST(OmniRenderer, TheRobotsTopEndsWhereItsEdgeProjects) {
  Fixture f(testWorld());
  const OmniView v = f.render({0, 0, 0.7});
  const OmniBody& body = f.renderer.body();
  const OmniPixel edge = projectPoint(f.omni, body.radius_m, 0, body.height_m);
  const double want = f.omni.center_y_px - edge.v_px;
  EXPECT_LT(want, f.omni.body_mask_radius_px);  // the mask covers it
  for (double phi = 0; phi < 2 * kPi; phi += kPi / 8) {
    double r = 0;
    while (true) {
      const int x = static_cast<int>(f.omni.center_x_px - r * std::sin(phi));
      const int y = static_cast<int>(f.omni.center_y_px - r * std::cos(phi));
      if (v.at(x, y) != OmniClass::kBody) break;
      r += 0.25;
    }
    EXPECT_NEAR(r, want, 1.5) << phi;  // pixel centres lie up to 0.71 px off the ray
  }
}

TEST(OmniRenderer, TheWallHidesTheFloorBehindIt) {
  Fixture f(testWorld());
  const OmniView v = f.render({0, 0, 0});
  const auto at = [&](double x, double y, double z) {
    const OmniPixel p = projectPoint(f.omni, x, y, z);
    return v.at(static_cast<int>(p.u_px), static_cast<int>(p.v_px));
  };
  EXPECT_EQ(at(2.0, 0, 0), OmniClass::kFloor);
  EXPECT_EQ(at(2.0, -1.0, 0), OmniClass::kFloor);
  EXPECT_EQ(at(3.0, 0, 0), OmniClass::kObstacle);  // behind the 1.2 m wall
  EXPECT_EQ(at(3.5, 1.0, 0), OmniClass::kObstacle);
  EXPECT_EQ(at(2.45, 0, 1.0), OmniClass::kObstacle);  // above the horizon
  EXPECT_EQ(at(-2.0, 0, 0), OmniClass::kFloor);       // open behind the robot
  EXPECT_EQ(at(-4.0, 0, 1.5), OmniClass::kObstacle);  // the room's wall
  // The wall pixel shows the wall's paint.
  const OmniPixel p = projectPoint(f.omni, 2.45, 0, 0.5);
  EXPECT_EQ(v.object[static_cast<size_t>(p.v_px) * 400 + static_cast<size_t>(p.u_px)], 0);
}

TEST(OmniRenderer, ShadesLikeThePinholeRenderer) {
  // Ambient 0.8 only: the floor is its albedo times 0.8.
  Fixture f(testWorld());
  const OmniView v = f.render({0, 0, 0});
  const OmniPixel p = projectGround(f.omni, -1.0, -1.0);
  const uint8_t* px = v.frame.pixel(static_cast<int>(p.u_px), static_cast<int>(p.v_px));
  const auto want = hal::rgbToYcbcrExact(96, 96, 96);
  for (int k = 0; k < 3; ++k)
    EXPECT_NEAR(px[k], want[static_cast<size_t>(k)], 1.0);
  // A lamp above the robot brightens the floor nearby more than far away.
  Fixture lit(testWorld(0.0, "lights { position { x_m: 0 y_m: 0 z_m: 2 } intensity: 1 }"));
  const OmniView l = lit.render({0, 0, 0});
  const OmniPixel near = projectGround(lit.omni, 0.5, -0.5);
  const OmniPixel far = projectGround(lit.omni, -2.0, -2.0);
  const double y_near = l.frame.pixel(static_cast<int>(near.u_px), static_cast<int>(near.v_px))[0];
  const double y_far = l.frame.pixel(static_cast<int>(far.u_px), static_cast<int>(far.v_px))[0];
  EXPECT_GT(y_near, 96 + 40);
  EXPECT_GT(y_near, y_far + 20);
}

TEST(OmniRenderer, DeterministicUnderASeedAndNoisyAsConfigured) {
  Fixture f(testWorld(4.0));
  const hal::Pose2D pose{0.2, 0.1, 1.0};
  const OmniView a = f.render(pose, 7);
  const OmniView b = f.render(pose, 7);
  const OmniView c = f.render(pose, 8);
  EXPECT_EQ(a.frame.pixels, b.frame.pixels);
  EXPECT_EQ(a.truth, b.truth);
  EXPECT_NE(a.frame.pixels, c.frame.pixels);
  EXPECT_EQ(a.truth, c.truth);
  // A second renderer of the same world draws the same frame.
  Fixture g(testWorld(4.0));
  EXPECT_EQ(g.render(pose, 7).frame.pixels, a.frame.pixels);
  // Y noise over flat floor behind the robot: 0.668 sigma.
  double sum = 0, sq = 0;
  int n = 0;
  for (int y = 260; y < 280; ++y) {
    for (int x = 190; x < 210; ++x) {
      if (a.object[static_cast<size_t>(y) * 400 + x] != kNoObject) continue;
      const double yy = a.frame.pixel(x, y)[0];
      sum += yy;
      sq += yy * yy;
      ++n;
    }
  }
  ASSERT_GT(n, 300);
  EXPECT_NEAR(std::sqrt(sq / n - (sum / n) * (sum / n)), 0.668 * 4.0, 0.5);
}

TEST(SimOmniCamera, FramesComeAtTheFrameRateWithClockTimeAndSequence) {
  const world::World w = testWorld();
  Fixture f(w);
  WheeledRobot robot(f.scene, wheeledParams(w), {0, 0, 0}, 1);
  hal::ManualClock clock(5'000'000);
  SimOmniCamera camera(f.renderer, robot, clock, 3);
  EXPECT_EQ(camera.intrinsics().width_px, 400);
  const auto first = camera.grab();
  ASSERT_TRUE(first);
  EXPECT_EQ(first->timestamp_us, 5'000'000);
  EXPECT_EQ(first->sequence, 0U);
  EXPECT_FALSE(camera.grab());  // 10 Hz: the next is due in 100 ms
  clock.advanceSeconds(0.1);
  robot.teleport({0.5, 0, 0});
  const auto second = camera.grab();
  ASSERT_TRUE(second);
  EXPECT_EQ(second->sequence, 1U);
  EXPECT_EQ(second->timestamp_us, 5'100'000);
  // It shows the robot where it is now: mark m0 at (1.0, 0.5) is 0.5 m ahead.
  const OmniPixel p = projectGround(f.omni, 0.5, 0.5);
  EXPECT_EQ(
      camera.lastView().object[static_cast<size_t>(p.v_px) * 400 + static_cast<size_t>(p.u_px)],
      kFirstMark);
  camera.setFailure(true);
  clock.advanceSeconds(0.1);
  EXPECT_FALSE(camera.grab());
  camera.setFailure(false);
  EXPECT_TRUE(camera.grab());
}

}  // namespace
}  // namespace autochroma::sim
