// Seed 001 end to end on the simulator HAL: the wheeled robot drives the
// normal maze's route with its omnidirectional camera and laser, and the
// free-space machine collects, labels, trains, validates and publishes. Judged
// against the laser's labels (the paper's measure) and the renderer's ground
// truth, and then as a camera-only robot that loads the saved model.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "app/sim/sim_freespace_run.hpp"
#include "freespace/laser_labeler.hpp"
#include "freespace/model_file.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

const std::string kMazeNormal = std::string(AUTOCHROMA_WORLDS_DIR) + "/maze-normal.textproto";

world::World loadWorld(const std::string& path) {
  auto w = planning::loadWorld(path);
  EXPECT_TRUE(w.ok()) << w.error();
  return w.ok() ? w.value() : world::World{};
}

// One default run of the normal maze at seed 1, shared by the tests that only
// look at it (a run costs seconds).
const FreeSpaceRun& defaultRun() {
  static const FreeSpaceRun run = [] {
    auto r = runFreeSpace(loadWorld(kMazeNormal), FreeSpaceRunOptions{});
    EXPECT_TRUE(r.ok()) << r.error();
    return r.ok() ? std::move(r).value() : FreeSpaceRun{};
  }();
  return run;
}

size_t viewCount(const FreeSpaceRun& run) {
  return run.train.size() + run.held_out.size() + run.test.size();
}

TEST(FreeSpaceRun, LearnsTheNormalMazeAndScoresWellOnTestViews) {
  const FreeSpaceRun& run = defaultRun();
  EXPECT_EQ(run.world, "maze-normal");
  ASSERT_TRUE(run.ok) << run.final_state << ": " << run.error;
  EXPECT_EQ(run.final_state, "Done");
  EXPECT_TRUE(run.classifier.trained());
  EXPECT_GT(run.classifier.theta(), 0.0);
  EXPECT_FALSE(run.test.empty());
  EXPECT_FALSE(run.train.empty());
  EXPECT_GT(run.travelled_m, 10.0);
  RecordProperty("test_f_vs_laser", std::to_string(run.test_scores.laser.f()));
  RecordProperty("test_f_vs_truth", std::to_string(run.test_scores.truth.f()));
  RecordProperty("labels_f_vs_truth", std::to_string(run.label_quality.truth.f()));
  // The model against the laser's labels on views from the second half.
  EXPECT_GE(run.test_scores.laser.f(), 0.7) << "precision " << run.test_scores.laser.precision()
                                            << " recall " << run.test_scores.laser.recall();
  EXPECT_GT(run.test_scores.laser.total(), 10000U);
  // The laser's labels against the renderer's ground truth.
  EXPECT_GE(run.label_quality.truth.f(), 0.9) << "precision " << run.label_quality.truth.precision()
                                              << " recall " << run.label_quality.truth.recall();
  EXPECT_GT(run.label_quality.truth.total(), 10000U);
}

TEST(FreeSpaceRun, NoKeptViewCountsTheRobotsOwnBody) {
  const FreeSpaceRun& run = defaultRun();
  ASSERT_TRUE(run.ok) << run.error;
  ASSERT_FALSE(run.valid.empty());
  ASSERT_GT(viewCount(run), 0U);
  const world::World w = loadWorld(kMazeNormal);
  const double body_m = w.wheeled().body_radius_m();
  ASSERT_GT(body_m, 0.0);
  // Geometrically: no valid pixel sees floor under the body's disc.
  const double mpp = run.bird_eye_metres_per_px;
  const double half = run.valid.cols / 2.0;
  int inside_body = 0;
  for (int row = 0; row < run.valid.rows; ++row) {
    for (int col = 0; col < run.valid.cols; ++col) {
      const double r_m = std::hypot(row + 0.5 - half, col + 0.5 - half) * mpp;
      if (r_m > body_m) continue;
      ++inside_body;
      EXPECT_EQ(run.valid.at<uint8_t>(row, col), 0) << row << "," << col;
    }
  }
  EXPECT_GT(inside_body, 100);
  EXPECT_GT(cv::countNonZero(run.valid), run.valid.rows * run.valid.cols / 2);
  // And against the renderer: wherever the mask says floor can be seen, the
  // truth says floor or obstacle, never the body (which it maps to unknown).
  for (const auto* set : {&run.train, &run.held_out, &run.test}) {
    for (const freespace::LabelledView& v : *set) {
      ASSERT_FALSE(v.truth.empty());
      ASSERT_EQ(v.truth.size(), run.valid.size());
      const int seen_unknown =
          cv::countNonZero((run.valid != 0) & (v.truth == freespace::kUnknown));
      EXPECT_EQ(seen_unknown, 0) << "view at " << v.route_m << " m";
      // The laser's labels, too, are only ever about floor.
      EXPECT_EQ(v.labels.size(), run.valid.size());
    }
  }
}

