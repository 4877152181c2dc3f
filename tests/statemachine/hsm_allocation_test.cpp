// Replaces the global allocation functions with counting ones, to prove that
// start(), post(), dispatch(), run() and tick() never allocate, with an
// observer attached and on every path: transitions across levels, history,
// internal, unhandled, deferral and recall, overflow under both policies, and
// timers. A binary of its own so the replacement cannot disturb other suites.
#include <gtest/gtest.h>

#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>

#include "hal/clock.hpp"
#include "hsm/machine.hpp"
#include "support/counting_new.hpp"

namespace autochroma::hsm {
namespace {

int64_t allocations() {
  return autochroma::testing::allocationCount();
}

// Counts what it sees without allocating, so that the observer path is
// measured too.
class CountingObserver : public Observer {
 public:
  void onEntry(StateId) override { ++entries; }
  void onExit(StateId) override { ++exits; }
  void onTransition(StateId, StateId, EventId) override { ++transitions; }
  void onUnhandled(StateId, EventId) override { ++unhandled; }
  void onDropped(EventId) override { ++dropped; }

  int entries = 0;
  int exits = 0;
  int transitions = 0;
  int unhandled = 0;
  int dropped = 0;
};

struct Ctx;
using TestMachine = Machine<Ctx, 4>;

struct Ctx {
  TestMachine* machine = nullptr;
  int64_t payload_sum = 0;
  int actions = 0;
};

// A (initial A1) > A1 (initial A1a) > A1a; A2      B (history, initial B1) > B1, B2
// B defers Job; A's entry arms a timer; B1's entry posts an event.
enum : StateId { kA, kA1, kA1a, kA2, kB, kB1, kB2, kStateCount };
enum : EventId { kGo, kBack, kNext, kPoke, kJob, kNothing, kTimeout, kEcho, kEventCount };

const std::array<const char*, kEventCount> kEventNames = {"Go",  "Back",    "Next",    "Poke",
                                                          "Job", "Nothing", "Timeout", "Echo"};

void armTimer(Ctx& c) {
  c.machine->startTimer(1, 100, Event::of(kTimeout));
}
void postEcho(Ctx& c) {
  c.machine->dispatch(Event::of(kEcho));
}
void sumPayload(Ctx& c, const Event& e) {
  c.payload_sum += e.as<int64_t>();
  ++c.actions;
}
bool even(const Ctx& c, const Event&) {
  return c.actions % 2 == 0;
}

const std::array<StateDef<Ctx>, kStateCount> kStates = {{
    {.name = "A", .initial = kA1, .entry = armTimer},
    {.name = "A1", .parent = kA, .initial = kA1a},
    {.name = "A1a", .parent = kA1},
    {.name = "A2", .parent = kA},
    {.name = "B", .initial = kB1, .history = History::kShallow, .deferred = uint64_t{1} << kJob},
    {.name = "B1", .parent = kB, .entry = postEcho},
    {.name = "B2", .parent = kB},
}};

const std::array<TransitionDef<Ctx>, 8> kTransitions = {{
    {.source = kA1a, .event = kGo, .target = kB, .to_history = true},
    {.source = kB, .event = kBack, .target = kA1a},
    {.source = kB1, .event = kNext, .target = kB2},
    {.source = kA, .event = kPoke, .target = kNoState, .guard = even, .action = sumPayload},
    {.source = kA, .event = kPoke, .target = kA2, .action = sumPayload},
    {.source = kA, .event = kJob, .target = kNoState, .action = sumPayload},
    {.source = kA2, .event = kTimeout, .target = kA1a},
    {.source = kB, .event = kEcho, .target = kNoState},
}};

TEST(HsmAllocation, CounterSeesAllocations) {
  // Without this, a replacement the linker ignored would pass everything.
  const int64_t before = allocations();
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  EXPECT_EQ(allocations() - before, 1);
}

TEST(HsmAllocation, ConstructionMayAllocate) {
  Ctx ctx;
  hal::ManualClock clock;
  const int64_t before = allocations();
  const TestMachine machine(kStates, kTransitions, kEventNames, kA, ctx, clock);
  EXPECT_GT(allocations(), before);
}

void exercise(TestMachine& m, hal::ManualClock& clock, int round) {
  m.dispatch(Event::of(kGo));  // A1a -> B (history: B1 or B2), B1's entry posts Echo
  m.dispatch(Event::of(kNext));
  m.dispatch(Event::of(kJob, int64_t{round}));  // deferred by B
  m.dispatch(Event::of(kJob, int64_t{round + 1}));
  m.dispatch(Event::of(kNothing));           // unhandled
  m.dispatch(Event::of(kBack));              // B -> A1a: recalls the jobs, A's entry arms the timer
  m.dispatch(Event::of(kPoke, int64_t{1}));  // internal or to A2, by the guard
  for (int i = 0; i < 6; ++i)
    m.post(Event::of(kNothing));  // overflows the queue of 4
  m.run();
  clock.advanceUs(150);
  m.tick();  // Timeout: from A2 back to A1a, or unhandled in A1a
}

void checkNoAllocation(OverflowPolicy policy) {
  Ctx ctx;
  hal::ManualClock clock;
  TestMachine machine(kStates, kTransitions, kEventNames, kA, ctx, clock, policy);
  ctx.machine = &machine;
  CountingObserver observer;
  machine.setObserver(&observer);

  const int64_t before = allocations();
  machine.start();
  for (int round = 0; round < 50; ++round)
    exercise(machine, clock, round);
  const int64_t made = allocations() - before;
  EXPECT_EQ(made, 0);

  // Every path really ran.
  EXPECT_GT(observer.transitions, 140);
  EXPECT_GT(observer.unhandled, 200);
  EXPECT_EQ(observer.dropped, 100);
  EXPECT_EQ(machine.droppedEvents(), 100U);
  EXPECT_EQ(ctx.payload_sum, 50 * 49 + 50 + 50);  // both jobs of each round, and Poke's 1
  EXPECT_EQ(machine.active(), kA1a);
}

TEST(HsmAllocation, NoAllocationWhenDroppingNewest) {
  checkNoAllocation(OverflowPolicy::kDropNewest);
}

TEST(HsmAllocation, NoAllocationWhenDroppingOldest) {
  checkNoAllocation(OverflowPolicy::kDropOldest);
}

}  // namespace
}  // namespace autochroma::hsm
