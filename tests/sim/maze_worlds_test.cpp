// Seed 001's two mazes: they load, render and scan; the operator's route
// tours every cell; the normal maze shows one floor in many shades; the
// colored maze's walls match the floor in normalised RGB and bracket it in
// RGB; bad wheeled-robot input is refused, naming the field.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "base/atomic_file.hpp"
#include "hal/ycbcr.hpp"
#include "sim/laser_scanner.hpp"
#include "sim/omni_renderer.hpp"
#include "sim/wheeled_robot.hpp"
#include "world/world_file.hpp"

namespace autochroma::sim {
namespace {

std::string path(const std::string& name) {
  return std::string(AUTOCHROMA_SOURCE_DIR) + "/worlds/" + name + ".textproto";
}

world::World maze(const std::string& name) {
  auto w = planning::loadWorld(path(name));
  EXPECT_TRUE(w) << w.error();
  return w ? std::move(w).value() : world::World{};
}

// A robot in a maze with its camera and laser; frames along the route.
struct MazeRun {
  explicit MazeRun(const std::string& name)
      : world(maze(name)),
        scene(buildScene(world).value()),
        params(wheeledParams(world)),
        renderer(scene, planning::omniIntrinsics(world), omniBody(params)),
        robot(scene, params, planning::startPose(world), 11),
        laser(scene, laserParams(world), robot, clock, 12) {}

  // Drives the route, calling `frame` every `every_s` of simulated time.
  template <typename F>
  bool tour(double every_s, F&& frame, int* stalls = nullptr) {
    RouteOperator op = routeOperator(world, params);
    double next = 0;
    for (int step = 0; step < 20000 && !op.done(); ++step) {
      robot.walk(op.command(robot.truePose()));
      robot.advance(0.05);
      clock.advanceSeconds(0.05);
      if (stalls != nullptr && robot.stalled()) ++*stalls;
      if (step * 0.05 >= next) {
        frame();
        next += every_s;
      }
    }
    return op.done();
  }

  world::World world;
  Scene scene;
  WheeledParams params;
  OmniRenderer renderer;
  hal::ManualClock clock;
  WheeledRobot robot;
  SimLaser laser;
};

std::array<double, 3> rgbAt(const OmniView& v, size_t i) {
  const uint8_t* px = v.frame.pixels.data() + 3 * i;
  return hal::ycbcrToRgbExact(px[0], px[1], px[2]);
}

TEST(MazeWorlds, BothLoadRenderAndScanFromTheMiddle) {
  for (const std::string name : {"maze-normal", "maze-colored"}) {
    SCOPED_TRACE(name);
    MazeRun run(name);
    EXPECT_NEAR(run.robot.truePose().x_m, 0.0, 0.5);
    EXPECT_NEAR(run.robot.truePose().y_m, 0.0, 0.5);
    base::Random rng(1);
    OmniView v;
    run.renderer.render(run.robot.truePose(), rng, v);
    std::map<OmniClass, int> count;
    for (uint8_t t : v.truth)
      ++count[static_cast<OmniClass>(t)];
    EXPECT_GT(count[OmniClass::kFloor], 20000);
    EXPECT_GT(count[OmniClass::kObstacle], 20000);
    EXPECT_GT(count[OmniClass::kBody], 2000);
    EXPECT_GT(count[OmniClass::kNone], 30000);
    hal::RangeScan scan;
    ASSERT_TRUE(run.laser.read(scan));
    EXPECT_TRUE(scan.valid);
    EXPECT_EQ(scan.ranges_m.size(), 361U);
    // Inside the maze every beam meets a wall well within 8 m.
    EXPECT_LT(*std::max_element(scan.ranges_m.begin(), scan.ranges_m.end()), 8.0F);
    EXPECT_GT(*std::min_element(scan.ranges_m.begin(), scan.ranges_m.end()), 0.3F);
  }
}

TEST(MazeWorlds, TheOperatorToursEveryCellWithoutTouchingAWall) {
  MazeRun run("maze-normal");
  std::vector<hal::Pose2D> path;
  int stalls = 0;
  ASSERT_TRUE(run.tour(
      0.5, [&] { path.push_back(run.robot.truePose()); }, &stalls));
  EXPECT_EQ(stalls, 0);
  // Every cell of the 5 x 5 maze is visited.
  const double xs[] = {-4.0, -2.2, -0.8, 0.8, 2.4, 4.0};
  const double ys[] = {-4.0, -2.4, -1.0, 1.0, 2.6, 4.0};
  std::set<int> cells;
  for (const hal::Pose2D& p : path) {
    int i = 0, j = 0;
    while (i < 4 && p.x_m > xs[i + 1])
      ++i;
    while (j < 4 && p.y_m > ys[j + 1])
      ++j;
    cells.insert(i * 5 + j);
  }
  EXPECT_EQ(cells.size(), 25U);
}

// Floor and wall pixels of frames along the route.
struct Pixels {
  std::vector<std::array<double, 3>> floor;
  std::vector<std::array<double, 3>> wall;
  std::vector<float> wall_brightness;  // the wall's material brightness
};

Pixels sample(MazeRun& run, double every_s) {
  Pixels out;
  base::Random rng(5);
  OmniView v;
  run.tour(every_s, [&] {
    run.renderer.render(run.robot.truePose(), rng, v);
    for (size_t i = 0; i < v.truth.size(); i += 7) {
      const auto t = static_cast<OmniClass>(v.truth[i]);
      if (t == OmniClass::kFloor) out.floor.push_back(rgbAt(v, i));
      if (t == OmniClass::kObstacle && v.object[i] != kNoObject) {
        out.wall.push_back(rgbAt(v, i));
        const Solid& s = *std::find_if(run.scene.solids.begin(), run.scene.solids.end(),
                                       [&](const Solid& q) { return q.object == v.object[i]; });
        out.wall_brightness.push_back(run.scene.materials[s.material].brightness);
      }
    }
  });
  return out;
}

double percentile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * static_cast<double>(v.size() - 1))];
}

