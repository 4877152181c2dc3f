// The shipped worlds (worlds/*.textproto) and planning configurations
// (worlds/configs/*.textproto): all of them load and are complete enough to
// render and score; the lab holds the default field; lab-repainted swaps
// yellow and white; the lighting variants are their base with a schedule;
// long_first_move needs a long first move.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "base/atomic_file.hpp"
#include "planning/planner.hpp"
#include "support/default_field.hpp"
#include "world/world_file.hpp"

namespace autochroma::planning {
namespace {

namespace fs = std::filesystem;

const fs::path kWorlds = fs::path(AUTOCHROMA_SOURCE_DIR) / "worlds";

std::vector<fs::path> textprotosIn(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".textproto") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

world::World loadOrFail(const fs::path& path) {
  auto w = path.parent_path().filename() == "configs" ? loadConfig(path.string())
                                                      : loadWorld(path.string());
  EXPECT_TRUE(w) << w.error();
  return w ? std::move(w).value() : world::World{};
}

world::World world(const std::string& name) {
  return loadOrFail(kWorlds / (name + ".textproto"));
}

using Point = std::array<double, 3>;

// Points of an object the camera might see: over a PLANE, along a BOX's seen
// face (width_m), the centre otherwise.
std::vector<Point> samples(const world::Object& o) {
  const double c = std::cos(o.yaw_deg() * std::numbers::pi / 180);
  const double s = std::sin(o.yaw_deg() * std::numbers::pi / 180);
  const world::Vec3& p = o.position();
  std::vector<Point> out;
  if (o.geometry() == world::PLANE) {
    for (int i = 0; i <= 10; ++i) {
      for (int j = 0; j <= 10; ++j) {
        const double u = (i / 10.0 - 0.5) * o.width_m();
        const double v = (j / 10.0 - 0.5) * o.height_m();
        out.push_back({p.x_m() + c * u - s * v, p.y_m() + s * u + c * v, 0.0});
      }
    }
    return out;
  }
  // A tall object (a wall) is seen at its foot.
  const double z = std::min(p.z_m(), p.z_m() - o.height_m() / 2 + 0.1);
  if (o.geometry() == world::BOX) {
    for (int j = 0; j <= 4; ++j) {
      const double v = (j / 4.0 - 0.5) * o.width_m();
      out.push_back({p.x_m() - s * v, p.y_m() + c * v, z});
    }
  } else {
    out.push_back({p.x_m(), p.y_m(), z});
  }
  return out;
}

// Whether some sample of `o`, below the horizon and within 4 m, falls inside
// the camera's field of view from `view` (head level; occlusion ignored).
bool inView(const world::World& w, const world::Pose2& view, const world::Object& o) {
  const hal::CameraIntrinsics camera = cameraIntrinsics(w);
  const double heading = view.theta_deg() * std::numbers::pi / 180;
  for (const Point& q : samples(o)) {
    const double d = std::hypot(q[0] - view.x_m(), q[1] - view.y_m());
    if (d < 0.05 || d > 4.0 || q[2] > horizonHeight(w)) continue;
    const double bearing = std::remainder(
        std::atan2(q[1] - view.y_m(), q[0] - view.x_m()) - heading, 2 * std::numbers::pi);
    const double elevation = std::atan2(q[2] - cameraHeight(w), d);
    if (std::abs(bearing) < 0.45 * camera.fov_horizontal_rad &&
        std::abs(elevation) < 0.45 * camera.fov_vertical_rad) {
      return true;
    }
  }
  return false;
}

TEST(Worlds, EveryWorldIsCompleteForTheSimulator) {
  const std::vector<fs::path> files = textprotosIn(kWorlds);
  ASSERT_GE(files.size(), 4U);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const world::World w = loadOrFail(file);
    EXPECT_EQ(w.name(), file.stem().string());
    std::map<std::string, int> appearances;
    for (const world::Appearance& a : w.sim().appearance())
      ++appearances[a.object()];
    for (const world::Object& o : w.objects()) {
      EXPECT_EQ(appearances[o.label()], 1) << o.label() << " needs one appearance";
    }
    EXPECT_GE(w.sim().lights_size(), 2);
    // Noisy: the omni camera's noise_sigma, or the pinhole camera's sensor
    // noise left at its default (sim.camera, docs/simulator.md).
    const world::CameraDefects& camera = w.sim().camera();
    const bool sensor_noise = camera.has_sensor_noise() ? camera.sensor_noise() : !camera.ideal();
    EXPECT_TRUE(w.has_wheeled() ? w.sim().noise_sigma() > 0 : sensor_noise);
    // Seed 001's mazes drive a wheeled robot along a route; they learn free
    // space, not colours (WheeledWorldsTourTheirMazeFromTheMiddle).
    if (w.has_wheeled()) continue;
    EXPECT_EQ(w.localization_colors_size(), 5);
    EXPECT_GE(w.test_views_size(), 15);
    EXPECT_GE(w.test_points_size(), 5);
    for (const std::string& color : w.colors()) {
      const auto candidate = [&](const world::Object& o) {
        return o.color() == color && !o.not_a_candidate();
      };
      EXPECT_TRUE(std::any_of(w.objects().begin(), w.objects().end(), candidate))
          << color << " has no candidate region";
      int views = 0;
      for (const world::Pose2& view : w.test_views()) {
        views += std::any_of(w.objects().begin(), w.objects().end(), [&](const world::Object& o) {
          return candidate(o) && inView(w, view, o);
        });
      }
      EXPECT_GE(views, 2) << color << " is in front of too few test views";
    }
  }
}

// The route stands in for seed 001's operator: "the robot was spawned in the
// middle of the maze. Tele-operation was then used to drive around".
TEST(Worlds, WheeledWorldsTourTheirMazeFromTheMiddle) {
  int mazes = 0;
  for (const fs::path& file : textprotosIn(kWorlds)) {
    const world::World w = loadOrFail(file);
    if (!w.has_wheeled()) continue;
    SCOPED_TRACE(file.string());
    ++mazes;
    const world::Field& f = w.field();
    EXPECT_NEAR(w.start().x_m(), (f.x_min_m() + f.x_max_m()) / 2, 0.5);
    EXPECT_NEAR(w.start().y_m(), (f.y_min_m() + f.y_max_m()) / 2, 0.5);
    ASSERT_GE(w.wheeled().route_size(), 10);
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const world::Pose2& p : w.wheeled().route()) {
      x0 = std::min(x0, p.x_m());
      x1 = std::max(x1, p.x_m());
      y0 = std::min(y0, p.y_m());
      y1 = std::max(y1, p.y_m());
    }
    EXPECT_GT(x1 - x0, 0.7 * (f.x_max_m() - f.x_min_m()));
    EXPECT_GT(y1 - y0, 0.7 * (f.y_max_m() - f.y_min_m()));
    // Walls taller than the camera's viewpoint hide the floor behind them.
    const double viewpoint = omniIntrinsics(w).viewpoint_height_m;
    int walls = 0;
    for (const world::Object& o : w.objects()) {
      if (o.color() != "wall") continue;
      ++walls;
      EXPECT_GT(o.position().z_m() + o.height_m() / 2, viewpoint) << o.label();
    }
    EXPECT_GE(walls, 8);
  }
  EXPECT_GE(mazes, 2);
}

