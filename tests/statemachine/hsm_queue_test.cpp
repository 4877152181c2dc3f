// Run-to-completion, the bounded queue's overflow policies, and deferred
// events.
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

template <size_t kCapacity>
struct QueueCtx;

// Idle -- Start --> Busy (Busy1)     Busy defers Job; Busy -- Done --> Idle
// Idle -- Job [n == 1] --> Busy      Idle -- Job --> (internal: note the job)
// Idle -- Ping --> Pinged            Pinged's entry dispatches Echo and Echo2
// Pinged -- Echo --> (internal)      Pinged -- Echo2 --> Idle, whose action dispatches Echo3
enum : StateId { kIdle, kBusy, kBusy1, kPinged, kStateCount };
enum : EventId { kStart, kDone, kJob, kPing, kEcho, kEcho2, kEcho3, kEventCount };

const std::array<const char*, kEventCount> kEventNames = {"Start", "Done",  "Job",  "Ping",
                                                          "Echo",  "Echo2", "Echo3"};

template <size_t kCapacity>
struct QueueCtx {
  Machine<QueueCtx, kCapacity>* machine = nullptr;
  RecordingObserver* trace = nullptr;
};

template <size_t kCapacity>
struct Tables {
  using Ctx = QueueCtx<kCapacity>;

  static int32_t job(const Event& e) { return e.as<int32_t>(); }
  static void noteJob(Ctx& c, const Event& e) { c.trace->note("job " + std::to_string(job(e))); }
  static void noteEcho(Ctx& c, const Event&) { c.trace->note("action Echo"); }
  static bool isFirstJob(const Ctx&, const Event& e) { return job(e) == 1; }
  static void echoFromEntry(Ctx& c) {
    c.trace->note("entry Pinged posts Echo, Echo2");
    c.machine->dispatch(Event::of(kEcho));
    c.machine->dispatch(Event::of(kEcho2));
    c.trace->note("entry Pinged returns");
  }
  static void echoFromAction(Ctx& c, const Event&) {
    c.trace->note("action Echo2 posts Echo3");
    c.machine->post(Event::of(kEcho3));
  }

  static constexpr std::array<StateDef<Ctx>, kStateCount> kStates = {{
      {.name = "Idle"},
      {.name = "Busy", .initial = kBusy1, .deferred = uint64_t{1} << kJob},
      {.name = "Busy1", .parent = kBusy},
      {.name = "Pinged", .entry = echoFromEntry},
  }};

  static constexpr std::array<TransitionDef<Ctx>, 7> kTransitions = {{
      {.source = kIdle, .event = kStart, .target = kBusy},
      {.source = kBusy, .event = kDone, .target = kIdle},
      {.source = kIdle,
       .event = kJob,
       .target = kBusy,
       .guard = isFirstJob,
       .guard_name = "first",
       .action = noteJob},
      {.source = kIdle, .event = kJob, .target = kNoState, .action = noteJob},
      {.source = kIdle, .event = kPing, .target = kPinged},
      {.source = kPinged, .event = kEcho, .target = kNoState, .action = noteEcho},
      {.source = kPinged, .event = kEcho2, .target = kIdle, .action = echoFromAction},
  }};
};

template <size_t kCapacity = 16>
class Harness {
 public:
  explicit Harness(StateId initial, OverflowPolicy policy = OverflowPolicy::kDropNewest)
      : machine_(Tables<kCapacity>::kStates, Tables<kCapacity>::kTransitions, kEventNames, initial,
                 ctx_, clock_, policy),
        trace_(machine_) {
    ctx_.machine = &machine_;
    ctx_.trace = &trace_;
    machine_.setObserver(&trace_);
  }

  Machine<QueueCtx<kCapacity>, kCapacity>& machine() { return machine_; }
  RecordingObserver& trace() { return trace_; }

 private:
  hal::ManualClock clock_;
  QueueCtx<kCapacity> ctx_;
  Machine<QueueCtx<kCapacity>, kCapacity> machine_;
  RecordingObserver trace_;
};

Event job(int32_t n) {
  return Event::of(kJob, n);
}