TEST(MazeWorlds, TheNormalMazeShowsOneFloorInManyShades) {
  MazeRun run("maze-normal");
  const Pixels px = sample(run, 20.0);
  ASSERT_GT(px.floor.size(), 10000U);
  std::vector<double> floor_y, floor_r, wall_r;
  for (const auto& c : px.floor) {
    floor_y.push_back(c[0] + c[1] + c[2]);
    floor_r.push_back(c[0] / std::max(1.0, c[0] + c[1] + c[2]));
  }
  for (const auto& c : px.wall)
    wall_r.push_back(c[0] / std::max(1.0, c[0] + c[1] + c[2]));
  // The lamps and shadows spread the floor's intensity widely ...
  EXPECT_GT(percentile(floor_y, 0.9) / percentile(floor_y, 0.1), 1.8);
  // ... while its chromaticity stays apart from the walls'.
  EXPECT_GT(percentile(floor_r, 0.5) - percentile(wall_r, 0.5), 0.03);
}

TEST(MazeWorlds, TheColoredMazesWallsMatchTheFloorInNormalisedRgbAndBracketItInRgb) {
  MazeRun run("maze-colored");
  const Pixels px = sample(run, 20.0);
  ASSERT_GT(px.floor.size(), 10000U);
  // Normalised RGB: bins of 0.05 in (r, g); nearly every wall pixel falls in a
  // bin the floor fills too.
  std::map<std::pair<int, int>, int> floor_bins;
  const auto bin = [](const std::array<double, 3>& c) {
    const double s = std::max(1.0, c[0] + c[1] + c[2]);
    return std::pair{static_cast<int>(c[0] / s / 0.05), static_cast<int>(c[1] / s / 0.05)};
  };
  for (const auto& c : px.floor)
    ++floor_bins[bin(c)];
  int shared = 0;
  for (const auto& c : px.wall) {
    const auto it = floor_bins.find(bin(c));
    shared += it != floor_bins.end() && it->second * 500 > static_cast<int>(px.floor.size());
  }
  EXPECT_GT(shared, 0.85 * static_cast<double>(px.wall.size()));
  // RGB: the floor's intensity lies between the dark walls' and the bright walls'.
  std::vector<double> floor_i, dark_i, bright_i;
  for (const auto& c : px.floor)
    floor_i.push_back(c[0] + c[1] + c[2]);
  for (size_t i = 0; i < px.wall.size(); ++i) {
    const double s = px.wall[i][0] + px.wall[i][1] + px.wall[i][2];
    (px.wall_brightness[i] > 1.0F ? bright_i : dark_i).push_back(s);
  }
  ASSERT_GT(dark_i.size(), 1000U);
  ASSERT_GT(bright_i.size(), 1000U);
  EXPECT_LT(percentile(dark_i, 0.5), 0.8 * percentile(floor_i, 0.5));
  EXPECT_GT(percentile(bright_i, 0.5), 1.2 * percentile(floor_i, 0.5));
}