TEST(Worlds, EveryConfigLoadsAndSaysWhyItIsHard) {
  const std::vector<fs::path> files = textprotosIn(kWorlds / "configs");
  EXPECT_GE(files.size(), 15U);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const world::World w = loadOrFail(file);
    EXPECT_EQ(w.name(), file.stem().string());
    const auto config = parseConfig(base::readFile(file.string()).value(), file.string());
    ASSERT_TRUE(config) << config.error();
    EXPECT_GT(config.value().why().size(), 40U);
    EXPECT_TRUE(config.value().has_start() || config.value().placements_size() > 0);
  }
}

TEST(Worlds, WorldsAndConfigsLoadThroughOneCall) {
  // `autochroma run --world` takes either: a config comes back applied, a
  // world as it is, and a bad file's error still names it.
  const auto config = loadWorldOrConfig((kWorlds / "configs/long_first_move.textproto").string());
  ASSERT_TRUE(config) << config.error();
  EXPECT_EQ(config.value().name(), "long_first_move");
  const auto lab = loadWorldOrConfig((kWorlds / "lab.textproto").string());
  ASSERT_TRUE(lab) << lab.error();
  EXPECT_EQ(lab.value().name(), "lab");
  const fs::path bad = fs::path(::testing::TempDir()) / "bad_config.textproto";
  const std::string text = "name: \"x\"\nwhy: \"a test\"\nbase: \"no_such_world.textproto\"\n";
  ASSERT_TRUE(base::writeFileAtomically(
      bad.string(), {reinterpret_cast<const uint8_t*>(text.data()), text.size()}));
  const auto missing = loadWorldOrConfig(bad.string());
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("no_such_world"), std::string::npos) << missing.error();
}

