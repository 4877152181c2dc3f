// The engine's transition semantics on one machine with three nested levels,
// asserted as exact entry / exit / action sequences.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hsm/machine.hpp"
#include "hsm/recording_observer.hpp"

namespace autochroma::hsm {
namespace {

using Lines = std::vector<std::string>;

struct Ctx {
  int choice = 0;  // bit 0: the "left" guard passes; bit 1: the "right" guard
  RecordingObserver* trace = nullptr;
};

// A
//   A1
//     A1a
//       A1a1 (initial)
//       A1a2
//     A1b
//   A2
// B
//   B1
//     B1a (initial)
//     B1b
//       B1b1
//   B2
// H (shallow history)
//   H1 (initial)
//   H2
//     H2a (initial)
//     H2b
enum : StateId {
  kA,
  kA1,
  kA1a,
  kA1a1,
  kA1a2,
  kA1b,
  kA2,
  kB,
  kB1,
  kB1a,
  kB1b,
  kB1b1,
  kB2,
  kH,
  kH1,
  kH2,
  kH2a,
  kH2b,
  kStateCount
};

enum : EventId {
  kSib,
  kAcross,
  kUp,
  kReset,
  kSelf,
  kPoke,
  kChoose,
  kGoB,
  kNothing,
  kDeep,
  kEnterH,
  kPlainH,
  kNext,
  kLeave,
  kBack,
  kEventCount
};

const std::array<const char*, kEventCount> kEventNames = {
    "Sib",     "Across", "Up",     "Reset",  "Self", "Poke",  "Choose", "GoB",
    "Nothing", "Deep",   "EnterH", "PlainH", "Next", "Leave", "Back"};

const std::array<StateDef<Ctx>, kStateCount> kStates = {{
    {.name = "A", .initial = kA1},
    {.name = "A1", .parent = kA, .initial = kA1a},
    {.name = "A1a", .parent = kA1, .initial = kA1a1},
    {.name = "A1a1", .parent = kA1a},
    {.name = "A1a2", .parent = kA1a},
    {.name = "A1b", .parent = kA1},
    {.name = "A2", .parent = kA},
    {.name = "B", .initial = kB1},
    {.name = "B1", .parent = kB, .initial = kB1a},
    {.name = "B1a", .parent = kB1},
    {.name = "B1b", .parent = kB1, .initial = kB1b1},
    {.name = "B1b1", .parent = kB1b},
    {.name = "B2", .parent = kB},
    {.name = "H", .initial = kH1, .history = History::kShallow},
    {.name = "H1", .parent = kH},
    {.name = "H2", .parent = kH, .initial = kH2a},
    {.name = "H2a", .parent = kH2},
    {.name = "H2b", .parent = kH2},
}};

bool left(const Ctx& c, const Event&) {
  return (c.choice & 1) != 0;
}
bool right(const Ctx& c, const Event&) {
  return (c.choice & 2) != 0;
}
void noteAcross(Ctx& c, const Event&) {
  c.trace->note("action Across");
}
void notePoke(Ctx& c, const Event&) {
  c.trace->note("action Poke");
}

const std::array<TransitionDef<Ctx>, 17> kTransitions = {{
    {.source = kA1a1, .event = kSib, .target = kA1a2},
    {.source = kA1a1, .event = kAcross, .target = kB1b1, .action = noteAcross},
    {.source = kA1a2, .event = kUp, .target = kA},
    {.source = kA1, .event = kReset, .target = kA2},
    {.source = kA1a, .event = kSelf, .target = kA1a},
    {.source = kA1, .event = kPoke, .target = kNoState, .action = notePoke},
    {.source = kA1a1, .event = kChoose, .target = kA1b, .guard = left, .guard_name = "left"},
    {.source = kA1a1, .event = kChoose, .target = kA2, .guard = right, .guard_name = "right"},
    {.source = kA, .event = kChoose, .target = kB},
    {.source = kA, .event = kGoB, .target = kB},
    {.source = kA, .event = kDeep, .target = kA1a2},
    {.source = kB, .event = kEnterH, .target = kH, .to_history = true},
    {.source = kB, .event = kPlainH, .target = kH},
    {.source = kH1, .event = kNext, .target = kH2},
    {.source = kH2a, .event = kNext, .target = kH2b},
    {.source = kH, .event = kLeave, .target = kB},
    {.source = kB1b1, .event = kBack, .target = kA1a1},
}};

using TestMachine = Machine<Ctx>;

class HsmEngine : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_.trace = &trace_;
    machine_.setObserver(&trace_);
  }