TEST(FreeSpaceRun, TheSameWorldAndSeedGiveTheSameScores) {
  const FreeSpaceRun& a = defaultRun();
  auto again = runFreeSpace(loadWorld(kMazeNormal), FreeSpaceRunOptions{});
  ASSERT_TRUE(again.ok()) << again.error();
  const FreeSpaceRun& b = again.value();
  EXPECT_EQ(a.final_state, b.final_state);
  EXPECT_EQ(a.transitions.size(), b.transitions.size());
  EXPECT_EQ(a.sim_time_s, b.sim_time_s);
  EXPECT_EQ(a.travelled_m, b.travelled_m);
  EXPECT_EQ(a.test_scores.laser, b.test_scores.laser);
  EXPECT_EQ(a.test_scores.truth, b.test_scores.truth);
  EXPECT_EQ(a.label_quality.truth, b.label_quality.truth);
  EXPECT_EQ(a.classifier.theta(), b.classifier.theta());
  EXPECT_EQ(a.classifier.toMessage().SerializeAsString(),
            b.classifier.toMessage().SerializeAsString());
  ASSERT_EQ(a.test.size(), b.test.size());
  for (size_t i = 0; i < a.test.size(); ++i) {
    EXPECT_EQ(a.test[i].route_m, b.test[i].route_m);
    EXPECT_EQ(cv::countNonZero(a.test[i].labels != b.test[i].labels), 0) << i;
  }
}

TEST(FreeSpaceRun, RefusesAWorldWithoutAWheeledRobot) {
  // The lab is Algorithm 1's world: a legged robot, no wheels, no route.
  const world::World lab = loadWorld(std::string(AUTOCHROMA_WORLDS_DIR) + "/lab.textproto");
  ASSERT_FALSE(lab.has_wheeled());
  auto r = runFreeSpace(lab, FreeSpaceRunOptions{});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().rfind("lab: ", 0), 0U) << r.error();
  EXPECT_NE(r.error().find("wheeled"), std::string::npos) << r.error();

  world::World maze = loadWorld(kMazeNormal);
  maze.set_name("stripped-maze");
  maze.clear_wheeled();
  auto stripped = runFreeSpace(maze, FreeSpaceRunOptions{});
  ASSERT_FALSE(stripped.ok());
  EXPECT_EQ(stripped.error().rfind("stripped-maze: ", 0), 0U) << stripped.error();
  EXPECT_NE(stripped.error().find("wheeled"), std::string::npos) << stripped.error();

  // A wheeled section with no route is refused too.
  world::World no_route = loadWorld(kMazeNormal);
  no_route.mutable_wheeled()->clear_route();
  auto idle = runFreeSpace(no_route, FreeSpaceRunOptions{});
  ASSERT_FALSE(idle.ok());
  EXPECT_EQ(idle.error().rfind("maze-normal: ", 0), 0U) << idle.error();
  EXPECT_NE(idle.error().find("route"), std::string::npos) << idle.error();
}

TEST(FreeSpaceRun, ACameraOnlyRobotScoresTheSavedModelIdentically) {
  const FreeSpaceRun& run = defaultRun();
  ASSERT_TRUE(run.ok) << run.error;
  const std::string path = (std::filesystem::path(::testing::TempDir()) /
                            ("freespace_run_test_" + std::to_string(::getpid()) + ".bin"))
                               .string();
  const base::Status saved = freespace::saveModel(run.classifier.toMessage(), path);
  ASSERT_TRUE(saved.ok()) << saved.error();
  auto loaded = freespace::loadModel(path);
  std::filesystem::remove(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error();
  const freespace::FreeSpaceClassifier& camera_only = loaded.value();
  EXPECT_EQ(camera_only.theta(), run.classifier.theta());
  const freespace::Scores s = camera_only.score(run.test, run.valid);
  EXPECT_EQ(s.laser, run.test_scores.laser);
  EXPECT_EQ(s.truth, run.test_scores.truth);
  // And pixel by pixel on every test view.
  for (const freespace::LabelledView& v : run.test) {
    cv::Mat a, b;
    run.classifier.classify(v.view, run.valid, a);
    camera_only.classify(v.view, run.valid, b);
    EXPECT_EQ(cv::countNonZero(a != b), 0) << "view at " << v.route_m << " m";
  }
}

}  // namespace
}  // namespace autochroma::app
