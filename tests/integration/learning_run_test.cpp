// Algorithm 1 end to end on the simulator HAL, in a small world: a green mat,
// a yellow box and a blue box under two lamps. Short enough for CI, and
// judged against the renderer's ground truth, not against itself.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "app/sim/evaluation.hpp"
#include "app/sim/sim_learning_run.hpp"
#include "support/small_world.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

const std::string kWorld =
    std::string(autochroma::testing::kSmallWorld) + autochroma::testing::kSmallWorldTestViews;

world::World smallWorld() {
  auto w = planning::parseWorld(kWorld, "small");
  EXPECT_TRUE(w.ok()) << w.error();
  return w.value();
}

TEST(LearningRun, LearnsEveryColourOfASmallWorldAndSegmentsItWell) {
  const world::World w = smallWorld();
  RunOptions options;
  options.seed = 1;
  options.max_sim_time_s = 120;
  int changes = 0;
  options.on_state_change = [&](const StateChange&) { ++changes; };
  const SimRunResult r = runLearningInSim(w, options).value();
  EXPECT_TRUE(r.finished);
  EXPECT_GT(changes, 10);
  ASSERT_EQ(r.colors.size(), 3U);
  for (const ColorOutcome& c : r.colors) {
    EXPECT_TRUE(c.valid) << c.name;
    EXPECT_GT(c.samples, 100U) << c.name;
  }
  const auto scene = sim::buildScene(w).value();
  sim::Renderer renderer(scene, planning::cameraIntrinsics(w));
  const AccuracyResult acc =
      segmentationAccuracy(*r.map, renderer, testViews(w), planning::cameraHeight(w), 5);
  // Measured 0.805 at seed 1 (the mat's lamp gradient is learnt from one
  // pose, so its far, darker end stays unlabelled); the ground-truth map
  // reaches 1.0 here.
  EXPECT_GT(acc.accuracy, 0.75);
  // An empty map labels nothing right: the measure can fail.
  const vision::ColorMap empty(vision::Quantizer{}, planning::toWorldModel(w).colors);
  EXPECT_EQ(
      segmentationAccuracy(empty, renderer, testViews(w), planning::cameraHeight(w), 5).correct, 0);
}

TEST(LearningRun, IsDeterministicUnderASeed) {
  const world::World w = smallWorld();
  RunOptions options;
  options.max_sim_time_s = 60;
  options.seed = 3;
  const SimRunResult a = runLearningInSim(w, options).value();
  const SimRunResult b = runLearningInSim(w, options).value();
  EXPECT_EQ(a.frames, b.frames);
  EXPECT_EQ(a.true_pose.x_m, b.true_pose.x_m);
  const auto ca = a.map->cells();
  const auto cb = b.map->cells();
  EXPECT_TRUE(std::equal(ca.begin(), ca.end(), cb.begin(), cb.end()));
}

TEST(LearningRun, GroundTruthMapIsAStrongBaseline) {
  const world::World w = smallWorld();
  const auto scene = sim::buildScene(w).value();
  sim::Renderer renderer(scene, planning::cameraIntrinsics(w));
  const auto map = groundTruthMap(w, renderer, 7);
  const AccuracyResult acc =
      segmentationAccuracy(*map, renderer, testViews(w), planning::cameraHeight(w), 5);
  EXPECT_GT(acc.accuracy, 0.95);
  EXPECT_EQ(acc.per_view.size(), 3U);
}

}  // namespace
}  // namespace autochroma::app