  // Starts the machine and forgets the initial descent, which has its own test.
  void started() {
    machine_.start();
    trace_.take();
  }

  Lines send(EventId id) {
    machine_.dispatch(Event::of(id));
    return trace_.take();
  }

  hal::ManualClock clock_;
  Ctx ctx_;
  TestMachine machine_{kStates, kTransitions, kEventNames, kA, ctx_, clock_};
  RecordingObserver trace_{machine_};
};

TEST_F(HsmEngine, StartDescendsThroughInitialChildren) {
  EXPECT_EQ(machine_.active(), kNoState);
  machine_.start();
  EXPECT_EQ(trace_.take(), (Lines{"enter A", "enter A1", "enter A1a", "enter A1a1"}));
  EXPECT_EQ(machine_.active(), kA1a1);
}

TEST_F(HsmEngine, StartTwiceIsRefused) {
  machine_.start();
  EXPECT_THROW(machine_.start(), std::logic_error);
}

TEST_F(HsmEngine, TransitionBetweenSiblings) {
  started();
  EXPECT_EQ(send(kSib), (Lines{"exit A1a1", "enter A1a2", "A1a1 -> A1a2 on Sib"}));
  EXPECT_EQ(machine_.active(), kA1a2);
}

TEST_F(HsmEngine, TransitionAcrossThreeLevelsGoesThroughTheTop) {
  started();
  EXPECT_EQ(send(kAcross),
            (Lines{"exit A1a1", "exit A1a", "exit A1", "exit A", "action Across", "enter B",
                   "enter B1", "enter B1b", "enter B1b1", "A1a1 -> B1b1 on Across"}));
  EXPECT_EQ(send(kBack), (Lines{"exit B1b1", "exit B1b", "exit B1", "exit B", "enter A", "enter A1",
                                "enter A1a", "enter A1a1", "B1b1 -> A1a1 on Back"}));
}

TEST_F(HsmEngine, TransitionToAnAncestorReentersItsInitialPath) {
  started();
  send(kSib);
  // Local semantics: the target A is the LCA, so it stays active and only its
  // initial path below it is re-entered.
  EXPECT_EQ(send(kUp), (Lines{"exit A1a2", "exit A1a", "exit A1", "enter A1", "enter A1a",
                              "enter A1a1", "A1a2 -> A1a1 on Up"}));
}

TEST_F(HsmEngine, TransitionToADescendantKeepsTheSource) {
  started();
  send(kReset);
  EXPECT_EQ(send(kDeep),
            (Lines{"exit A2", "enter A1", "enter A1a", "enter A1a2", "A2 -> A1a2 on Deep"}));
}

TEST_F(HsmEngine, CompositeSourceExitsTheDeepLeafFirst) {
  started();
  EXPECT_EQ(send(kReset),
            (Lines{"exit A1a1", "exit A1a", "exit A1", "enter A2", "A1a1 -> A2 on Reset"}));
  EXPECT_EQ(machine_.active(), kA2);
}

TEST_F(HsmEngine, SelfTransitionExitsAndReentersTheSource) {
  started();
  send(kSib);
  EXPECT_EQ(send(kSelf),
            (Lines{"exit A1a2", "exit A1a", "enter A1a", "enter A1a1", "A1a2 -> A1a1 on Self"}));
}

TEST_F(HsmEngine, InternalTransitionRunsTheActionOnly) {
  started();
  EXPECT_EQ(send(kPoke), (Lines{"action Poke"}));
  EXPECT_EQ(machine_.active(), kA1a1);
}

TEST_F(HsmEngine, GuardsChooseBetweenTransitions) {
  started();
  ctx_.choice = 1;
  EXPECT_EQ(send(kChoose), (Lines{"exit A1a1", "exit A1a", "enter A1b", "A1a1 -> A1b on Choose"}));
}

TEST_F(HsmEngine, SecondGuardTakenWhenTheFirstFails) {
  started();
  ctx_.choice = 2;
  EXPECT_EQ(send(kChoose),
            (Lines{"exit A1a1", "exit A1a", "exit A1", "enter A2", "A1a1 -> A2 on Choose"}));
}

TEST_F(HsmEngine, TableOrderDecidesWhenBothGuardsPass) {
  started();
  ctx_.choice = 3;
  send(kChoose);
  EXPECT_EQ(machine_.active(), kA1b);
}