// The maze's text with `from` replaced by `to` (which must be there).
std::string edited(const std::string& from, const std::string& to) {
  std::string text = base::readFile(path("maze-normal")).value();
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string errorOf(const std::string& text) {
  const auto w = planning::parseWorld(text, "maze-normal.textproto");
  return w ? std::string("(loaded)") : w.error();
}

TEST(MazeWorlds, BadWheeledRobotInputIsRefusedNamingTheField) {
  const auto expectError = [](const std::string& text, const std::string& want) {
    const std::string error = errorOf(text);
    EXPECT_NE(error.find("maze-normal.textproto: "), std::string::npos) << error;
    EXPECT_NE(error.find(want), std::string::npos) << error;
  };
  expectError(edited("max_range_m: 8", "max_range_m: -1"),
              "wheeled.laser.max_range_m: must be >= 0");
  expectError(edited("range_sigma_m: 0.01", "range_sigma_m: -0.01"),
              "wheeled.laser.range_sigma_m: must be >= 0");
  expectError(edited("step_deg: 0.5", "step_deg: 20"), "wheeled.laser.step_deg");
  expectError(edited("slippage: 0.03", "slippage: 1.5"), "wheeled.motion.slippage");
  expectError(edited("body_mask_radius_px: 40", "body_mask_radius_px: 20"),
              "wheeled.omni.body_mask_radius_px: 20 px does not cover the robot's top");
  expectError(edited("rim_radius_px: 195", "rim_radius_px: 30"),
              "wheeled.omni.body_mask_radius_px: must be less than rim_radius_px");
  expectError(edited("body_height_m: 0.25", "body_height_m: 0.9"), "wheeled.body_height_m");
  // A waypoint the body cannot reach without scraping a wall.
  expectError(edited("wheeled {", "wheeled {\n  route { x_m: -1.5 y_m: 0 }"),
              "wheeled.route[0]: the way from start passes within 0.25 m "
              "(wheeled.body_radius_m) of objects[6] \"wall_03\"");
  expectError(edited("wheeled {", "wheeled {\n  route { x_m: 9 y_m: 0 }"),
              "wheeled.route[0]: outside the field");
  // A PALETTE texture without colours, or with too many, or out of range.
  expectError(edited("texture: CARPET texture_scale_m: 0.06", "texture: PALETTE"),
              "sim.floor.palette: a PALETTE texture needs 1 to 16 colours, not 0");
  std::string many;
  for (int i = 0; i < 17; ++i)
    many += " palette { r: 1 g: 2 b: 3 }";
  expectError(edited("texture: CARPET texture_scale_m: 0.06", "texture: PALETTE" + many),
              "sim.floor.palette: a PALETTE texture needs 1 to 16 colours, not 17");
  expectError(edited("texture: CARPET texture_scale_m: 0.06",
                     "texture: PALETTE palette { r: 300 g: 2 b: 3 }"),
              "sim.floor.palette[0].r: must be in [0, 255]");
  expectError(edited("floor { albedo", "floor { brightness: -1 albedo"),
              "sim.floor.brightness: must be in [0, 10]");
  // Parse errors name the line.
  const std::string bad = errorOf(edited("max_range_m: 8", "max_rang_m: 8"));
  EXPECT_NE(bad.find("maze-normal.textproto:"), std::string::npos) << bad;
  EXPECT_NE(bad.find("max_rang_m"), std::string::npos) << bad;
}

}  // namespace
}  // namespace autochroma::sim
