#include "free_space/free_space_machine.hpp"

#include <array>

namespace autochroma::free_space {
namespace {

using Ctx = FreeSpaceContext;
using hsm::Event;
using hsm::History;
using hsm::kNoState;
using StateDef = hsm::StateDef<Ctx>;
using TransitionDef = hsm::TransitionDef<Ctx>;

bool enoughFrames(const Ctx& c, const Event&) {
  return c.enoughFrames();
}
bool routeFinished(const Ctx& c, const Event&) {
  return c.routeFinished();
}
bool enoughLabelledPixels(const Ctx& c, const Event&) {
  return c.enoughLabelledPixels();
}
bool modelValid(const Ctx& c, const Event&) {
  return c.modelValid();
}
bool attemptsLeft(const Ctx& c, const Event&) {
  return c.attemptsLeft();
}

void drive(Ctx& c, const Event&) {
  c.drive();
}
void collectFrame(Ctx& c, const Event&) {
  c.collectFrame();
}

void startAttempt(Ctx& c, const Event&) {
  c.startAttempt();
}

void enterCollecting(Ctx& c) {
  c.resumeCollecting();
}
void exitCollecting(Ctx& c) {
  c.stopMotion();
}
void enterLabelling(Ctx& c) {
  c.labelFrames();
}
void enterTraining(Ctx& c) {
  c.train();
}
void enterValidating(Ctx& c) {
  c.validate();
}
void enterPublishing(Ctx& c) {
  c.publish();
}
void enterEnd(Ctx& c) {
  c.writeResults();
}

constexpr uint64_t bit(EventKind e) {
  return uint64_t{1} << e;
}

const std::array<StateDef, kStateCount> kStates{{
    {"Idle", kNoState, kNoState, History::kNone, nullptr, nullptr, 0},
    {"Learning", kNoState, kCollecting, History::kShallow, nullptr, nullptr, 0},
    {"Collecting", kLearning, kNoState, History::kNone, enterCollecting, exitCollecting, 0},
    {"Labelling", kLearning, kNoState, History::kNone, enterLabelling, nullptr, 0},
    {"Training", kLearning, kNoState, History::kNone, enterTraining, nullptr, 0},
    {"Validating", kLearning, kNoState, History::kNone, enterValidating, nullptr, 0},
    {"Publishing", kLearning, kNoState, History::kNone, enterPublishing, nullptr, 0},
    // A Start while paused is kept for after Resume rather than lost.
    {"Paused", kNoState, kNoState, History::kNone, nullptr, nullptr, bit(kStart)},
    {"Fault", kNoState, kNoState, History::kNone, nullptr, nullptr, 0},
    {"Done", kNoState, kNoState, History::kNone, enterEnd, nullptr, 0},
    {"Failed", kNoState, kNoState, History::kNone, enterEnd, nullptr, 0},
    {"Aborted", kNoState, kNoState, History::kNone, nullptr, nullptr, 0},
}};

// In table order within a source: the first transition whose guard holds wins.
const std::array<TransitionDef, 21> kTransitions{{
    {kIdle, kStart, kLearning, nullptr, nullptr, startAttempt},
    {kIdle, kAbort, kAborted},
    {kLearning, kPause, kPaused},
    {kLearning, kAbort, kAborted},
    {kLearning, kHalFault, kFault},
    {kPaused, kResume, kLearning, nullptr, nullptr, nullptr, true},
    {kPaused, kAbort, kAborted},
    {kFault, kRecovered, kLearning, nullptr, nullptr, nullptr, true},
    {kFault, kAbort, kAborted},
    // Collecting: drive every cycle until the sets are full or the route has
    // been driven; keep the frames the robot asked for.
    {kCollecting, kTick, kLabelling, enoughFrames, "enoughFrames"},
    {kCollecting, kTick, kLabelling, routeFinished, "routeFinished"},
    {kCollecting, kTick, kNoState, nullptr, nullptr, drive},
    {kCollecting, kFrame, kNoState, nullptr, nullptr, collectFrame},
    // Labelling gives too few pixels to learn from: collect more, or give up.
    // The rest is computation: each step runs on entry, the next Tick moves on.
    {kLabelling, kTick, kTraining, enoughLabelledPixels, "enoughLabelledPixels"},
    {kLabelling, kTick, kCollecting, attemptsLeft, "attemptsLeft", startAttempt},
    {kLabelling, kTick, kFailed},
    {kTraining, kTick, kValidating},
    {kValidating, kTick, kPublishing, modelValid, "modelValid"},
    {kValidating, kTick, kCollecting, attemptsLeft, "attemptsLeft", startAttempt},
    {kValidating, kTick, kFailed},
    {kPublishing, kTick, kDone},
}};

const std::array<const char*, kEventCount> kEventNames{"Start", "Pause", "Resume",   "Abort",
                                                       "Frame", "Tick",  "HalFault", "Recovered"};

}  // namespace

std::span<const hsm::StateDef<FreeSpaceContext>> states() {
  return kStates;
}
std::span<const hsm::TransitionDef<FreeSpaceContext>> transitions() {
  return kTransitions;
}
std::span<const char* const> eventNames() {
  return kEventNames;
}

}  // namespace autochroma::free_space
