// The constructor refuses inconsistent tables, naming the state at fault.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hsm/machine.hpp"

namespace autochroma::hsm {
namespace {

struct Ctx {};

using States = std::vector<StateDef<Ctx>>;
using Transitions = std::vector<TransitionDef<Ctx>>;

const std::vector<const char*> kEventNames = {"Go", "Stop"};

// The message of the std::invalid_argument the constructor throws, or "" if
// it accepts the tables.
std::string rejection(const States& states, const Transitions& transitions = {},
                      StateId initial = 0) {
  Ctx ctx;
  hal::ManualClock clock;
  try {
    const Machine<Ctx> machine(states, transitions, kEventNames, initial, ctx, clock);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// Top (initial Leaf), Leaf, Other: valid, and the base each case breaks.
States valid() {
  return {{.name = "Top", .initial = 1}, {.name = "Leaf", .parent = 0}, {.name = "Other"}};
}

TEST(HsmValidation, AcceptsAValidMachine) {
  EXPECT_EQ(rejection(valid(), {{.source = 1, .event = 0, .target = 2}}), "");
}

TEST(HsmValidation, RejectsAnEmptyMachine) {
  EXPECT_EQ(rejection({}), "hsm: the machine has no states");
}

TEST(HsmValidation, RejectsAMissingParent) {
  States s = valid();
  s[2].parent = 7;
  EXPECT_EQ(rejection(s), "hsm: state 'Other' (id 2): parent 7 does not exist");
}

TEST(HsmValidation, RejectsAParentCycle) {
  States s = valid();
  s[2].parent = 3;
  s.push_back({.name = "Loop", .parent = 2});
  s[2].initial = 3;
  s[3].initial = 2;
  EXPECT_EQ(rejection(s), "hsm: state 'Other' (id 2): its parents form a cycle");
}

TEST(HsmValidation, RejectsAStateThatIsItsOwnParent) {
  States s = valid();
  s[2].parent = 2;
  EXPECT_EQ(rejection(s), "hsm: state 'Other' (id 2): its parents form a cycle");
}

TEST(HsmValidation, RejectsNestingDeeperThanTheLimit) {
  // A chain of kMaxDepth states is fine; one more is not.
  States s;
  for (int i = 0; i <= kMaxDepth; ++i) {
    static const char* const kNames[] = {"L0", "L1", "L2", "L3", "L4", "L5", "L6", "L7", "L8"};
    s.push_back({.name = kNames[i],
                 .parent = i == 0 ? kNoState : static_cast<StateId>(i - 1),
                 .initial = static_cast<StateId>(i + 1)});
  }
  s.back().initial = kNoState;
  EXPECT_EQ(rejection(s), "hsm: state 'L8' (id 8): nested 9 levels deep; at most 8 are allowed");
  s.pop_back();
  s.back().initial = kNoState;
  EXPECT_EQ(rejection(s), "");
}

TEST(HsmValidation, RejectsAnInitialThatIsNotAChild) {
  States s = valid();
  s[0].initial = 2;
  EXPECT_EQ(rejection(s),
            "hsm: state 'Top' (id 0): initial 'Other' (id 2) is not one of its children");
  s[0].initial = 40;
  EXPECT_EQ(rejection(s), "hsm: state 'Top' (id 0): initial #40 is not one of its children");
}

TEST(HsmValidation, RejectsACompositeWithoutInitial) {
  States s = valid();
  s[0].initial = kNoState;
  EXPECT_EQ(rejection(s), "hsm: state 'Top' (id 0): a composite state needs an initial child");
}

TEST(HsmValidation, RejectsHistoryOnALeaf) {
  States s = valid();
  s[2].history = History::kShallow;
  EXPECT_EQ(rejection(s), "hsm: state 'Other' (id 2): a leaf state cannot keep a history");
}

TEST(HsmValidation, RejectsBadNames) {
  States s = valid();
  s[1].name = "Two words";
  EXPECT_EQ(rejection(s),
            "hsm: state 'Two words' (id 1): the name must be an identifier "
            "([A-Za-z_][A-Za-z0-9_]*)");
  s[1].name = "";
  EXPECT_EQ(rejection(s),
            "hsm: state '' (id 1): the name must be an identifier "
            "([A-Za-z_][A-Za-z0-9_]*)");
  s[1].name = nullptr;
  EXPECT_EQ(rejection(s),
            "hsm: state '' (id 1): the name must be an identifier "
            "([A-Za-z_][A-Za-z0-9_]*)");
  s[1].name = "Other";
  EXPECT_EQ(rejection(s), "hsm: state 'Other' (id 2): the name is used by another state");
}

TEST(HsmValidation, RejectsAMissingInitialState) {
  EXPECT_EQ(rejection(valid(), {}, 3), "hsm: the machine's initial state 3 does not exist");
}

TEST(HsmValidation, RejectsTransitionsBetweenMissingStates) {
  EXPECT_EQ(rejection(valid(), {{.source = 9, .event = 0, .target = 1}}),
            "hsm: transition 0 (from state #9 on event 'Go'): the source does not exist");
  EXPECT_EQ(rejection(valid(), {{.source = 1, .event = 0, .target = 2},
                                {.source = 1, .event = 5, .target = 3}}),
            "hsm: transition 1 (from state 'Leaf' (id 1) on event 5): target 3 does not exist");
}

TEST(HsmValidation, RejectsHistoryEntriesIntoStatesWithoutHistory) {
  EXPECT_EQ(rejection(valid(), {{.source = 2, .event = 1, .target = 0, .to_history = true}}),
            "hsm: transition 0 (from state 'Other' (id 2) on event 'Stop'): enters 'Top' (id 0) "
            "through history, but that state keeps none");
  EXPECT_EQ(rejection(valid(), {{.source = 2, .event = 1, .target = kNoState, .to_history = true}}),
            "hsm: transition 0 (from state 'Other' (id 2) on event 'Stop'): an internal transition "
            "cannot enter through history");
  States s = valid();
  s[0].history = History::kShallow;
  EXPECT_EQ(rejection(s, {{.source = 2, .event = 1, .target = 0, .to_history = true}}), "");
}

}  // namespace
}  // namespace autochroma::hsm
