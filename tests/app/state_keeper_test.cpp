// A learning run that starts from restored colours, and the state keeper
// around it, on a robot that learns nothing (a grey wall): what the run
// starts with known, that it is Done at once when every colour is, what the
// keeper saves, and that an operator's relearn is journalled.
#include "app/state_keeper.hpp"

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <string>
#include <vector>

#include "app/learning_run.hpp"
#include "app/run_hooks.hpp"
#include "app/run_state.hpp"
#include "support/grey_robot.hpp"
#include "support/small_world.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

namespace fs = std::filesystem;

vision::ColorModel gaussianAt(double cb) {
  return vision::GaussianModel::fromParameters({120.0, cb, 128.0}, {9.0, 4.0, 4.0}, 200);
}

learning::RestoredColor restoredColor(int color, double cb) {
  learning::RestoredColor r;
  r.color = color;
  r.model = gaussianAt(cb);
  r.record.p_value = 0.3;
  r.record.samples = 200;
  r.record.attempts = 1;
  r.record.learnt_at_s = 10.0 + color;
  return r;
}

class RestoredRunTest : public ::testing::Test {
 protected:
  void SetUp() override {
    auto parsed = planning::parseWorld(testing::kSmallWorld, "small");
    ASSERT_TRUE(parsed) << parsed.error();
    world = parsed.value();
    model = planning::toWorldModel(world);
    std::string pattern = ::testing::TempDir() + "keeper-XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr);
    dir = pattern;
  }
  void TearDown() override { fs::remove_all(dir); }

  base::Expected<RunResult> run(RunOptions options) {
    testing::GreyRobot robot;
    return runLearning(robot, model, planning::startPose(world),
                       learningParams(world, options.policy), options);
  }
  state::WorldIdentity identity() const { return {"small", "gausshist", model.colors}; }

  world::World world;
  planning::WorldModel model;
  std::string dir;
};

TEST_F(RestoredRunTest, EveryColourRestoredIsDoneAtOnceWithTheirRecords) {
  RunOptions options;
  for (int c = 0; c < 3; ++c)
    options.restored.push_back(restoredColor(c, 100.0 + 20 * c));
  std::vector<std::string> paths;
  options.on_state_change = [&](const StateChange& s) { paths.push_back(s.path); };
  const auto ran = run(options);
  ASSERT_TRUE(ran) << ran.error();
  EXPECT_TRUE(ran.value().finished);
  EXPECT_LE(ran.value().frames, 2);
  ASSERT_FALSE(paths.empty());
  EXPECT_EQ(paths.back(), "Done");
  for (int c = 0; c < 3; ++c) {
    const ColorOutcome& o = ran.value().colors[static_cast<size_t>(c)];
    EXPECT_TRUE(o.valid) << o.name;
    EXPECT_EQ(o.model, "gaussian");
    EXPECT_EQ(o.learnt_at_s, 10.0 + c);
    EXPECT_EQ(o.attempts, 1);
  }
  // The map was built from them before the first frame.
  EXPECT_EQ(ran.value().map->lookup({{120, 100, 128}}), 0);
  EXPECT_EQ(ran.value().map->lookup({{120, 140, 128}}), 2);
}

TEST_F(RestoredRunTest, SomeColoursRestoredTheOthersAreStillAttempted) {
  RunOptions options;
  options.max_sim_time_s = 3.0;
  options.restored.push_back(restoredColor(1, 110.0));
  std::vector<std::string> chosen;
  options.on_state_change = [&](const StateChange& s) {
    if (!s.color.empty()) chosen.push_back(s.color);
  };
  const auto ran = run(options);
  ASSERT_TRUE(ran) << ran.error();
  EXPECT_TRUE(ran.value().colors[1].valid);
  ASSERT_FALSE(chosen.empty());
  EXPECT_NE(chosen.front(), "blue") << "a restored colour is not chosen again";
}

// A resumed run takes the colour the interrupted one would have taken next:
// the first choice is planned from where that run stood, not from the start.
TEST_F(RestoredRunTest, TheFirstColourIsPlannedFromWhereTheInterruptedRunStood) {
  const auto firstColour = [&](std::optional<hal::Pose2D> from) {
    RunOptions options;
    options.max_sim_time_s = 0.2;
    options.plan_from = from;
    options.restored = {restoredColor(2, 100.0)};  // the mat, which the robot stands on
    std::string first;
    options.on_state_change = [&](const StateChange& s) {
      if (first.empty()) first = s.color;
    };
    EXPECT_TRUE(run(options));
    return first;
  };
  const std::string by_yellow = firstColour(hal::Pose2D{1.4, 0.0, 0.0});
  const std::string by_blue = firstColour(hal::Pose2D{-1.4, 0.0, 3.14159});
  EXPECT_EQ(by_yellow, "yellow");
  EXPECT_EQ(by_blue, "blue");
}

TEST_F(RestoredRunTest, ABadRestoreIsAnErrorNotARun) {
  for (const learning::RestoredColor& bad :
       {restoredColor(3, 100.0), learning::RestoredColor{0, {}, {}}}) {
    RunOptions options;
    options.restored = {bad};
    const auto ran = run(options);
    ASSERT_FALSE(ran);
    EXPECT_NE(ran.error().find("restored colour"), std::string::npos) << ran.error();
  }
  RunOptions twice;
  twice.restored = {restoredColor(0, 100.0), restoredColor(0, 110.0)};
  const auto ran = run(twice);
  ASSERT_FALSE(ran);
  EXPECT_EQ(ran.error(), "restored colour 'yellow' is given twice");
}