TEST(HsmRunToCompletion, EventsPostedFromEntryRunAfterTheStepCompletes) {
  Harness<> h(kIdle);
  h.machine().start();
  h.trace().take();
  h.machine().dispatch(Event::of(kPing));
  EXPECT_EQ(
      h.trace().take(),
      (Lines{"exit Idle", "entry Pinged posts Echo, Echo2", "entry Pinged returns", "enter Pinged",
             "Idle -> Pinged on Ping", "action Echo", "exit Pinged", "action Echo2 posts Echo3",
             "enter Idle", "Pinged -> Idle on Echo2", "unhandled Echo3 in Idle"}));
  EXPECT_EQ(h.machine().queued(), 0U);
}

TEST(HsmRunToCompletion, EventsPostedBeforeStartWaitForIt) {
  Harness<> h(kIdle);
  EXPECT_TRUE(h.machine().post(job(5)));
  h.machine().dispatch(job(6));  // not started: queued only
  EXPECT_EQ(h.machine().queued(), 2U);
  EXPECT_TRUE(h.trace().lines().empty());
  h.machine().start();
  EXPECT_EQ(h.trace().take(), (Lines{"enter Idle", "job 5", "job 6"}));
}

TEST(HsmRunToCompletion, PostDoesNotRunUntilRun) {
  Harness<> h(kIdle);
  h.machine().start();
  h.trace().take();
  h.machine().post(job(7));
  EXPECT_TRUE(h.trace().lines().empty());
  h.machine().run();
  EXPECT_EQ(h.trace().take(), (Lines{"job 7"}));
}

TEST(HsmQueue, DropNewestRefusesWhenFull) {
  Harness<4> h(kIdle, OverflowPolicy::kDropNewest);
  for (int32_t n = 1; n <= 4; ++n)
    EXPECT_TRUE(h.machine().post(job(n + 10)));
  EXPECT_FALSE(h.machine().post(job(15)));
  EXPECT_FALSE(h.machine().post(job(16)));
  EXPECT_EQ(h.machine().droppedEvents(), 2U);
  EXPECT_EQ(h.machine().queued(), 4U);
  EXPECT_EQ(h.trace().take(), (Lines{"dropped Job", "dropped Job"}));
  h.machine().start();
  EXPECT_EQ(h.trace().take(), (Lines{"enter Idle", "job 11", "job 12", "job 13", "job 14"}));
}

TEST(HsmQueue, DropOldestMakesRoom) {
  Harness<4> h(kIdle, OverflowPolicy::kDropOldest);
  for (int32_t n = 1; n <= 6; ++n)
    EXPECT_TRUE(h.machine().post(job(n + 10)));
  EXPECT_EQ(h.machine().droppedEvents(), 2U);
  EXPECT_EQ(h.machine().queued(), 4U);
  EXPECT_EQ(h.trace().take(), (Lines{"dropped Job", "dropped Job"}));
  h.machine().start();
  EXPECT_EQ(h.trace().take(), (Lines{"enter Idle", "job 13", "job 14", "job 15", "job 16"}));
}

TEST(HsmQueue, DropOldestReportsTheEventItDropped) {
  Harness<2> h(kIdle, OverflowPolicy::kDropOldest);
  h.machine().post(Event::of(kPing));
  h.machine().post(job(1));
  h.machine().post(job(2));
  EXPECT_EQ(h.trace().take(), (Lines{"dropped Ping"}));
}

TEST(HsmQueue, QueueIsReusedAfterWrapping) {
  Harness<3> h(kIdle);
  h.machine().start();
  h.trace().take();
  for (int32_t round = 0; round < 5; ++round) {
    for (int32_t n = 0; n < 3; ++n)
      ASSERT_TRUE(h.machine().post(job(10 * round + n + 2)));
    h.machine().run();
  }
  const Lines lines = h.trace().take();
  ASSERT_EQ(lines.size(), 15U);
  EXPECT_EQ(lines.front(), "job 2");
  EXPECT_EQ(lines.back(), "job 44");
  EXPECT_EQ(h.machine().droppedEvents(), 0U);
}

