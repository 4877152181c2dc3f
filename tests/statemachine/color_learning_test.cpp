// Algorithm 1 as a state machine: every edge of the transition table driven
// from a forced state by one event, with the guards the case sets, asserting
// the next state and the calls made on the context, in order.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "color_learning/color_learning_machine.hpp"
#include "mocks/color_learning_context_mock.hpp"
#include "mocks/hal_mocks.hpp"

namespace autochroma::color_learning {
namespace {

using ::testing::NiceMock;
using ::testing::Return;

struct Guards {
  bool chosen = true;
  bool time_up = false;
  bool found = false;
  bool at_pose = false;
  bool rotated = false;
  bool enough = false;
  bool lost = false;
  bool station_done = false;
  bool station_missed = false;
  bool fits = true;
  bool valid = true;
  bool refinable = false;
  bool refining = false;
  bool uncertain = false;
  bool fixed = false;
  bool relocalisation_failed = false;
  bool operate = false;
  bool at_patrol_point = false;
  bool needs_relearn = false;
  bool relearn_pending = false;
  bool retry_due = false;
};

// The table row a case exercises: source, event, target and guard name.
struct Edge {
  hsm::StateId source;
  EventKind event;
  hsm::StateId target;
  const char* guard;
};

struct Case {
  const char* name;
  State from;  // forced: the machine starts here
  EventKind event;
  Guards guards;
  Edge edge;
  State to;                        // the active leaf afterwards
  std::vector<std::string> calls;  // context actions after the event, in order
};

// Records every action the machine asks of the context; guards answer from
// the case.
class Spy {
 public:
  explicit Spy(const Guards& g) {
    ON_CALL(ctx, colorChosen()).WillByDefault(Return(g.chosen));
    ON_CALL(ctx, colorTimeExceeded()).WillByDefault(Return(g.time_up));
    ON_CALL(ctx, targetRegionFound()).WillByDefault(Return(g.found));
    ON_CALL(ctx, atTargetPose()).WillByDefault(Return(g.at_pose));
    ON_CALL(ctx, rotationExceeded()).WillByDefault(Return(g.rotated));
    ON_CALL(ctx, enoughSamples()).WillByDefault(Return(g.enough));
    ON_CALL(ctx, candidateLost()).WillByDefault(Return(g.lost));
    ON_CALL(ctx, stationSampled()).WillByDefault(Return(g.station_done));
    ON_CALL(ctx, stationMissed()).WillByDefault(Return(g.station_missed));
    ON_CALL(ctx, poseUncertain()).WillByDefault(Return(g.uncertain));
    ON_CALL(ctx, poseFixed()).WillByDefault(Return(g.fixed));
    ON_CALL(ctx, relocalisationFailed()).WillByDefault(Return(g.relocalisation_failed));
    ON_CALL(ctx, beginRelocalising()).WillByDefault([this] {
      calls.push_back("beginRelocalising");
    });
    ON_CALL(ctx, relocalise()).WillByDefault([this] { calls.push_back("relocalise"); });
    ON_CALL(ctx, nextStation()).WillByDefault([this] { calls.push_back("nextStation"); });
    ON_CALL(ctx, gaussianFits()).WillByDefault(Return(g.fits));
    ON_CALL(ctx, colorValid()).WillByDefault(Return(g.valid));
    ON_CALL(ctx, refinable()).WillByDefault(Return(g.refinable));
    ON_CALL(ctx, refining()).WillByDefault(Return(g.refining));
    ON_CALL(ctx, refine()).WillByDefault([this] { calls.push_back("refine"); });
    ON_CALL(ctx, revertRefinement()).WillByDefault([this] { calls.push_back("revertRefinement"); });
    ON_CALL(ctx, chooseNextColor()).WillByDefault([this] { calls.push_back("chooseNextColor"); });
    ON_CALL(ctx, beginColor()).WillByDefault([this] { calls.push_back("beginColor"); });
    ON_CALL(ctx, planTarget()).WillByDefault([this] { calls.push_back("planTarget"); });
    ON_CALL(ctx, startRotation()).WillByDefault([this] { calls.push_back("startRotation"); });
    ON_CALL(ctx, steer()).WillByDefault([this] { calls.push_back("steer"); });
    ON_CALL(ctx, stopMotion()).WillByDefault([this] { calls.push_back("stopMotion"); });
    ON_CALL(ctx, collectSamples()).WillByDefault([this] { calls.push_back("collectSamples"); });
    ON_CALL(ctx, runFitTest()).WillByDefault([this] { calls.push_back("runFitTest"); });
    ON_CALL(ctx, learnGaussian()).WillByDefault([this] { calls.push_back("learnGaussian"); });
    ON_CALL(ctx, learnHistogram()).WillByDefault([this] { calls.push_back("learnHistogram"); });
    ON_CALL(ctx, updateColorMap()).WillByDefault([this] { calls.push_back("updateColorMap"); });
    ON_CALL(ctx, removeColorFromMap()).WillByDefault([this] {
      calls.push_back("removeColorFromMap");
    });
    ON_CALL(ctx, nextColor()).WillByDefault([this] { calls.push_back("nextColor"); });
    ON_CALL(ctx, writeResults()).WillByDefault([this] { calls.push_back("writeResults"); });
    ON_CALL(ctx, operateAfterLearning()).WillByDefault(Return(g.operate));
    ON_CALL(ctx, atPatrolPoint()).WillByDefault(Return(g.at_patrol_point));
    ON_CALL(ctx, mapNeedsRelearn()).WillByDefault(Return(g.needs_relearn));
    ON_CALL(ctx, relearnPending()).WillByDefault(Return(g.relearn_pending));
    ON_CALL(ctx, retryDue()).WillByDefault(Return(g.retry_due));
    ON_CALL(ctx, retryUnlearnt()).WillByDefault([this] { calls.push_back("retryUnlearnt"); });
    ON_CALL(ctx, beginOperating()).WillByDefault([this] { calls.push_back("beginOperating"); });
    ON_CALL(ctx, planPatrol()).WillByDefault([this] { calls.push_back("planPatrol"); });
    ON_CALL(ctx, nextPatrolPoint()).WillByDefault([this] { calls.push_back("nextPatrolPoint"); });
    ON_CALL(ctx, beginRelearn()).WillByDefault([this] { calls.push_back("beginRelearn"); });
  }