// Saved once by a keeper, the colours come back in the next one's run;
// its parameters are saved and restored; nothing new is journalled for a
// run that learns nothing.
TEST_F(RestoredRunTest, TheKeeperSavesWhatTheRunKnowsAndTheNextRunResumes) {
  {
    state::RestoredState restored;
    auto state = state::StateDirectory::open(dir, identity(), false, restored);
    ASSERT_TRUE(state) << state.error();
    for (int c = 0; c < 2; ++c) {
      const auto r = restoredColor(c, 100.0 + 20 * c);
      ASSERT_TRUE(state.value()->commitValidated(c, r.model, r.record, {}, 1));
    }
  }
  std::vector<std::string> lines;
  auto keeper =
      StateKeeper::open(dir, identity(), false, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_TRUE(keeper) << keeper.error();
  EXPECT_EQ(keeper.value()->banner(),
            "state: resumed 2/3 colours from " + dir + " (journal 2 entries): yellow, blue");
  RunOptions options;
  options.max_sim_time_s = 1.0;
  options.restored = keeper.value()->restored();
  options.hook = keeper.value().get();
  const auto ran = run(options);
  ASSERT_TRUE(ran) << ran.error();
  EXPECT_TRUE(ran.value().colors[0].valid);
  EXPECT_TRUE(ran.value().colors[1].valid);
  EXPECT_FALSE(ran.value().colors[2].valid);
  EXPECT_EQ(keeper.value()->error(), "");
  EXPECT_EQ(keeper.value()->restored().size(), 2U);
  EXPECT_TRUE(fs::exists(dir + "/params.bin"));
  EXPECT_TRUE(fs::exists(dir + "/colormap.bin"));
  keeper.value().reset();

  auto again = StateKeeper::open(dir, identity(), false, nullptr);
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ(again.value()->restored().size(), 2U);
  color_learning::ColorLearningParams params;
  params.time_per_color_s = 1.0;  // saved as the default, so restored over this
  planning::PlannerWeights weights;
  again.value()->configure(params, weights);
  EXPECT_EQ(params.time_per_color_s, color_learning::ColorLearningParams{}.time_per_color_s);
}

// A hook that asks for a relearn the moment the run starts, as an
// operator's command would.
class RelearnAtStart final : public RunHook {
 public:
  void onRunStart(const RunScope& scope) override { scope.context.requestRelearn(0); }
  void onStep() override {}
  void onRunEnd(const RunResult&) override {}
};

TEST_F(RestoredRunTest, AnOperatorsRelearnIsJournalledAsForgotten) {
  {
    state::RestoredState restored;
    auto state = state::StateDirectory::open(dir, identity(), false, restored);
    ASSERT_TRUE(state) << state.error();
    const auto r = restoredColor(0, 100.0);
    ASSERT_TRUE(state.value()->commitValidated(0, r.model, r.record, {}, 1));
  }
  std::vector<std::string> lines;
  auto keeper =
      StateKeeper::open(dir, identity(), false, [&](const std::string& l) { lines.push_back(l); });
  ASSERT_TRUE(keeper);
  RelearnAtStart relearn;
  RunHooks hooks;
  hooks.add(&relearn);
  hooks.add(keeper.value().get());
  RunOptions options;
  options.max_sim_time_s = 1.0;
  options.restored = keeper.value()->restored();
  options.hook = hooks.asHook();
  ASSERT_TRUE(run(options));
  ASSERT_FALSE(lines.empty());
  EXPECT_EQ(lines.back(), "state: forgot yellow (to be relearnt; journal 2 entries)");
  keeper.value().reset();
  state::RestoredState restored;
  auto state = state::StateDirectory::open(dir, identity(), false, restored);
  ASSERT_TRUE(state);
  EXPECT_TRUE(restored.colors.empty());
  EXPECT_TRUE(restored.notices.empty());
}

// Which directory a run keeps: a description's by default, --state-dir over
// it, none on the simulator alone, and --fresh only where there is one.
TEST(ChooseStateDir, ADescriptionsDirectoryUnlessTheCommandLineSaysAnother) {
  Args none;
  EXPECT_EQ(chooseStateDir(none, "").value().dir, "");
  EXPECT_EQ(chooseStateDir(none, "/var/lib/autochroma").value().dir, "/var/lib/autochroma");
  Args given;
  given.options["state-dir"] = "/tmp/s";
  given.flags.insert("fresh");
  const auto chosen = chooseStateDir(given, "/var/lib/autochroma");
  ASSERT_TRUE(chosen);
  EXPECT_EQ(chosen.value().dir, "/tmp/s");
  EXPECT_TRUE(chosen.value().fresh);
  Args fresh_alone;
  fresh_alone.flags.insert("fresh");
  EXPECT_FALSE(chooseStateDir(fresh_alone, ""));
  EXPECT_TRUE(chooseStateDir(fresh_alone, "/var/lib/autochroma"));
  Args empty;
  empty.options["state-dir"] = "";
  EXPECT_FALSE(chooseStateDir(empty, "/var/lib/autochroma"));
}

TEST(RunHooksTest, CallsEachHookInOrderAndFansTheirObserversOut) {
  RunHooks hooks;
  EXPECT_EQ(hooks.asHook(), nullptr);
  RelearnAtStart a;
  hooks.add(nullptr);
  hooks.add(&a);
  EXPECT_EQ(hooks.asHook(), &a) << "one hook needs no fan-out";
  RelearnAtStart b;
  hooks.add(&b);
  EXPECT_EQ(hooks.asHook(), &hooks);
  EXPECT_EQ(hooks.observer(), nullptr) << "neither hook observes";
}

}  // namespace
}  // namespace autochroma::app