// The world-file fuzzer starts from valid worlds, so that it explores past
// the parser into the checks.
TEST(Worlds, FuzzSeedsAreValidWorlds) {
  const fs::path corpus = fs::path(AUTOCHROMA_SOURCE_DIR) / "tests/fuzz/corpus/fuzz_world_file";
  const std::vector<fs::path> files = textprotosIn(corpus);
  EXPECT_GE(files.size(), 3U);
  for (const fs::path& file : files) {
    const auto w = loadWorld(file.string());
    EXPECT_TRUE(w) << w.error();
  }
}

TEST(Worlds, LabHoldsTheDefaultField) {
  const world::World lab = world("lab");
  const WorldModel loaded = toWorldModel(lab);
  const WorldModel expected = autochroma::testing::defaultField();
  EXPECT_EQ(loaded.colors, expected.colors);
  for (const CandidateRegion& b : expected.regions) {
    const auto a = std::find_if(loaded.regions.begin(), loaded.regions.end(),
                                [&](const CandidateRegion& r) { return r.object == b.object; });
    // The lab's field lines are objects but no candidates (too thin to learn
    // white from): they must be absent from Regions[][], not moved.
    const auto object = std::find_if(lab.objects().begin(), lab.objects().end(),
                                     [&](const world::Object& o) { return o.label() == b.object; });
    ASSERT_NE(object, lab.objects().end()) << b.object;
    if (object->not_a_candidate()) {
      EXPECT_EQ(a, loaded.regions.end()) << b.object;
      continue;
    }
    ASSERT_NE(a, loaded.regions.end()) << b.object;
    EXPECT_EQ(a->color, b.color) << b.object;
    EXPECT_DOUBLE_EQ(a->x_m, b.x_m) << b.object;
    EXPECT_DOUBLE_EQ(a->y_m, b.y_m) << b.object;
    EXPECT_DOUBLE_EQ(a->z_m, b.z_m) << b.object;
    EXPECT_DOUBLE_EQ(a->width_m, b.width_m) << b.object;
    EXPECT_DOUBLE_EQ(a->height_m, b.height_m) << b.object;
    EXPECT_EQ(a->needs, b.needs) << b.object;
  }
  const auto border =
      std::find_if(loaded.regions.begin(), loaded.regions.end(),
                   [](const CandidateRegion& r) { return r.object == "border_left_1"; });
  ASSERT_NE(border, loaded.regions.end());
  EXPECT_FALSE(border->on_floor);
  EXPECT_NEAR(border->yaw_rad, std::numbers::pi / 2, 1e-12);  // its face looks along y
  const auto carpet = std::find_if(loaded.regions.begin(), loaded.regions.end(),
                                   [](const CandidateRegion& r) { return r.object == "carpet"; });
  ASSERT_NE(carpet, loaded.regions.end());
  EXPECT_TRUE(carpet->on_floor);
  EXPECT_DOUBLE_EQ(loaded.bounds.x_max_m, 3.0);
  const hal::CameraIntrinsics camera = cameraIntrinsics(lab);
  EXPECT_EQ(camera.width_px, 208);
  EXPECT_NEAR(camera.fov_horizontal_rad, 56.9 * std::numbers::pi / 180, 1e-12);
  EXPECT_DOUBLE_EQ(cameraHeight(lab), 0.18);
  EXPECT_DOUBLE_EQ(horizonHeight(lab), 0.6);
  EXPECT_THAT(lab.localization_colors(),
              ::testing::ElementsAre("pink", "yellow", "blue", "green", "white"));
  // The room is a neutral backdrop, far from every colour's paint.
  const world::Rgb& room = lab.sim().room().albedo();
  for (const world::Appearance& a : lab.sim().appearance()) {
    const double d =
        std::hypot(a.albedo().r() - room.r(), a.albedo().g() - room.g(), a.albedo().b() - room.b());
    EXPECT_GT(d, 60) << a.object();
  }
}

