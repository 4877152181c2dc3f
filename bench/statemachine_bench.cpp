// HSM engine benchmarks: the cost of one dispatch that transitions across the
// hierarchy (the target: at most 100 ns), of an internal transition found by
// bubbling, and of an unhandled event, beside a straightforward engine that
// searches the whole table and works out the LCA on every event.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

#include "bench_support.hpp"
#include "hal/clock.hpp"
#include "hsm/machine.hpp"

namespace autochroma::bench {
namespace {

using hsm::Event;
using hsm::EventId;
using hsm::kNoState;
using hsm::StateDef;
using hsm::StateId;
using hsm::TransitionDef;

struct Ctx {
  int64_t entries = 0;
  int64_t exits = 0;
  int64_t actions = 0;
};

// Two top-level branches, each three levels deep below its top state, with
// siblings at every level so that searches are not trivially short:
// A > A1 > A1a > {A1a1, A1a2}, A1b; A2     B > B1 > B1b > {B1b1, B1b2}, B1a; B2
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
  kB1b2,
  kB2,
  kStateCount
};
enum : EventId { kGo, kPoke, kNothing, kOther1, kOther2, kEventCount };

const std::array<const char*, kEventCount> kEventNames = {"Go", "Poke", "Nothing", "Other1",
                                                          "Other2"};

void onEntry(Ctx& c) {
  ++c.entries;
}
void onExit(Ctx& c) {
  ++c.exits;
}
void onAction(Ctx& c, const Event&) {
  ++c.actions;
}
bool never(const Ctx&, const Event&) {
  return false;
}

constexpr StateDef<Ctx> state(const char* name, StateId parent, StateId initial) {
  return {.name = name, .parent = parent, .initial = initial, .entry = onEntry, .exit = onExit};
}

const std::array<StateDef<Ctx>, kStateCount> kStates = {{
    state("A", kNoState, kA1),
    state("A1", kA, kA1a),
    state("A1a", kA1, kA1a1),
    state("A1a1", kA1a, kNoState),
    state("A1a2", kA1a, kNoState),
    state("A1b", kA1, kNoState),
    state("A2", kA, kNoState),
    state("B", kNoState, kB1),
    state("B1", kB, kB1a),
    state("B1a", kB1, kNoState),
    state("B1b", kB1, kB1b1),
    state("B1b1", kB1b, kNoState),
    state("B1b2", kB1b, kNoState),
    state("B2", kB, kNoState),
}};

// The leaves also handle other events, and a guard that fails comes first, so
// that finding Go takes a short search rather than one comparison.
const std::array<TransitionDef<Ctx>, 12> kTransitions = {{
    {.source = kA1a1, .event = kOther1, .target = kA1a2},
    {.source = kA1a1, .event = kGo, .target = kB1b1, .guard = never, .guard_name = "never"},
    {.source = kA1a1, .event = kGo, .target = kB1b1, .action = onAction},
    {.source = kA1a1, .event = kOther2, .target = kA1b},
    {.source = kB1b1, .event = kOther1, .target = kB1b2},
    {.source = kB1b1, .event = kGo, .target = kA1a1, .guard = never, .guard_name = "never"},
    {.source = kB1b1, .event = kGo, .target = kA1a1, .action = onAction},
    {.source = kB1b1, .event = kOther2, .target = kB1a},
    {.source = kA1a, .event = kOther1, .target = kA2},
    {.source = kA1, .event = kOther2, .target = kA2},
    {.source = kA, .event = kPoke, .target = kNoState, .action = onAction},
    {.source = kB, .event = kPoke, .target = kNoState, .action = onAction},
}};

using BenchMachine = hsm::Machine<Ctx>;

// A1a1 <-> B1b1 on every iteration: 4 exits (A1a1, A1a, A1, A), the action,
// and 4 entries, each with its entry or exit function and an entry time.
void BM_TransitionAcross3Levels(benchmark::State& state) {
  Ctx ctx;
  hal::ManualClock clock;
  BenchMachine machine(kStates, kTransitions, kEventNames, kA, ctx, clock);
  machine.start();
  const Event go = Event::of(kGo);
  for (auto _ : state) {
    machine.dispatch(go);
    benchmark::DoNotOptimize(machine.active());
  }
  if (ctx.entries != ctx.exits + 4 || ctx.actions != static_cast<int64_t>(state.iterations())) {
    state.SkipWithError("the machine did not transition on every iteration");
  }
}
BENCHMARK(BM_TransitionAcross3Levels);

// Poke bubbles from the leaf A1a1 up to A, whose internal transition handles it.
void BM_InternalTransition(benchmark::State& state) {
  Ctx ctx;
  hal::ManualClock clock;
  BenchMachine machine(kStates, kTransitions, kEventNames, kA, ctx, clock);
  machine.start();
  const Event poke = Event::of(kPoke);
  for (auto _ : state) {
    machine.dispatch(poke);
    benchmark::DoNotOptimize(ctx.actions);
  }
  if (machine.active() != kA1a1) state.SkipWithError("the internal transition changed state");
}
BENCHMARK(BM_InternalTransition);

// Nothing is searched for at all four levels, then reported (no observer).
void BM_UnhandledEvent(benchmark::State& state) {
  Ctx ctx;
  hal::ManualClock clock;
  BenchMachine machine(kStates, kTransitions, kEventNames, kA, ctx, clock);
  machine.start();
  const Event nothing = Event::of(kNothing);
  for (auto _ : state) {
    machine.dispatch(nothing);
    benchmark::DoNotOptimize(machine.active());
  }
}
BENCHMARK(BM_UnhandledEvent);

// Eight events through the queue (post, then run to completion).
void BM_PostAndRun8(benchmark::State& state) {
  Ctx ctx;
  hal::ManualClock clock;
  BenchMachine machine(kStates, kTransitions, kEventNames, kA, ctx, clock);
  machine.start();
  const Event go = Event::of(kGo);
  const Event poke = Event::of(kPoke);
  for (auto _ : state) {
    for (int i = 0; i < 4; ++i) {
      machine.post(go);
      machine.post(poke);
    }
    machine.run();
    benchmark::DoNotOptimize(machine.active());
  }
  state.SetItemsProcessed(state.iterations() * 8);
}
BENCHMARK(BM_PostAndRun8);

// The straightforward engine: on each event, scan the whole table for each
// state from the leaf up, then build both ancestor paths in vectors to find
// the LCA, exit and enter, and read the clock for each state entered.
class NaiveMachine {
 public:
  NaiveMachine(Ctx& ctx, const hal::Clock& clock) : ctx_(ctx), clock_(clock) {
    entered_us_.resize(kStates.size());
    std::vector<StateId> path = ancestors(kA);
    std::reverse(path.begin(), path.end());
    for (StateId s : path)
      enter(s);
    drill(kA);
  }

