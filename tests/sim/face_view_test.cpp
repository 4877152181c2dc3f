// planning::expectedView of an upright face (a border segment, a goal's back
// wall) against what the renderer draws: the box the robot predicts must be
// where the wall's pixels are, seen frontally and edge-on alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "planning/target_pose.hpp"
#include "sim/renderer.hpp"
#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// One border segment 1.5 m long along x, 12 cm tall, its face looking along y.
constexpr const char* kWorld = R"(
name: "face"
colors: "white"
field { x_min_m: -3 x_max_m: 3 y_min_m: -2 y_max_m: 2 }
objects { label: "border" color: "white" geometry: BOX width_m: 1.5 depth_m: 0.05 height_m: 0.12
          yaw_deg: 90 position { x_m: -0.75 y_m: -2.025 z_m: 0.06 } }
sim { ambient: 1 room { albedo { r: 100 g: 100 b: 100 } } }
)";

struct PixelBox {
  int x0 = 1 << 20, y0 = 1 << 20, x1 = -1, y1 = -1;  // inclusive-exclusive once filled
};

PixelBox truthBox(const RenderedView& v, int width, int height) {
  PixelBox b;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      if (v.object[static_cast<size_t>(y * width + x)] != 0) continue;
      b.x0 = std::min(b.x0, x);
      b.y0 = std::min(b.y0, y);
      b.x1 = std::max(b.x1, x + 1);
      b.y1 = std::max(b.y1, y + 1);
    }
  }
  return b;
}

TEST(FaceView, TheWallsBoxIsWhereTheRendererDrawsIt) {
  const world::World w = planning::parseWorld(kWorld, "face").value();
  const planning::WorldModel model = planning::toWorldModel(w);
  ASSERT_EQ(model.regions.size(), 1U);
  const planning::CandidateRegion& border = model.regions[0];
  ASSERT_TRUE(border.face) << "a box 30 times as wide as deep is a face";
  const Scene scene = buildScene(w).value();
  const hal::CameraIntrinsics camera;
  Renderer renderer(scene, camera);
  struct Case {
    const char* what;
    hal::Pose2D robot;
    double tilt_rad;
  };
  // Table 2's beacons_all_on_one_side looked at this segment from (1.49,
  // -1.06) at -157 deg: 23 deg off its length, its near end twice as tall
  // in the image as its centre.
  for (const Case& c : {Case{"frontal, 1.5 m", {-0.75, -0.5, -90 * kDeg}, 0.0},
                        Case{"edge-on from 2.4 m", {1.49, -1.06, -157 * kDeg}, 0.0},
                        Case{"oblique, head tilted down", {0.5, -1.2, -135 * kDeg}, -0.2},
                        Case{"close, one end behind the lens", {0.0, -1.7, -150 * kDeg}, 0.0}}) {
    SCOPED_TRACE(c.what);
    base::Random noise(1);
    RenderedView out;
    renderer.render({c.robot.x_m, c.robot.y_m, 0.18, c.robot.theta_rad, c.tilt_rad}, noise, out);
    const PixelBox truth = truthBox(out, camera.width_px, camera.height_px);
    ASSERT_GT(truth.x1, 0) << "the wall is in view";
    const planning::ExpectedView view =
        planning::expectedView(border, c.robot, camera, {0.18, 0.0, c.tilt_rad});
    ASSERT_TRUE(view.visible);
    const planning::ImageBox box = planning::clippedBox(view, camera);
    // The model is the face's mid-plane; the box is 5 cm deep, and its ends
    // and top show too when seen from the side.
    constexpr int kTolerancePx = 4;
    EXPECT_NEAR(box.x0, truth.x0, kTolerancePx);
    EXPECT_NEAR(box.x1, truth.x1, kTolerancePx);
    EXPECT_NEAR(box.y0, truth.y0, kTolerancePx);
    EXPECT_NEAR(box.y1, truth.y1, kTolerancePx);
  }
}

TEST(FaceView, TheInnerBoxHoldsOnlyTheWallSeenAtASlant) {
  const world::World w = planning::parseWorld(kWorld, "face").value();
  const planning::CandidateRegion border = planning::toWorldModel(w).regions[0];
  const Scene scene = buildScene(w).value();
  const hal::CameraIntrinsics camera;
  Renderer renderer(scene, camera);
  for (const hal::Pose2D robot :
       {hal::Pose2D{0.5, -1.2, -135 * kDeg}, hal::Pose2D{0.0, -1.7, -150 * kDeg},
        hal::Pose2D{-0.75, -1.25, -90 * kDeg}}) {
    SCOPED_TRACE(robot.theta_rad);
    base::Random noise(1);
    RenderedView out;
    renderer.render({robot.x_m, robot.y_m, 0.18, robot.theta_rad, 0.0}, noise, out);
    const planning::ExpectedView view = planning::expectedView(border, robot, camera, {0.18, 0, 0});
    ASSERT_TRUE(view.has_inner);
    const planning::ImageBox inner = planning::innerBox(view, camera);
    const planning::ImageBox whole = planning::clippedBox(view, camera);
    int wall_inside = 0, wall_in_whole = 0;
    for (int y = 0; y < camera.height_px; ++y) {
      for (int x = 0; x < camera.width_px; ++x) {
        if (out.object[static_cast<size_t>(y * camera.width_px + x)] != 0) continue;
        const auto in = [x, y](const planning::ImageBox& b) {
          return x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
        };
        wall_inside += in(inner) ? 1 : 0;
        wall_in_whole += in(whole) ? 1 : 0;
      }
    }
    // Within a pixel's rounding at its edges, the inner box is all wall; the
    // bounding box of a slanted wall is not.
    EXPECT_GE(wall_inside, 0.93 * inner.area());
    // A rectangle inside a wedge holds at most half of it; seen 60 deg off
    // its normal, with one end behind the lens, the wall is such a wedge.
    EXPECT_GE(wall_inside, 0.3 * wall_in_whole) << "and it holds a fair share of the wall";
  }
  // Seen at a slant the bounding box takes in carpet and room as well.
  const hal::Pose2D slant{0.5, -1.2, -135 * kDeg};
  const planning::ExpectedView view = planning::expectedView(border, slant, camera, {0.18, 0, 0});
  EXPECT_LT(planning::innerBox(view, camera).area(),
            0.7 * planning::clippedBox(view, camera).area());
}

TEST(FaceView, ATargetPoseLooksAtTheFaceSquarelyFromTheRobotsSide) {
  const world::World w = planning::parseWorld(kWorld, "face").value();
  // A copy: the model is a temporary.
  const planning::CandidateRegion border = planning::toWorldModel(w).regions[0];
  const planning::FieldBounds field{-3, 3, -2, 2};
  const hal::Pose2D target =
      planning::bestTargetPose(border, {1.0, -1.7, -90 * kDeg}, hal::CameraIntrinsics{}, field);
  EXPECT_NEAR(target.x_m, border.x_m, 1e-9) << "in front of its middle";
  // Near enough for the 12 cm wall to fill the level head's view to its foot
  // (0.75 m from the lens at 18 cm), not back where all 1.5 m fit (2.4 m):
  // from there it was a strip 9 px high.
  EXPECT_GT(target.y_m, border.y_m + 0.6) << "on the field's side";
  EXPECT_LT(target.y_m, border.y_m + 1.0) << "close enough to show the wall tall";
  EXPECT_NEAR(target.theta_rad, -90 * kDeg, 1e-9) << "facing it squarely";
}

}  // namespace
}  // namespace autochroma::sim
