#include "color_learning/color_learning_machine.hpp"

#include <array>

namespace autochroma::color_learning {
namespace {

using Ctx = ColorLearningContext;
using hsm::Event;
using hsm::History;
using hsm::kNoState;
using StateDef = hsm::StateDef<Ctx>;
using TransitionDef = hsm::TransitionDef<Ctx>;

// Guards: side-effect-free questions to the context.
bool colorChosen(const Ctx& c, const Event&) {
  return c.colorChosen();
}
bool colorTimeExceeded(const Ctx& c, const Event&) {
  return c.colorTimeExceeded();
}
bool targetRegionFound(const Ctx& c, const Event&) {
  return c.targetRegionFound();
}
bool atTargetPose(const Ctx& c, const Event&) {
  return c.atTargetPose();
}
bool rotationExceeded(const Ctx& c, const Event&) {
  return c.rotationExceeded();
}
bool poseUncertain(const Ctx& c, const Event&) {
  return c.poseUncertain();
}
bool poseFixed(const Ctx& c, const Event&) {
  return c.poseFixed();
}
bool relocalisationFailed(const Ctx& c, const Event&) {
  return c.relocalisationFailed();
}
bool enoughSamples(const Ctx& c, const Event&) {
  return c.enoughSamples();
}
bool candidateLost(const Ctx& c, const Event&) {
  return c.candidateLost();
}
bool stationSampled(const Ctx& c, const Event&) {
  return c.stationSampled();
}
bool stationMissed(const Ctx& c, const Event&) {
  return c.stationMissed();
}
bool gaussianFits(const Ctx& c, const Event&) {
  return c.gaussianFits();
}
bool colorValid(const Ctx& c, const Event&) {
  return c.colorValid();
}
bool refinable(const Ctx& c, const Event&) {
  return c.refinable();
}
bool refining(const Ctx& c, const Event&) {
  return c.refining();
}
// Refining, the candidate already shows as the colour: nothing to add.
bool candidateShowsColor(const Ctx& c, const Event&) {
  return c.refining() && c.colorValid();
}
// Refining, the model type is chosen: the samples update the histogram.
bool refinementSampled(const Ctx& c, const Event&) {
  return c.refining() && c.enoughSamples();
}

bool operateAfterLearning(const Ctx& c, const Event&) {
  return c.operateAfterLearning();
}
bool atPatrolPoint(const Ctx& c, const Event&) {
  return c.atPatrolPoint();
}
bool mapNeedsRelearn(const Ctx& c, const Event&) {
  return c.mapNeedsRelearn();
}
bool relearnPending(const Ctx& c, const Event&) {
  return c.relearnPending();
}
bool retryDue(const Ctx& c, const Event&) {
  return c.retryDue();
}

// Transition actions.
void stopMotion(Ctx& c, const Event&) {
  c.stopMotion();
}
void steer(Ctx& c, const Event&) {
  c.steer();
}
void startRotation(Ctx& c, const Event&) {
  c.startRotation();
}
void relocalise(Ctx& c, const Event&) {
  c.relocalise();
}
void collectSamples(Ctx& c, const Event&) {
  c.collectSamples();
}
void nextStation(Ctx& c, const Event&) {
  c.nextStation();
}
void removeColorFromMap(Ctx& c, const Event&) {
  c.removeColorFromMap();
}
void refine(Ctx& c, const Event&) {
  c.refine();
}
void revertRefinement(Ctx& c, const Event&) {
  c.revertRefinement();
}
void nextPatrolPoint(Ctx& c, const Event&) {
  c.nextPatrolPoint();
}
void beginRelearn(Ctx& c, const Event&) {
  c.beginRelearn();
}
void retryUnlearnt(Ctx& c, const Event&) {
  c.retryUnlearnt();
}

// Entry and exit actions: each step of Algorithm 1 runs once, on entry.
void enterSelectColor(Ctx& c) {
  c.chooseNextColor();
}
void enterLearningColor(Ctx& c) {
  c.beginColor();
}
void enterSelectTarget(Ctx& c) {
  c.planTarget();
}
void enterRelocalising(Ctx& c) {
  c.beginRelocalising();
}
void enterFitTest(Ctx& c) {
  c.runFitTest();
}
void enterLearnGaussian(Ctx& c) {
  c.learnGaussian();
}
void enterLearnHistogram(Ctx& c) {
  c.learnHistogram();
}
void enterUpdatingMap(Ctx& c) {
  c.updateColorMap();
}
void enterNextColor(Ctx& c) {
  c.nextColor();
}
void enterDone(Ctx& c) {
  c.writeResults();
}
void enterOperating(Ctx& c) {
  c.beginOperating();
}
void enterPatrolling(Ctx& c) {
  c.planPatrol();
}
// Whatever ends a colour's attempt (timeout, pause, fault, abort), the legs stop.
void exitLearningColor(Ctx& c) {
  c.stopMotion();
}

// Whatever ends the work (a relearn, pause, fault, abort), the legs stop.
void exitOperating(Ctx& c) {
  c.stopMotion();
}

constexpr uint64_t bit(EventKind e) {
  return uint64_t{1} << e;
}

// Indexed by State; order and parents follow the enum.
const std::array<StateDef, kStateCount> kStates{{
    {"Idle", kNoState, kNoState, History::kNone, nullptr, nullptr, 0},
    {"Learning", kNoState, kSelectColor, History::kShallow, nullptr, nullptr, 0},
    {"SelectColor", kLearning, kNoState, History::kNone, enterSelectColor, nullptr, 0},
    {"LearningColor", kLearning, kSelectTarget, History::kNone, enterLearningColor,
     exitLearningColor, 0},
    {"SelectTarget", kLearningColor, kNoState, History::kNone, enterSelectTarget, nullptr, 0},
    {"Moving", kLearningColor, kNoState, History::kNone, nullptr, nullptr, 0},
    {"Searching", kLearningColor, kNoState, History::kNone, nullptr, nullptr, 0},
    {"Relocalising", kLearningColor, kNoState, History::kNone, enterRelocalising, nullptr, 0},
    {"Modelling", kLearningColor, kCollecting, History::kNone, nullptr, nullptr, 0},
    {"Collecting", kModelling, kNoState, History::kNone, nullptr, nullptr, 0},
    {"FitTest", kModelling, kNoState, History::kNone, enterFitTest, nullptr, 0},
    {"LearnGaussian", kModelling, kNoState, History::kNone, enterLearnGaussian, nullptr, 0},
    {"LearnHistogram", kModelling, kNoState, History::kNone, enterLearnHistogram, nullptr, 0},
    {"UpdatingMap", kLearningColor, kNoState, History::kNone, enterUpdatingMap, nullptr, 0},
    {"Validating", kLearningColor, kNoState, History::kNone, nullptr, nullptr, 0},
    {"NextColor", kLearning, kNoState, History::kNone, enterNextColor, nullptr, 0},
    // A Start while paused is kept for after Resume rather than lost.
    {"Paused", kNoState, kNoState, History::kNone, nullptr, nullptr, bit(kStart)},
    {"Fault", kNoState, kNoState, History::kNone, nullptr, nullptr, 0},
    {"Done", kNoState, kNoState, History::kNone, enterDone, nullptr, 0},
    {"Aborted", kNoState, kNoState, History::kNone, nullptr, nullptr, 0},
    {"Operating", kLearning, kPatrolling, History::kNone, enterOperating, exitOperating, 0},
    {"Patrolling", kOperating, kNoState, History::kNone, enterPatrolling, nullptr, 0},
}};

// In table order within a source: the first transition whose guard holds wins,
// and an event a state does not handle bubbles to its parent.
const std::array<TransitionDef, 49> kTransitions{{
    {kIdle, kStart, kLearning},
    {kIdle, kAbort, kAborted},
    // Operator commands and faults, for every state inside Learning.
    // (Leaving LearningColor stops the legs, so these need no action.)
    {kLearning, kPause, kPaused},
    {kLearning, kAbort, kAborted},
    {kLearning, kHalFault, kFault},
    {kLearning, kCameraLost, kFault},
    {kPaused, kResume, kLearning, nullptr, nullptr, nullptr, true},
    {kPaused, kAbort, kAborted},
    {kFault, kRecovered, kLearning, nullptr, nullptr, nullptr, true},
    {kFault, kAbort, kAborted},
    // Line 3-4: the next colour, or the end.
    {kSelectColor, kFrame, kLearningColor, colorChosen, "colorChosen"},
    {kSelectColor, kFrame, kOperating, operateAfterLearning, "operateAfterLearning"},
    {kSelectColor, kFrame, kDone},
    // Line 24: Time[Color] is up, whatever the colour's attempt is doing.
    {kLearningColor, kTick, kNextColor, colorTimeExceeded, "colorTimeExceeded"},
    // Lines 5-8 and 22.
    {kSelectTarget, kFrame, kMoving},
    // Near the target and lost, with no landmark to turn to: the pose first.
    {kMoving, kFrame, kRelocalising, poseUncertain, "poseUncertain", stopMotion},
    {kMoving, kFrame, kValidating, candidateShowsColor, "candidateShowsColor", stopMotion},
    {kMoving, kFrame, kModelling, targetRegionFound, "targetRegionFound", stopMotion},
    {kMoving, kFrame, kSearching, atTargetPose, "atTargetPose", startRotation},
    {kMoving, kFrame, kNoState, nullptr, nullptr, steer},  // monitored frame by frame
    {kSearching, kFrame, kValidating, candidateShowsColor, "candidateShowsColor", stopMotion},
    {kSearching, kFrame, kModelling, targetRegionFound, "targetRegionFound", stopMotion},
    // A later station of a long wall not found: learn from the earlier ones.
    {kSearching, kFrame, kFitTest, stationMissed, "stationMissed", stopMotion},
    {kSearching, kFrame, kNextColor, rotationExceeded, "rotationExceeded"},
    {kSearching, kFrame, kNoState},  // keep turning
    {kRelocalising, kFrame, kMoving, poseFixed, "poseFixed", steer},
    // No clear fit: the walk goes on as before, Valid() still guarding the
    // samples (leaving the colour instead cost corridor 1 the colours that
    // the walk would have found).
    {kRelocalising, kFrame, kMoving, relocalisationFailed, "relocalisationFailed", steer},
    {kRelocalising, kFrame, kNoState, nullptr, nullptr, relocalise},  // views, turns
    // Lines 9-16. Line 9 over every station of a long wall, then the test.
    {kCollecting, kFrame, kSelectTarget, stationSampled, "stationSampled", nextStation},
    {kCollecting, kFrame, kLearnHistogram, refinementSampled, "refinementSampled"},
    {kCollecting, kFrame, kFitTest, enoughSamples, "enoughSamples"},
    {kCollecting, kFrame, kSelectTarget, candidateLost, "candidateLost"},
    {kCollecting, kFrame, kNoState, nullptr, nullptr, collectSamples},
    {kFitTest, kFrame, kLearnGaussian, gaussianFits, "gaussianFits"},
    {kFitTest, kFrame, kLearnHistogram},
    {kLearnGaussian, kFrame, kUpdatingMap},
    {kLearnHistogram, kFrame, kUpdatingMap},
    // Lines 17-20: an invalid colour is removed and the attempt starts over
    // until Time[Color] runs out. A valid histogram is refined (line 15) from
    // the colour's other candidates; a refinement that is not valid is undone.
    {kUpdatingMap, kFrame, kValidating},
    {kValidating, kFrame, kSelectTarget, refinable, "refinable", refine},
    {kValidating, kFrame, kNextColor, colorValid, "colorValid"},
    {kValidating, kFrame, kNextColor, refining, "refining", revertRefinement},
    {kValidating, kFrame, kSelectTarget, nullptr, "else", removeColorFromMap},
    // Lines 25-26 ran on entry; back to line 4.
    {kNextColor, kFrame, kSelectColor},
    // After learning: the light broke colours (the monitor, with automatic
    // relearning on), or the operator queued some, and Algorithm 1 takes
    // them again from here; the colours still valid stay in the map.
    {kOperating, kRelearn, kSelectColor, relearnPending, "relearnPending"},
    {kPatrolling, kFrame, kSelectColor, mapNeedsRelearn, "mapNeedsRelearn", beginRelearn},
    {kPatrolling, kFrame, kSelectColor, relearnPending, "relearnPending"},
    // Colours given up on (Time[Color] ran out) are tried again now and then.
    {kPatrolling, kFrame, kSelectColor, retryDue, "retryDue", retryUnlearnt},
    {kPatrolling, kFrame, kNoState, atPatrolPoint, "atPatrolPoint", nextPatrolPoint},
    {kPatrolling, kFrame, kNoState, nullptr, nullptr, steer},
}};

const std::array<const char*, kEventCount> kEventNames{
    "Start", "Pause",    "Resume",     "Abort",     "Frame",
    "Tick",  "HalFault", "CameraLost", "Recovered", "Relearn"};

}  // namespace

std::span<const hsm::StateDef<ColorLearningContext>> states() {
  return kStates;
}
std::span<const hsm::TransitionDef<ColorLearningContext>> transitions() {
  return kTransitions;
}
std::span<const char* const> eventNames() {
  return kEventNames;
}

}  // namespace autochroma::color_learning