  void dispatch(const Event& e) {
    for (StateId s = leaf_; s != kNoState; s = kStates[s].parent) {
      for (const TransitionDef<Ctx>& t : kTransitions) {
        if (t.source != s || t.event != e.id) continue;
        if (t.guard != nullptr && !t.guard(ctx_, e)) continue;
        take(t, e);
        return;
      }
    }
  }

  StateId active() const { return leaf_; }

 private:
  static std::vector<StateId> ancestors(StateId s) {  // s first, then up
    std::vector<StateId> path;
    for (; s != kNoState; s = kStates[s].parent)
      path.push_back(s);
    return path;
  }

  void take(const TransitionDef<Ctx>& t, const Event& e) {
    if (t.target == kNoState) {
      if (t.action != nullptr) t.action(ctx_, e);
      return;
    }
    const std::vector<StateId> up = ancestors(t.source);
    std::vector<StateId> down = ancestors(t.target);
    StateId lca = kNoState;
    if (t.source == t.target) {
      lca = kStates[t.source].parent;
    } else {
      for (StateId s : up) {
        if (std::find(down.begin(), down.end(), s) != down.end()) {
          lca = s;
          break;
        }
      }
    }
    while (leaf_ != lca) {
      kStates[leaf_].exit(ctx_);
      leaf_ = kStates[leaf_].parent;
    }
    if (t.action != nullptr) t.action(ctx_, e);
    down.erase(std::find(down.begin(), down.end(), lca), down.end());
    std::reverse(down.begin(), down.end());
    for (StateId s : down)
      enter(s);
    drill(t.target);
  }

  void enter(StateId s) {
    entered_us_[s] = clock_.nowUs();
    kStates[s].entry(ctx_);
    leaf_ = s;
  }

  void drill(StateId s) {
    for (StateId c = kStates[s].initial; c != kNoState; c = kStates[c].initial)
      enter(c);
  }

  Ctx& ctx_;
  const hal::Clock& clock_;
  StateId leaf_ = kNoState;
  std::vector<int64_t> entered_us_;
};

void BM_TransitionAcross3Levels_Baseline(benchmark::State& state) {
  Ctx ctx;
  hal::ManualClock clock;
  NaiveMachine machine(ctx, clock);
  const Event go = Event::of(kGo);
  for (auto _ : state) {
    machine.dispatch(go);
    benchmark::DoNotOptimize(machine.active());
  }
  if (ctx.actions != static_cast<int64_t>(state.iterations())) {
    state.SkipWithError("the baseline did not transition on every iteration");
  }
}
BENCHMARK(BM_TransitionAcross3Levels_Baseline);

}  // namespace
}  // namespace autochroma::bench

int main(int argc, char** argv) {
  using autochroma::bench::Comparison;
  const Comparison comparisons[] = {
      {"BM_TransitionAcross3Levels", "BM_TransitionAcross3Levels_Baseline", 100},
      {"BM_InternalTransition", "", 0},
      {"BM_UnhandledEvent", "", 0},
      {"BM_PostAndRun8", "", 0, 8, "event"},
  };
  return autochroma::bench::runWithSummary(argc, argv, comparisons);
}
