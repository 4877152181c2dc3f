// The free-space machine (seed 001 learning on the spot): every edge of its
// transition table driven from a forced state by one event, with the guards
// the case sets, asserting the next state and the calls on the context, in
// order; and its diagrams in docs/ generated from the table.
#include "free_space/free_space_machine.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "mocks/free_space_context_mock.hpp"
#include "support/diagram_check.hpp"

namespace autochroma::free_space {
namespace {

using ::testing::NiceMock;
using ::testing::Return;

struct Guards {
  bool enough_frames = false;
  bool route_done = false;
  bool enough_pixels = true;
  bool valid = true;
  bool attempts_left = true;
};

struct Edge {
  hsm::StateId source;
  EventKind event;
  hsm::StateId target;
  const char* guard;
};

struct Case {
  const char* name;
  State from;
  EventKind event;
  Guards guards;
  Edge edge;
  State to;
  std::vector<std::string> calls;
};

class Spy {
 public:
  explicit Spy(const Guards& g) {
    ON_CALL(ctx, enoughFrames()).WillByDefault(Return(g.enough_frames));
    ON_CALL(ctx, routeFinished()).WillByDefault(Return(g.route_done));
    ON_CALL(ctx, enoughLabelledPixels()).WillByDefault(Return(g.enough_pixels));
    ON_CALL(ctx, modelValid()).WillByDefault(Return(g.valid));
    ON_CALL(ctx, attemptsLeft()).WillByDefault(Return(g.attempts_left));
    const auto record = [this](const char* name) {
      return [this, name] { calls.push_back(name); };
    };
    ON_CALL(ctx, startAttempt()).WillByDefault(record("startAttempt"));
    ON_CALL(ctx, resumeCollecting()).WillByDefault(record("resumeCollecting"));
    ON_CALL(ctx, drive()).WillByDefault(record("drive"));
    ON_CALL(ctx, collectFrame()).WillByDefault(record("collectFrame"));
    ON_CALL(ctx, stopMotion()).WillByDefault(record("stopMotion"));
    ON_CALL(ctx, labelFrames()).WillByDefault(record("labelFrames"));
    ON_CALL(ctx, train()).WillByDefault(record("train"));
    ON_CALL(ctx, validate()).WillByDefault(record("validate"));
    ON_CALL(ctx, publish()).WillByDefault(record("publish"));
    ON_CALL(ctx, writeResults()).WillByDefault(record("writeResults"));
  }
  NiceMock<autochroma::testing::MockFreeSpaceContext> ctx;
  std::vector<std::string> calls;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> kCases = {
      {"StartCollects",
       kIdle,
       kStart,
       {},
       {kIdle, kStart, kLearning, nullptr},
       kCollecting,
       {"startAttempt", "resumeCollecting"}},
      {"AbortBeforeStart", kIdle, kAbort, {}, {kIdle, kAbort, kAborted, nullptr}, kAborted, {}},
      {"PauseStopsTheWheels",
       kCollecting,
       kPause,
       {},
       {kLearning, kPause, kPaused, nullptr},
       kPaused,
       {"stopMotion"}},
      {"AbortWhileTraining",
       kTraining,
       kAbort,
       {},
       {kLearning, kAbort, kAborted, nullptr},
       kAborted,
       {}},
      {"HalFaultStopsTheWheels",
       kCollecting,
       kHalFault,
       {},
       {kLearning, kHalFault, kFault, nullptr},
       kFault,
       {"stopMotion"}},
      {"ResumeGoesBackThroughHistory",
       kPaused,
       kResume,
       {},
       {kPaused, kResume, kLearning, nullptr},
       kCollecting,
       {"resumeCollecting"}},
      {"AbortWhilePaused", kPaused, kAbort, {}, {kPaused, kAbort, kAborted, nullptr}, kAborted, {}},
      {"RecoverGoesBackThroughHistory",
       kFault,
       kRecovered,
       {},
       {kFault, kRecovered, kLearning, nullptr},
       kCollecting,
       {"resumeCollecting"}},
      {"AbortInFault", kFault, kAbort, {}, {kFault, kAbort, kAborted, nullptr}, kAborted, {}},
      {"TickDrives",
       kCollecting,
       kTick,
       {},
       {kCollecting, kTick, hsm::kNoState, nullptr},
       kCollecting,
       {"drive"}},
      {"EnoughFramesLabels",
       kCollecting,
       kTick,
       {.enough_frames = true},
       {kCollecting, kTick, kLabelling, "enoughFrames"},
       kLabelling,
       {"stopMotion", "labelFrames"}},
      {"RouteDoneLabels",
       kCollecting,
       kTick,
       {.route_done = true},
       {kCollecting, kTick, kLabelling, "routeFinished"},
       kLabelling,
       {"stopMotion", "labelFrames"}},
      {"FrameIsKept",
       kCollecting,
       kFrame,
       {},
       {kCollecting, kFrame, hsm::kNoState, nullptr},
       kCollecting,
       {"collectFrame"}},
      {"LabelledTrains",
       kLabelling,
       kTick,
       {.enough_pixels = true},
       {kLabelling, kTick, kTraining, "enoughLabelledPixels"},
       kTraining,
       {"train"}},
      {"TooFewPixelsCollectsAgain",
       kLabelling,
       kTick,
       {.enough_pixels = false},
       {kLabelling, kTick, kCollecting, "attemptsLeft"},
       kCollecting,
       {"startAttempt", "resumeCollecting"}},
      {"TooFewPixelsAndNoAttemptsFails",
       kLabelling,
       kTick,
       {.enough_pixels = false, .attempts_left = false},
       {kLabelling, kTick, kFailed, nullptr},
       kFailed,
       {"writeResults"}},
      {"TrainedValidates",
       kTraining,
       kTick,
       {},
       {kTraining, kTick, kValidating, nullptr},
       kValidating,
       {"validate"}},
      {"ValidPublishes",
       kValidating,
       kTick,
       {.valid = true},
       {kValidating, kTick, kPublishing, "modelValid"},
       kPublishing,
       {"publish"}},
      {"InvalidCollectsAgain",
       kValidating,
       kTick,
       {.valid = false},
       {kValidating, kTick, kCollecting, "attemptsLeft"},
       kCollecting,
       {"startAttempt", "resumeCollecting"}},
      {"InvalidAndNoAttemptsFails",
       kValidating,
       kTick,
       {.valid = false, .attempts_left = false},
       {kValidating, kTick, kFailed, nullptr},
       kFailed,
       {"writeResults"}},
      {"PublishedIsDone",
       kPublishing,
       kTick,
       {},
       {kPublishing, kTick, kDone, nullptr},
       kDone,
       {"writeResults"}},
  };
  return kCases;
}

std::string guardName(const char* g) {
  return g == nullptr ? "" : g;
}

class FreeSpaceEdge : public ::testing::TestWithParam<Case> {};

TEST_P(FreeSpaceEdge, TakesTheEdge) {
  const Case& c = GetParam();
  Spy spy(c.guards);
  hal::ManualClock clock;
  Machine machine(states(), transitions(), eventNames(), c.from, spy.ctx, clock);
  machine.start();
  ASSERT_EQ(machine.active(), c.from) << "could not force " << machine.state(c.from).name;
  spy.calls.clear();
  machine.dispatch(hsm::Event::of(c.event));
  EXPECT_EQ(machine.active(), c.to) << "now in " << machine.activePath();
  EXPECT_EQ(spy.calls, c.calls);
}

INSTANTIATE_TEST_SUITE_P(Table, FreeSpaceEdge, ::testing::ValuesIn(cases()),
                         [](const auto& param_info) { return std::string(param_info.param.name); });

TEST(FreeSpaceTable, EveryEdgeHasATest) {
  using Key = std::tuple<hsm::StateId, hsm::EventId, hsm::StateId, std::string>;
  std::set<Key> tested;
  for (const Case& c : cases())
    tested.insert({c.edge.source, c.edge.event, c.edge.target, guardName(c.edge.guard)});
  std::set<Key> table;
  for (const auto& t : transitions())
    table.insert({t.source, t.event, t.target, guardName(t.guard_name)});
  for (const Key& k : table)
    EXPECT_TRUE(tested.count(k)) << "untested edge " << states()[std::get<0>(k)].name << " --"
                                 << eventNames()[std::get<1>(k)] << " [" << std::get<3>(k) << "]";
  for (const Key& k : tested)
    EXPECT_TRUE(table.count(k)) << "a case names an edge the table lacks, from "
                                << states()[std::get<0>(k)].name;
}

// A whole learning pass on the mocked context: start, collect until the sets
// fill, label, train, validate, publish, done.
TEST(FreeSpaceMachine, RunsThroughToDone) {
  Spy spy(Guards{});
  hal::ManualClock clock;
  Machine machine(states(), transitions(), eventNames(), kIdle, spy.ctx, clock);
  machine.start();
  machine.dispatch(hsm::Event::of(kStart));
  machine.dispatch(hsm::Event::of(kTick));
  machine.dispatch(hsm::Event::of(kFrame));
  EXPECT_EQ(machine.active(), kCollecting);
  ON_CALL(spy.ctx, enoughFrames()).WillByDefault(Return(true));
  for (int i = 0; i < 5; ++i)
    machine.dispatch(hsm::Event::of(kTick));
  EXPECT_EQ(machine.active(), kDone);
  const std::vector<std::string> expected{
      "startAttempt", "resumeCollecting", "drive",   "collectFrame", "stopMotion", "labelFrames",
      "train",        "validate",         "publish", "writeResults"};
  EXPECT_EQ(spy.calls, expected);
}

TEST(FreeSpaceDiagram, DocsAreCurrent) {
  NiceMock<autochroma::testing::MockFreeSpaceContext> ctx;
  hal::ManualClock clock;
  const Machine machine(states(), transitions(), eventNames(), kIdle, ctx, clock);
  const std::string docs = std::string(AUTOCHROMA_SOURCE_DIR) + "/docs/";
  autochroma::testing::checkOrWriteDiagram(machine.toMermaid(), docs + "free_space.mmd");
  autochroma::testing::checkOrWriteDiagram(machine.toGraphviz(), docs + "free_space.dot");
}

}  // namespace
}  // namespace autochroma::free_space