  NiceMock<autochroma::testing::MockColorLearningContext> ctx;
  std::vector<std::string> calls;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> kCases = {
      {"StartBeginsWithBestColorToLearn",
       kIdle,
       kStart,
       {},
       {kIdle, kStart, kLearning, nullptr},
       kSelectColor,
       {"chooseNextColor"}},
      {"AbortBeforeStart", kIdle, kAbort, {}, {kIdle, kAbort, kAborted, nullptr}, kAborted, {}},
      {"PauseStopsTheLegs",
       kMoving,
       kPause,
       {},
       {kLearning, kPause, kPaused, nullptr},
       kPaused,
       {"stopMotion"}},
      {"AbortWhileLearning",
       kCollecting,
       kAbort,
       {},
       {kLearning, kAbort, kAborted, nullptr},
       kAborted,
       {"stopMotion"}},
      {"HalFault",
       kSearching,
       kHalFault,
       {},
       {kLearning, kHalFault, kFault, nullptr},
       kFault,
       {"stopMotion"}},
      {"CameraLost",
       kSelectColor,
       kCameraLost,
       {},
       {kLearning, kCameraLost, kFault, nullptr},
       kFault,
       {}},
      {"ResumeWithoutHistoryStartsOver",
       kPaused,
       kResume,
       {},
       {kPaused, kResume, kLearning, nullptr},
       kSelectColor,
       {"chooseNextColor"}},
      {"AbortWhilePaused", kPaused, kAbort, {}, {kPaused, kAbort, kAborted, nullptr}, kAborted, {}},
      {"RecoverWithoutHistoryStartsOver",
       kFault,
       kRecovered,
       {},
       {kFault, kRecovered, kLearning, nullptr},
       kSelectColor,
       {"chooseNextColor"}},
      {"AbortInFault", kFault, kAbort, {}, {kFault, kAbort, kAborted, nullptr}, kAborted, {}},
      {"ColorChosen",
       kSelectColor,
       kFrame,
       {.chosen = true},
       {kSelectColor, kFrame, kLearningColor, "colorChosen"},
       kSelectTarget,
       {"beginColor", "planTarget"}},
      {"NoColorLeftIsDone",
       kSelectColor,
       kFrame,
       {.chosen = false},
       {kSelectColor, kFrame, kDone, nullptr},
       kDone,
       {"writeResults"}},
      {"NoColorLeftOperates",
       kSelectColor,
       kFrame,
       {.chosen = false, .operate = true},
       {kSelectColor, kFrame, kOperating, "operateAfterLearning"},
       kPatrolling,
       {"beginOperating", "planPatrol"}},
      {"PatrolWalksOn",
       kPatrolling,
       kFrame,
       {},
       {kPatrolling, kFrame, hsm::kNoState, nullptr},
       kPatrolling,
       {"steer"}},
      {"PatrolPointReached",
       kPatrolling,
       kFrame,
       {.at_patrol_point = true},
       {kPatrolling, kFrame, hsm::kNoState, "atPatrolPoint"},
       kPatrolling,
       {"nextPatrolPoint"}},
      {"LightBrokeColorsRelearnt",
       kPatrolling,
       kFrame,
       {.needs_relearn = true, .relearn_pending = true},
       {kPatrolling, kFrame, kSelectColor, "mapNeedsRelearn"},
       kSelectColor,
       {"stopMotion", "beginRelearn", "chooseNextColor"}},
      {"QueuedColorLearntFromPatrol",
       kPatrolling,
       kFrame,
       {.relearn_pending = true},
       {kPatrolling, kFrame, kSelectColor, "relearnPending"},
       kSelectColor,
       {"stopMotion", "chooseNextColor"}},
      {"ColorsGivenUpOnAreTriedAgain",
       kPatrolling,
       kFrame,
       {.retry_due = true},
       {kPatrolling, kFrame, kSelectColor, "retryDue"},
       kSelectColor,
       {"stopMotion", "retryUnlearnt", "chooseNextColor"}},
      {"OperatorRelearnWhileOperating",
       kPatrolling,
       kRelearn,
       {.relearn_pending = true},
       {kOperating, kRelearn, kSelectColor, "relearnPending"},
       kSelectColor,
       {"stopMotion", "chooseNextColor"}},
      {"PauseWhileOperating",
       kPatrolling,
       kPause,
       {},
       {kLearning, kPause, kPaused, nullptr},
       kPaused,
       {"stopMotion"}},
      {"LostCameraWhileOperating",
       kPatrolling,
       kCameraLost,
       {},
       {kLearning, kCameraLost, kFault, nullptr},
       kFault,
       {"stopMotion"}},
      {"TimeForColorRunsOut",
       kMoving,
       kTick,
       {.time_up = true},
       {kLearningColor, kTick, kNextColor, "colorTimeExceeded"},
       kNextColor,
       {"stopMotion", "nextColor"}},
      {"TargetPlannedThenMove",
       kSelectTarget,
       kFrame,
       {},
       {kSelectTarget, kFrame, kMoving, nullptr},
       kMoving,
       {}},
      {"FoundWhileMoving",
       kMoving,
       kFrame,
       {.found = true},
       {kMoving, kFrame, kModelling, "targetRegionFound"},
       kCollecting,
       {"stopMotion"}},
      {"ReachedPoseWithoutTargetRotates",
       kMoving,
       kFrame,
       {.at_pose = true},
       {kMoving, kFrame, kSearching, "atTargetPose"},
       kSearching,
       {"startRotation"}},
      {"KeepsMovingSteeringFromThePose",
       kMoving,
       kFrame,
       {},
       {kMoving, kFrame, hsm::kNoState, nullptr},
       kMoving,
       {"steer"}},
      // Lost near the target, the pose comes first, even with the target in
      // view: sampled from a lost pose, it may be the wrong object.
      {"LostNearTheTargetRelocalisesBeforeSampling",
       kMoving,
       kFrame,
       {.found = true, .uncertain = true},
       {kMoving, kFrame, kRelocalising, "poseUncertain"},
       kRelocalising,
       {"stopMotion", "beginRelocalising"}},
      {"FixedPoseWalksOn",
       kRelocalising,
       kFrame,
       {.fixed = true},
       {kRelocalising, kFrame, kMoving, "poseFixed"},
       kMoving,
       {"steer"}},
      {"NoFitWalksOnWithThePoseItHad",
       kRelocalising,
       kFrame,
       {.relocalisation_failed = true},
       {kRelocalising, kFrame, kMoving, "relocalisationFailed"},
       kMoving,
       {"steer"}},
      {"RelocalisingTakesViews",
       kRelocalising,
       kFrame,
       {},
       {kRelocalising, kFrame, hsm::kNoState, nullptr},
       kRelocalising,
       {"relocalise"}},
      {"FoundWhileSearching",
       kSearching,
       kFrame,
       {.found = true},
       {kSearching, kFrame, kModelling, "targetRegionFound"},
       kCollecting,
       {"stopMotion"}},
      {"LaterStationMissedLearnsFromTheEarlier",
       kSearching,
       kFrame,
       {.rotated = true, .station_missed = true},
       {kSearching, kFrame, kFitTest, "stationMissed"},
       kFitTest,
       {"stopMotion", "runFitTest"}},
      {"RotationLimitReached",
       kSearching,
       kFrame,
       {.rotated = true},
       {kSearching, kFrame, kNextColor, "rotationExceeded"},
       kNextColor,
       {"stopMotion", "nextColor"}},
      {"KeepsSearching",
       kSearching,
       kFrame,
       {},
       {kSearching, kFrame, hsm::kNoState, nullptr},
       kSearching,
       {}},
      {"EnoughSamplesRunsAlgorithm2",
       kCollecting,
       kFrame,
       {.enough = true},
       {kCollecting, kFrame, kFitTest, "enoughSamples"},
       kFitTest,
       {"runFitTest"}},
      {"StationSampledWalksToTheNext",
       kCollecting,
       kFrame,
       {.enough = true, .station_done = true},
       {kCollecting, kFrame, kSelectTarget, "stationSampled"},
       kSelectTarget,
       {"nextStation", "planTarget"}},
      {"LostCandidatePlansAgain",
       kCollecting,
       kFrame,
       {.lost = true},
       {kCollecting, kFrame, kSelectTarget, "candidateLost"},
       kSelectTarget,
       {"planTarget"}},
      {"CollectsAnotherFrame",
       kCollecting,
       kFrame,
       {},
       {kCollecting, kFrame, hsm::kNoState, nullptr},
       kCollecting,
       {"collectSamples"}},
      {"GaussianFits",
       kFitTest,
       kFrame,
       {.fits = true},
       {kFitTest, kFrame, kLearnGaussian, "gaussianFits"},
       kLearnGaussian,
       {"learnGaussian"}},
      {"GaussianDoesNotFit",
       kFitTest,
       kFrame,
       {.fits = false},
       {kFitTest, kFrame, kLearnHistogram, nullptr},
       kLearnHistogram,
       {"learnHistogram"}},
      {"GaussianLearntUpdatesMap",
       kLearnGaussian,
       kFrame,
       {},
       {kLearnGaussian, kFrame, kUpdatingMap, nullptr},
       kUpdatingMap,
       {"updateColorMap"}},
      {"HistogramLearntUpdatesMap",
       kLearnHistogram,
       kFrame,
       {},
       {kLearnHistogram, kFrame, kUpdatingMap, nullptr},
       kUpdatingMap,
       {"updateColorMap"}},
      {"MapUpdatedThenValidate",
       kUpdatingMap,
       kFrame,
       {},
       {kUpdatingMap, kFrame, kValidating, nullptr},
       kValidating,
       {}},
      {"ValidColorMovesOn",
       kValidating,
       kFrame,
       {.valid = true},
       {kValidating, kFrame, kNextColor, "colorValid"},
       kNextColor,
       {"stopMotion", "nextColor"}},
      {"ValidHistogramIsRefinedFromTheNextCandidate",
       kValidating,
       kFrame,
       {.valid = true, .refinable = true},
       {kValidating, kFrame, kSelectTarget, "refinable"},
       kSelectTarget,
       {"refine", "planTarget"}},
      {"ValidRefinementWithNoCandidateLeftMovesOn",
       kValidating,
       kFrame,
       {.valid = true, .refining = true},
       {kValidating, kFrame, kNextColor, "colorValid"},
       kNextColor,
       {"stopMotion", "nextColor"}},
      {"InvalidRefinementIsUndoneAndMovesOn",
       kValidating,
       kFrame,
       {.valid = false, .refining = true},
       {kValidating, kFrame, kNextColor, "refining"},
       kNextColor,
       {"stopMotion", "revertRefinement", "nextColor"}},
      {"RefiningSamplesUpdateTheHistogramWithoutATest",
       kCollecting,
       kFrame,
       {.enough = true, .refining = true},
       {kCollecting, kFrame, kLearnHistogram, "refinementSampled"},
       kLearnHistogram,
       {"learnHistogram"}},
      {"RefiningACandidateThatShowsTheColourAlreadyIsValidated",
       kMoving,
       kFrame,
       {.found = true, .valid = true, .refining = true},
       {kMoving, kFrame, kValidating, "candidateShowsColor"},
       kValidating,
       {"stopMotion"}},
      {"RefiningASearchThatFindsTheColourShownIsValidated",
       kSearching,
       kFrame,
       {.found = true, .valid = true, .refining = true},
       {kSearching, kFrame, kValidating, "candidateShowsColor"},
       kValidating,
       {"stopMotion"}},
      {"InvalidColorIsRemovedAndRetried",
       kValidating,
       kFrame,
       {.valid = false},
       {kValidating, kFrame, kSelectTarget, "else"},
       kSelectTarget,
       {"removeColorFromMap", "planTarget"}},
      {"NextColorSelectsAgain",
       kNextColor,
       kFrame,
       {},
       {kNextColor, kFrame, kSelectColor, nullptr},
       kSelectColor,
       {"chooseNextColor"}},
  };
  return kCases;
}

std::string guardName(const char* g) {
  return g == nullptr ? "" : g;
}

class ColorLearningEdge : public ::testing::TestWithParam<Case> {};

TEST_P(ColorLearningEdge, TakesTheEdge) {
  const Case& c = GetParam();
  Spy spy(c.guards);
  autochroma::testing::FakeClock clock;
  Machine machine(states(), transitions(), eventNames(), c.from, spy.ctx, clock);
  machine.start();
  ASSERT_EQ(machine.active(), c.from) << "could not force " << machine.state(c.from).name;
  spy.calls.clear();
  machine.dispatch(hsm::Event::of(c.event));
  EXPECT_EQ(machine.active(), c.to) << "now in " << machine.activePath();
  EXPECT_EQ(spy.calls, c.calls);
}

INSTANTIATE_TEST_SUITE_P(Table, ColorLearningEdge, ::testing::ValuesIn(cases()),
                         [](const auto& test) { return std::string(test.param.name); });

// A pause while working after learning resumes the work, not learning:
// Learning's history holds Operating.
TEST(ColorLearningOperating, PauseAndResumeReturnToPatrolling) {
  Spy spy(Guards{});
  autochroma::testing::FakeClock clock;
  Machine machine(states(), transitions(), eventNames(), kPatrolling, spy.ctx, clock);
  machine.start();
  machine.dispatch(hsm::Event::of(kPause));
  ASSERT_TRUE(machine.isIn(kPaused));
  spy.calls.clear();
  machine.dispatch(hsm::Event::of(kResume));
  EXPECT_EQ(machine.active(), kPatrolling) << machine.activePath();
  EXPECT_EQ(spy.calls, (std::vector<std::string>{"beginOperating", "planPatrol"}));
}

// The operator's Relearn with nothing queued leaves the robot at work, and
// Relearn while learning changes nothing either.
TEST(ColorLearningOperating, RelearnWithNothingQueuedIsIgnored) {
  Spy spy(Guards{});
  autochroma::testing::FakeClock clock;
  Machine machine(states(), transitions(), eventNames(), kPatrolling, spy.ctx, clock);
  machine.start();
  spy.calls.clear();
  machine.dispatch(hsm::Event::of(kRelearn));
  EXPECT_EQ(machine.active(), kPatrolling);
  EXPECT_TRUE(spy.calls.empty());
  Machine learning(states(), transitions(), eventNames(), kMoving, spy.ctx, clock);
  learning.start();
  learning.dispatch(hsm::Event::of(kRelearn));
  EXPECT_EQ(learning.active(), kMoving);
}

// Every row of the transition table (every edge of the generated diagram) is
// exercised by a case above, and every case names a row that exists.
TEST(ColorLearningTable, EveryEdgeHasATest) {
  using Key = std::tuple<hsm::StateId, hsm::EventId, hsm::StateId, std::string>;
  std::set<Key> tested;
  for (const Case& c : cases())
    tested.insert({c.edge.source, c.edge.event, c.edge.target, guardName(c.edge.guard)});
  std::set<Key> table;
  for (const auto& t : transitions()) {
    table.insert({t.source, t.event, t.target, guardName(t.guard_name)});
  }
  for (const Key& k : table) {
    EXPECT_TRUE(tested.count(k)) << "untested edge " << states()[std::get<0>(k)].name << " --"
                                 << eventNames()[std::get<1>(k)] << " [" << std::get<3>(k) << "]";
  }
  for (const Key& k : tested) {
    EXPECT_TRUE(table.count(k)) << "a case names an edge the table lacks, from "
                                << states()[std::get<0>(k)].name;
  }
}

}  // namespace
}  // namespace autochroma::color_learning
