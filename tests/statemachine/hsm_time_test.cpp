// Time in state and timers, with time moved by hand.
#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hsm/machine.hpp"
#include "hsm/recording_observer.hpp"

namespace autochroma::hsm {
namespace {

using Lines = std::vector<std::string>;

struct TimeCtx;
using TimeMachine = Machine<TimeCtx>;

struct TimeCtx {
  TimeMachine* machine = nullptr;
  RecordingObserver* trace = nullptr;
};

// Top
//   Waiting (initial; its entry arms timer 0 for 1 ms, posting Timeout)
//   Other
// Done
enum : StateId { kTop, kWaiting, kOther, kDone, kStateCount };
enum : EventId { kTimeout, kStep, kRestart, kA, kB, kEventCount };

const std::array<const char*, kEventCount> kEventNames = {"Timeout", "Step", "Restart", "A", "B"};

constexpr int64_t kWaitUs = 1000;

void armTimeout(TimeCtx& c) {
  c.machine->startTimer(0, kWaitUs, Event::of(kTimeout));
}
void noteA(TimeCtx& c, const Event& e) {
  c.trace->note("A " + std::to_string(e.as<int32_t>()));
}
void noteB(TimeCtx& c, const Event&) {
  c.trace->note("B");
}

const std::array<StateDef<TimeCtx>, kStateCount> kStates = {{
    {.name = "Top", .initial = kWaiting},
    {.name = "Waiting", .parent = kTop, .entry = armTimeout},
    {.name = "Other", .parent = kTop},
    {.name = "Done"},
}};

const std::array<TransitionDef<TimeCtx>, 6> kTransitions = {{
    {.source = kWaiting, .event = kTimeout, .target = kDone},
    {.source = kWaiting, .event = kStep, .target = kOther},
    {.source = kTop, .event = kRestart, .target = kTop},
    {.source = kDone, .event = kRestart, .target = kTop},
    {.source = kTop, .event = kA, .target = kNoState, .action = noteA},
    {.source = kTop, .event = kB, .target = kNoState, .action = noteB},
}};

class HsmTime : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_.machine = &machine_;
    ctx_.trace = &trace_;
    machine_.setObserver(&trace_);
  }

  hal::ManualClock clock_{50'000};
  TimeCtx ctx_;
  TimeMachine machine_{kStates, kTransitions, kEventNames, kTop, ctx_, clock_};
  RecordingObserver trace_{machine_};
};

TEST_F(HsmTime, TimeInStateCountsFromEachStatesEntry) {
  EXPECT_EQ(machine_.timeInStateUs(kTop), 0);  // not started
  machine_.start();
  clock_.advanceUs(300);
  EXPECT_EQ(machine_.timeInStateUs(kTop), 300);
  EXPECT_EQ(machine_.timeInStateUs(kWaiting), 300);
  machine_.dispatch(Event::of(kStep));
  clock_.advanceUs(200);
  EXPECT_EQ(machine_.timeInStateUs(kOther), 200);
  EXPECT_EQ(machine_.timeInStateUs(kTop), 500);    // Top stayed active
  EXPECT_EQ(machine_.timeInStateUs(kWaiting), 0);  // no longer active
  EXPECT_EQ(machine_.timeInStateUs(kDone), 0);
  EXPECT_EQ(machine_.timeInStateUs(kNoState), 0);
}

TEST_F(HsmTime, SelfTransitionRestartsTheClock) {
  machine_.start();
  clock_.advanceUs(700);
  machine_.dispatch(Event::of(kRestart));
  clock_.advanceUs(40);
  EXPECT_EQ(machine_.timeInStateUs(kTop), 40);
  EXPECT_EQ(machine_.timeInStateUs(kWaiting), 40);
}

TEST_F(HsmTime, InternalTransitionKeepsTheClock) {
  machine_.start();
  clock_.advanceUs(700);
  machine_.dispatch(Event::of(kA, int32_t{1}));
  clock_.advanceUs(40);
  EXPECT_EQ(machine_.timeInStateUs(kWaiting), 740);
}

TEST_F(HsmTime, TimerFiresOnceAtItsDueTime) {
  machine_.start();
  trace_.take();
  clock_.advanceUs(kWaitUs - 1);
  machine_.tick();
  EXPECT_EQ(machine_.active(), kWaiting);
  EXPECT_TRUE(trace_.lines().empty());
  clock_.advanceUs(1);
  machine_.tick();
  EXPECT_EQ(trace_.take(),
            (Lines{"exit Waiting", "exit Top", "enter Done", "Waiting -> Done on Timeout"}));
  clock_.advanceUs(10 * kWaitUs);
  machine_.tick();
  EXPECT_TRUE(trace_.lines().empty());  // fired once: no "unhandled Timeout in Done"
}

TEST_F(HsmTime, RearmingReplacesTheTimer) {
  machine_.start();
  clock_.advanceUs(600);
  machine_.startTimer(0, kWaitUs, Event::of(kTimeout));  // now due at 1600
  clock_.advanceUs(600);
  machine_.tick();
  EXPECT_EQ(machine_.active(), kWaiting);
  clock_.advanceUs(400);
  machine_.tick();
  EXPECT_EQ(machine_.active(), kDone);
}

TEST_F(HsmTime, CancelledTimerDoesNotFire) {
  machine_.start();
  machine_.cancelTimer(0);
  clock_.advanceUs(5 * kWaitUs);
  machine_.tick();
  EXPECT_EQ(machine_.active(), kWaiting);
}

TEST_F(HsmTime, DueTimersPostInDueOrder) {
  machine_.start();
  machine_.cancelTimer(0);
  trace_.take();
  machine_.startTimer(0, 300, Event::of(kA, int32_t{300}));
  machine_.startTimer(1, 100, Event::of(kA, int32_t{100}));
  machine_.startTimer(2, 200, Event::of(kA, int32_t{200}));
  machine_.startTimer(3, 100, Event::of(kB));  // same time as slot 1: slot order
  clock_.advanceUs(250);
  machine_.tick();
  EXPECT_EQ(trace_.take(), (Lines{"A 100", "B", "A 200"}));
  clock_.advanceUs(50);
  machine_.tick();
  EXPECT_EQ(trace_.take(), (Lines{"A 300"}));
}

TEST_F(HsmTime, TimerArmedOnReentryStartsFromTheReentry) {
  machine_.start();
  machine_.dispatch(Event::of(kStep));  // leaves Waiting; its timer stays armed
  machine_.cancelTimer(0);              // what Waiting's exit would do in a real machine
  clock_.advanceUs(5000);
  machine_.dispatch(Event::of(kRestart));  // re-enters Waiting: armed for 1 ms from now
  clock_.advanceUs(kWaitUs - 1);
  machine_.tick();
  EXPECT_EQ(machine_.active(), kWaiting);
  clock_.advanceUs(1);
  machine_.tick();
  EXPECT_EQ(machine_.active(), kDone);
}

TEST_F(HsmTime, BadTimerSlotsAreRefused) {
  EXPECT_THROW(machine_.startTimer(kMaxTimers, 1, Event::of(kA)), std::out_of_range);
  EXPECT_THROW(machine_.startTimer(-1, 1, Event::of(kA)), std::out_of_range);
  EXPECT_THROW(machine_.cancelTimer(kMaxTimers), std::out_of_range);
}

}  // namespace
}  // namespace autochroma::hsm