TEST_F(HsmEngine, AllGuardsFailingFallsThroughToTheParent) {
  started();
  ctx_.choice = 0;
  EXPECT_EQ(send(kChoose), (Lines{"exit A1a1", "exit A1a", "exit A1", "exit A", "enter B",
                                  "enter B1", "enter B1a", "A1a1 -> B1a on Choose"}));
}

TEST_F(HsmEngine, EventBubblesToTheAncestorThatHandlesIt) {
  started();
  send(kSib);  // from A1a2 too, which has no transition on GoB
  EXPECT_EQ(send(kGoB), (Lines{"exit A1a2", "exit A1a", "exit A1", "exit A", "enter B", "enter B1",
                               "enter B1a", "A1a2 -> B1a on GoB"}));
}

TEST_F(HsmEngine, UnhandledEventsAreReported) {
  started();
  EXPECT_EQ(send(kNothing), (Lines{"unhandled Nothing in A1a1"}));
  EXPECT_EQ(send(kLeave), (Lines{"unhandled Leave in A1a1"}));  // handled only in H
  EXPECT_EQ(send(200), (Lines{"unhandled ? in A1a1"}));         // an id without a name
  EXPECT_EQ(machine_.active(), kA1a1);
}

TEST_F(HsmEngine, ShallowHistoryDefaultsToTheInitialChild) {
  started();
  send(kGoB);
  EXPECT_EQ(send(kEnterH),
            (Lines{"exit B1a", "exit B1", "exit B", "enter H", "enter H1", "B1a -> H1 on EnterH"}));
}

TEST_F(HsmEngine, ShallowHistoryResumesTheLastChild) {
  started();
  send(kGoB);
  send(kEnterH);
  send(kNext);  // H1 -> H2 (H2a)
  send(kNext);  // H2a -> H2b
  ASSERT_EQ(machine_.activePath(), "H > H2 > H2b");
  EXPECT_EQ(send(kLeave), (Lines{"exit H2b", "exit H2", "exit H", "enter B", "enter B1",
                                 "enter B1a", "H2b -> B1a on Leave"}));
  // Shallow: H resumes H2, but H2 starts again from its initial child.
  EXPECT_EQ(send(kEnterH), (Lines{"exit B1a", "exit B1", "exit B", "enter H", "enter H2",
                                  "enter H2a", "B1a -> H2a on EnterH"}));
}

TEST_F(HsmEngine, EnteringWithoutHistoryIgnoresIt) {
  started();
  send(kGoB);
  send(kEnterH);
  send(kNext);
  send(kLeave);
  send(kPlainH);
  EXPECT_EQ(machine_.activePath(), "H > H1");
}

TEST_F(HsmEngine, IsInCoversTheLeafAndItsAncestors) {
  EXPECT_FALSE(machine_.isIn(kA));
  started();
  EXPECT_TRUE(machine_.isIn(kA1a1));
  EXPECT_TRUE(machine_.isIn(kA1a));
  EXPECT_TRUE(machine_.isIn(kA));
  EXPECT_FALSE(machine_.isIn(kA1a2));
  EXPECT_FALSE(machine_.isIn(kB));
  EXPECT_FALSE(machine_.isIn(kNoState));
}

TEST_F(HsmEngine, ActivePathNamesTheStatesFromTheTop) {
  EXPECT_EQ(machine_.activePath(), "");
  started();
  EXPECT_EQ(machine_.activePath(), "A > A1 > A1a > A1a1");
  send(kAcross);
  EXPECT_EQ(machine_.activePath(), "B > B1 > B1b > B1b1");
  send(kBack);
  send(kReset);
  EXPECT_EQ(machine_.activePath(), "A > A2");
}

TEST_F(HsmEngine, AccessorsDescribeTheTables) {
  EXPECT_EQ(machine_.stateCount(), static_cast<size_t>(kStateCount));
  EXPECT_STREQ(machine_.state(kB1b).name, "B1b");
  EXPECT_EQ(machine_.state(kB1b).initial, kB1b1);
  EXPECT_THROW(machine_.state(kStateCount), std::out_of_range);
  EXPECT_STREQ(machine_.eventName(kEnterH), "EnterH");
  EXPECT_STREQ(machine_.eventName(kEventCount), "?");
}

TEST_F(HsmEngine, WorksWithoutAnObserver) {
  machine_.setObserver(nullptr);
  machine_.start();
  machine_.dispatch(Event::of(kAcross));
  machine_.dispatch(Event::of(kNothing));
  EXPECT_EQ(machine_.active(), kB1b1);
  EXPECT_EQ(trace_.lines(), (Lines{"action Across"}));
}

}  // namespace
}  // namespace autochroma::hsm
