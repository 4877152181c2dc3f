// The diagrams generated from a small machine, compared with golden text.
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "hal/clock.hpp"
#include "hsm/machine.hpp"

namespace autochroma::hsm {
namespace {

struct Ctx {};

// Idle (initial)
// Active (shallow history)
//   Running (initial)
//     Fast (initial)
//     Slow
//   Paused
// Error
enum : StateId { kIdle, kActive, kRunning, kFast, kSlow, kPaused, kError, kStateCount };
enum : EventId { kStart, kPause, kResume, kStop, kTick, kFail, kReset, kSlower, kEventCount };

const std::array<const char*, kEventCount> kEventNames = {"Start", "Pause", "Resume", "Stop",
                                                          "Tick",  "Fail",  "Reset",  "Slower"};

bool always(const Ctx&, const Event&) {
  return true;
}

const std::array<StateDef<Ctx>, kStateCount> kStates = {{
    {.name = "Idle"},
    {.name = "Active", .initial = kRunning, .history = History::kShallow},
    {.name = "Running", .parent = kActive, .initial = kFast},
    {.name = "Fast", .parent = kRunning},
    {.name = "Slow", .parent = kRunning},
    {.name = "Paused", .parent = kActive},
    {.name = "Error"},
}};

const std::array<TransitionDef<Ctx>, 10> kTransitions = {{
    {.source = kIdle, .event = kStart, .target = kActive, .guard = always, .guard_name = "ready"},
    {.source = kRunning, .event = kPause, .target = kPaused},
    {.source = kPaused, .event = kResume, .target = kRunning},
    {.source = kActive, .event = kStop, .target = kIdle},
    {.source = kActive, .event = kTick, .target = kNoState},
    {.source = kIdle, .event = kResume, .target = kActive, .to_history = true},
    {.source = kFast, .event = kSlower, .target = kSlow, .guard = always},  // unnamed guard
    {.source = kSlow, .event = kFail, .target = kError, .guard = always, .guard_name = "x: y; #1"},
    {.source = kError, .event = kReset, .target = kIdle},
    {.source = kPaused, .event = kReset, .target = kPaused},
}};

class HsmDiagram : public ::testing::Test {
 protected:
  Ctx ctx_;
  hal::ManualClock clock_;
  Machine<Ctx> machine_{kStates, kTransitions, kEventNames, kIdle, ctx_, clock_};
};

TEST_F(HsmDiagram, Mermaid) {
  const std::string expected = R"mmd(stateDiagram-v2
    [*] --> Idle
    Idle
    state Active {
        [*] --> Running
        state Running {
            [*] --> Fast
            Fast
            Slow
            Fast --> Slow : Slower [?]
        }
        Paused
        Running --> Paused : Pause
        Paused --> Running : Resume
        Paused --> Paused : Reset
    }
    Error
    Idle --> Active : Start [ready]
    Active --> Idle : Stop
    Active --> Active : Tick (internal)
    Idle --> Active : Resume / H
    Slow --> Error : Fail [x#58; y#59; #35;1]
    Error --> Idle : Reset
)mmd";
  EXPECT_EQ(machine_.toMermaid(), expected);
}

TEST_F(HsmDiagram, Graphviz) {
  const std::string expected = R"dot(digraph hsm {
    compound=true;
    node [shape=box, style=rounded];
    "[*]" [shape=point];
    "[*]" -> "Idle";
    "Idle";
    subgraph "cluster_Active" {
        label="Active";
        "Active" [shape=point];
        "Active" -> "Running";
        subgraph "cluster_Running" {
            label="Running";
            "Running" [shape=point];
            "Running" -> "Fast";
            "Fast";
            "Slow";
            "Fast" -> "Slow" [label="Slower [?]"];
        }
        "Paused";
        "Running" -> "Paused" [label="Pause", ltail="cluster_Running"];
        "Paused" -> "Running" [label="Resume", lhead="cluster_Running"];
        "Paused" -> "Paused" [label="Reset"];
    }
    "Error";
    "Idle" -> "Active" [label="Start [ready]", lhead="cluster_Active"];
    "Active" -> "Idle" [label="Stop", ltail="cluster_Active"];
    "Active" -> "Active" [label="Tick (internal)"];
    "Idle" -> "Active" [label="Resume / H", lhead="cluster_Active"];
    "Slow" -> "Error" [label="Fail [x: y; #1]"];
    "Error" -> "Idle" [label="Reset"];
}
)dot";
  EXPECT_EQ(machine_.toGraphviz(), expected);
}

TEST_F(HsmDiagram, OutputIsStable) {
  EXPECT_EQ(machine_.toMermaid(), machine_.toMermaid());
  EXPECT_EQ(machine_.toGraphviz(), machine_.toGraphviz());
}

TEST(HsmNestedInitial, MachineStartsAtANestedInitialState) {
  Ctx ctx;
  hal::ManualClock clock;
  Machine<Ctx> machine(kStates, kTransitions, kEventNames, kSlow, ctx, clock);
  const std::string mermaid = machine.toMermaid();
  EXPECT_EQ(mermaid.substr(0, mermaid.find('\n', 20)), "stateDiagram-v2\n    [*] --> Slow");
  machine.start();
  EXPECT_EQ(machine.activePath(), "Active > Running > Slow");
}

}  // namespace
}  // namespace autochroma::hsm