std::string swapped(const std::string& color) {
  if (color == "yellow") return "white";
  if (color == "white") return "yellow";
  return color;
}

TEST(Worlds, OnlyElongatedBoxesAreSampledOnOneFace) {
  // Corridor 2's goal boxes (0.8 x 0.3 m) turn their end toward a robot
  // beside them; a robot's square body, a beacon's cylinder and a goal's
  // flat back wall do not count as such.
  const WorldModel model = toWorldModel(world("corridor2"));
  const auto find = [&](const std::string& name) {
    const auto it = std::find_if(model.regions.begin(), model.regions.end(),
                                 [&](const CandidateRegion& r) { return r.object == name; });
    EXPECT_NE(it, model.regions.end()) << name;
    return it == model.regions.end() ? CandidateRegion{} : *it;
  };
  EXPECT_TRUE(find("goal_blue").elongated_box);
  EXPECT_TRUE(find("goal_yellow").elongated_box);
  EXPECT_FALSE(find("robot_red").elongated_box);
  EXPECT_FALSE(find("beacon_pb_blue").elongated_box);
  EXPECT_FALSE(find("wall_left").elongated_box);
}

TEST(Worlds, RepaintedLabSwapsYellowAndWhite) {
  const world::World lab = world("lab");
  const world::World repainted = world("lab-repainted");
  ASSERT_EQ(lab.objects_size(), repainted.objects_size());
  EXPECT_EQ(std::vector<std::string>(lab.colors().begin(), lab.colors().end()),
            std::vector<std::string>(repainted.colors().begin(), repainted.colors().end()));
  // One paint per colour in the lab; the repainted objects wear the other one.
  std::map<std::string, std::array<double, 3>> paint;
  for (int i = 0; i < lab.objects_size(); ++i) {
    const world::Rgb& c = lab.sim().appearance(i).albedo();
    ASSERT_EQ(lab.sim().appearance(i).object(), lab.objects(i).label());
    const auto [it, fresh] = paint.emplace(lab.objects(i).color(), std::array{c.r(), c.g(), c.b()});
    EXPECT_EQ(it->second, (std::array{c.r(), c.g(), c.b()})) << lab.objects(i).label();
  }
  int swaps = 0;
  for (int i = 0; i < lab.objects_size(); ++i) {
    const world::Object& a = lab.objects(i);
    const world::Object& b = repainted.objects(i);
    SCOPED_TRACE(a.label() + " / " + b.label());
    EXPECT_EQ(b.color(), swapped(a.color()));
    swaps += b.color() != a.color();
    EXPECT_EQ(b.geometry(), a.geometry());
    EXPECT_DOUBLE_EQ(b.position().x_m(), a.position().x_m());
    EXPECT_DOUBLE_EQ(b.position().y_m(), a.position().y_m());
    EXPECT_DOUBLE_EQ(b.position().z_m(), a.position().z_m());
    EXPECT_DOUBLE_EQ(b.width_m(), a.width_m());
    EXPECT_DOUBLE_EQ(b.height_m(), a.height_m());
    EXPECT_EQ(b.needs_size(), a.needs_size());
    for (int n = 0; n < a.needs_size(); ++n)
      EXPECT_EQ(b.needs(n), swapped(a.needs(n)));
    const world::Rgb& c = repainted.sim().appearance(i).albedo();
    EXPECT_EQ(repainted.sim().appearance(i).object(), b.label());
    EXPECT_EQ((std::array{c.r(), c.g(), c.b()}), paint[b.color()]);
    // Labels follow the paint: no white object is called yellow, or the reverse.
    const std::string other = swapped(b.color());
    if (other != b.color()) {
      EXPECT_EQ(b.label().find(other), std::string::npos);
    }
  }
  EXPECT_GE(swaps, 20);
}