TEST(HsmDeferred, DeferredEventsAreRecalledInOrderAfterAStateChange) {
  Harness<> h(kBusy);
  h.machine().start();
  EXPECT_EQ(h.machine().activePath(), "Busy > Busy1");
  h.trace().take();
  // Deferred by Busy, an ancestor of the active leaf.
  h.machine().dispatch(job(2));
  h.machine().dispatch(job(3));
  h.machine().dispatch(job(4));
  EXPECT_EQ(h.machine().deferredEvents(), 3U);
  EXPECT_TRUE(h.trace().take().empty());  // neither handled nor reported unhandled
  h.machine().dispatch(Event::of(kDone));
  EXPECT_EQ(h.trace().take(), (Lines{"exit Busy1", "exit Busy", "enter Idle",
                                     "Busy1 -> Idle on Done", "job 2", "job 3", "job 4"}));
  EXPECT_EQ(h.machine().deferredEvents(), 0U);
}

TEST(HsmDeferred, RecalledEventsGoAheadOfQueuedOnesAndAreDeferredAgain) {
  Harness<> h(kBusy);
  h.machine().start();
  h.machine().dispatch(job(2));
  h.machine().dispatch(job(1));  // will take Idle back to Busy
  h.machine().dispatch(job(3));
  h.trace().take();
  // Done, then Job 9 queued behind it: the recalled jobs run before Job 9.
  h.machine().post(Event::of(kDone));
  h.machine().post(job(9));
  h.machine().run();
  EXPECT_EQ(h.trace().take(),
            (Lines{"exit Busy1", "exit Busy", "enter Idle", "Busy1 -> Idle on Done", "job 2",
                   "exit Idle", "job 1", "enter Busy", "enter Busy1", "Idle -> Busy1 on Job"}));
  // Job 3 and Job 9 arrived in Busy again: deferred once more, in order.
  EXPECT_EQ(h.machine().deferredEvents(), 2U);
  h.machine().dispatch(Event::of(kDone));
  EXPECT_EQ(h.trace().take(), (Lines{"exit Busy1", "exit Busy", "enter Idle",
                                     "Busy1 -> Idle on Done", "job 3", "job 9"}));
}

TEST(HsmDeferred, DeferredListOverflowFollowsThePolicy) {
  Harness<2> h(kBusy, OverflowPolicy::kDropNewest);
  h.machine().start();
  h.trace().take();
  for (int32_t n = 2; n <= 4; ++n)
    h.machine().dispatch(job(n));
  EXPECT_EQ(h.machine().deferredEvents(), 2U);
  EXPECT_EQ(h.machine().droppedEvents(), 1U);
  h.machine().dispatch(Event::of(kDone));
  EXPECT_EQ(h.trace().take(), (Lines{"dropped Job", "exit Busy1", "exit Busy", "enter Idle",
                                     "Busy1 -> Idle on Done", "job 2", "job 3"}));
}

TEST(HsmDeferred, RecallWaitsForRoomInTheQueue) {
  // Capacity 2: two jobs deferred, then Done and one more event fill the
  // queue, so on the change only one slot is free; the second job waits in
  // the deferred list for the next change.
  Harness<2> h(kBusy);
  h.machine().start();
  h.machine().dispatch(job(2));
  h.machine().dispatch(job(3));
  h.trace().take();
  h.machine().post(Event::of(kDone));
  h.machine().post(Event::of(kStart));
  h.machine().run();
  // Done -> Idle; after it the queue holds Start, leaving room for Job 2 only,
  // which runs first; Start then re-enters Busy, which recalls Job 3 and
  // defers it again.
  EXPECT_EQ(h.trace().take(),
            (Lines{"exit Busy1", "exit Busy", "enter Idle", "Busy1 -> Idle on Done", "job 2",
                   "exit Idle", "enter Busy", "enter Busy1", "Idle -> Busy1 on Start"}));
  EXPECT_EQ(h.machine().deferredEvents(), 1U);
  EXPECT_EQ(h.machine().droppedEvents(), 0U);
  h.machine().dispatch(Event::of(kDone));
  EXPECT_EQ(h.trace().take(),
            (Lines{"exit Busy1", "exit Busy", "enter Idle", "Busy1 -> Idle on Done", "job 3"}));
}

}  // namespace
}  // namespace autochroma::hsm