// World files have no include, so lab-dusk and the others are copies of their
// base: this keeps them from drifting apart.
TEST(Worlds, LightingVariantsAreTheirBaseWithASchedule) {
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"lab-lamp-off", "lab"},
      {"lab-dusk", "lab"},
      {"lab-warm", "lab"},
      {"lab-dim-slight", "lab"},
      {"corridor1-lamp-off", "corridor1"}};
  for (const auto& [name, base] : variants) {
    SCOPED_TRACE(name);
    world::World variant = world(name);
    EXPECT_GE(variant.sim().lighting_schedule_size(), 1);
    for (const world::LightingEvent& e : variant.sim().lighting_schedule())
      EXPECT_GE(e.at_s(), 100.0) << "after learning, which took 74 s (lab) and 108 s (corridor1)";
    variant.mutable_sim()->clear_lighting_schedule();
    variant.set_name(base);
    EXPECT_EQ(variant.SerializeAsString(), world(base).SerializeAsString())
        << "copy worlds/" << base << ".textproto into worlds/" << name
        << ".textproto again, keeping its name and schedule";
  }
}

// The free-space maze whose lamps change colour (issue 28) is maze-normal
// with one event: a colour change alone, with no intensity, while the robot
// drives (the change's time is the world file's reasoning; the experiment
// checks that it splits the views).
TEST(Worlds, MazeLampColourIsTheNormalMazeWithAColourChange) {
  world::World variant = world("maze-normal-lamp-colour");
  ASSERT_EQ(variant.sim().lighting_schedule_size(), 1);
  const world::LightingEvent& e = variant.sim().lighting_schedule(0);
  EXPECT_TRUE(e.has_illuminant_gain());
  EXPECT_FALSE(e.has_factor());
  EXPECT_GT(e.at_s(), 60.0);
  EXPECT_LT(e.at_s(), 100.0);
  const world::ChannelFactors& g = e.illuminant_gain();
  EXPECT_GT(g.r(), 1.0);
  EXPECT_LT(g.b(), 1.0);
  EXPECT_NEAR(0.299 * g.r() + 0.587 * g.g() + 0.114 * g.b(), 1.0, 0.02) << "equal luma";
  variant.mutable_sim()->clear_lighting_schedule();
  variant.set_name("maze-normal");
  EXPECT_EQ(variant.SerializeAsString(), world("maze-normal").SerializeAsString())
      << "copy worlds/maze-normal.textproto into worlds/maze-normal-lamp-colour.textproto "
         "again, keeping its name and schedule";
}

// How far from the start the robot's first learning opportunity is: the
// distance d(c, i) of eq. 5 to the region the planner chooses first.
double firstOpportunity_m(const world::World& w) {
  const WorldModel model = toWorldModel(w);
  const Planner planner(model);
  std::array<bool, 32> known{};
  std::array<bool, 32> pending{};
  std::fill(pending.begin(), pending.begin() + static_cast<std::ptrdiff_t>(model.colors.size()),
            true);
  const hal::Pose2D start = startPose(w);
  const auto choice = planner.bestColorToLearn(start, known, pending);
  EXPECT_TRUE(choice);
  if (!choice) return 0.0;
  const CandidateRegion& r = model.regions[static_cast<size_t>(choice->region)];
  return std::hypot(r.x_m - start.x_m, r.y_m - start.y_m);
}

TEST(Worlds, LongFirstMoveNeedsALongFirstMove) {
  EXPECT_GE(firstOpportunity_m(world("configs/long_first_move")), 4.0);
  EXPECT_LT(firstOpportunity_m(world("lab")), 1.0);
}

}  // namespace
}  // namespace autochroma::planning
