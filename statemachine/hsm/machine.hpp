// A hierarchical state machine engine with QP semantics (see docs/architecture.md,
// "The HSM engine is our own"):
//   - states with a parent, entry and exit actions and an initial child;
//   - a transition table of {source, event, guard, action, target}; an event the
//     active state does not handle bubbles up to its ancestors;
//   - transitions exit up to the least common ancestor of source and target,
//     run the action, enter down to the target, then follow initial (or
//     shallow-history) children to a leaf; a self-transition exits and
//     re-enters the source; a transition without target is internal;
//   - run-to-completion over a bounded event queue with an explicit overflow
//     policy, deferred events, time in state from hal::Clock, timers;
//   - an Observer hook, and export of the machine as Mermaid and Graphviz.
// The definition is static data (spans of StateDef and TransitionDef), so the
// diagram is generated from the very tables the machine runs. Construction may
// allocate; start(), post(), dispatch(), run() and tick() never do: paths,
// queue, deferred list and timers are fixed arrays. The template definitions
// are in hsm/machine_impl.hpp, included at the end.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "hsm/event.hpp"
#include "hsm/event_ring.hpp"
#include "hsm/topology.hpp"
#include "hsm/types.hpp"  // StateId, kNoState, kMaxDepth, kMaxTimers, History

namespace autochroma::hsm {

template <typename Ctx>
struct StateDef {
  const char* name = "";
  StateId parent = kNoState;         // kNoState: a top-level state
  StateId initial = kNoState;        // initial child of a composite state; kNoState for a leaf
  History history = History::kNone;  // shallow: re-entry through history resumes the last child
  void (*entry)(Ctx&) = nullptr;
  void (*exit)(Ctx&) = nullptr;
  // Bit e set: while this state or a descendant is active, events with id e
  // are deferred (kept aside) and recalled after the next state change.
  uint64_t deferred = 0;
};

template <typename Ctx>
struct TransitionDef {
  StateId source = kNoState;
  EventId event = 0;
  StateId target = kNoState;  // kNoState: internal (action only, no exit or entry)
  bool (*guard)(const Ctx&, const Event&) = nullptr;  // nullptr: always taken
  const char* guard_name = nullptr;                   // how diagrams print the guard
  void (*action)(Ctx&, const Event&) = nullptr;
  bool to_history = false;  // enter `target` through its shallow history
};

// Receives every step of the machine: tests assert on the sequence, telemetry
// streams it, the trace prints it.
class Observer {
 public:
  virtual ~Observer() = default;
  virtual void onEntry(StateId /*state*/) {}
  virtual void onExit(StateId /*state*/) {}
  // After the transition completes; `to` is the new active leaf.
  virtual void onTransition(StateId /*from*/, StateId /*to*/, EventId /*event*/) {}
  virtual void onUnhandled(StateId /*active*/, EventId /*event*/) {}
  // Overflow of the queue or of the deferred list; `event` is the one lost.
  virtual void onDropped(EventId /*event*/) {}
};

enum class OverflowPolicy : uint8_t {
  kDropNewest,  // post() refuses the new event and returns false
  kDropOldest,  // the oldest queued event is discarded to make room
};

// Semantics the tables above leave open, decided here:
//   - Least common ancestor (LCA): a state counts as its own ancestor, so a
//     transition to an ancestor of the source exits up to (not including) the
//     target and then takes the target's initial path, and a transition from a
//     state to one of its descendants does not exit the source: QP's local
//     transitions. A self-transition is the exception: its LCA is the source's
//     parent, so the source is exited and re-entered.
//   - The search for a transition starts at the active leaf and walks up;
//     within one state the table order decides, and the first transition on
//     the event whose guard passes is taken.
//   - Deferral comes first: an event deferred by the active configuration is
//     kept aside even if some state would handle it.
//   - Order of a step: exit actions bottom-up (while a state's exit action runs
//     it is still active, so timeInStateUs() still reports its time), then the
//     transition action (active() is then the LCA), then entry actions
//     top-down, then onTransition, then the recall of deferred events.
//   - Observer calls follow the actions they report (onExit after the exit
//     action, onEntry after the entry action).
//   - Entry times of all the states one step enters are a single clock reading.
//   - The queue and the deferred list hold kQueueCapacity events each and
//     overflow by the same policy; under kDropOldest, post() drops the oldest
//     queued event and returns true. Recall moves deferred events to the front
//     of the queue while there is room; the rest wait for the next change.
//   - Timers are not tied to states: an exit action that wants its timer gone
//     cancels it. tick() posts due timers in due-time order (ties by slot).
//   - Tables are copied at construction; names (state, event, guard) must be
//     string literals or otherwise outlive the machine.
//   - One thread: post() from an interrupt or another thread needs a lock
//     around every call, as nothing here is atomic.
//   - Actions and guards must not throw: an exception leaves the machine in
//     the middle of a step, and it must not be used afterwards.
template <typename Ctx, size_t kQueueCapacity = 16>
class Machine {
 public:
  // Throws std::invalid_argument naming the state or transition at fault
  // (see Topology::validate for the rules).
  Machine(std::span<const StateDef<Ctx>> states, std::span<const TransitionDef<Ctx>> transitions,
          std::span<const char* const> event_names, StateId initial, Ctx& context,
          const hal::Clock& clock, OverflowPolicy policy = OverflowPolicy::kDropNewest);

  // Enters `initial` (from its top-level ancestor down, and then its initial
  // children), then processes queued events.
  // Events posted or dispatched before start() wait in the queue. Throws
  // std::logic_error if called twice.
  void start();
  // Queues an event; false if the queue was full and the event was dropped.
  bool post(const Event& event);
  // Queues and runs to completion. Called from inside an action it only
  // queues: the event runs after the current one completes.
  void dispatch(const Event& event);
  // Processes queued events until the queue is empty.
  void run();
  // Fires due timers (each posts its event) and runs.
  void tick();

  // Arms timer `slot` to post `event` after `delay_us`; re-arming replaces it.
  // Throws std::out_of_range for a slot outside [0, kMaxTimers).
  void startTimer(int slot, int64_t delay_us, const Event& event);
  void cancelTimer(int slot);

  StateId active() const;          // the active leaf
  bool isIn(StateId state) const;  // active leaf or one of its ancestors
  // Microseconds since `state` was last entered (0 if it is not active).
  int64_t timeInStateUs(StateId state) const;
  // "Learning > LearningColor > FitTest": the active path from the top.
  std::string activePath() const;

  const StateDef<Ctx>& state(StateId id) const;  // throws std::out_of_range
  const char* eventName(EventId id) const;       // "?" for an event without a name
  size_t stateCount() const;
  uint32_t droppedEvents() const;
  size_t queued() const;
  size_t deferredEvents() const;  // events kept aside, waiting for a state change
  void setObserver(Observer* observer);

  // The machine as a Mermaid stateDiagram-v2 and as a Graphviz digraph, with
  // composite states nested, initial arrows, and edges labelled
  // "Event [guard]" ("/ H" for history entries, internal transitions drawn as
  // self-loops labelled "(internal)"). Deterministic: table order. See
  // hsm/diagram.hpp.
  std::string toMermaid() const;
  std::string toGraphviz() const;

 private:
  using Ring = EventRing<kQueueCapacity>;

  struct Timer {
    bool armed = false;
    int64_t due_us = 0;
    Event event;
  };

  // Clears the run-to-completion flag however a step ends.
  class BusyScope {
   public:
    explicit BusyScope(bool& busy) : busy_(busy) { busy_ = true; }
    ~BusyScope() { busy_ = false; }
    BusyScope(const BusyScope&) = delete;
    BusyScope& operator=(const BusyScope&) = delete;

   private:
    bool& busy_;
  };

  static std::vector<StateShape> shapesOf(std::span<const StateDef<Ctx>> states);
  static std::vector<EdgeShape> edgesOf(std::span<const TransitionDef<Ctx>> transitions);

  void drainQueue();
  void process(const Event& event);
  void take(uint32_t index, const TransitionDef<Ctx>& transition, const Event& event);
  void enter(StateId state, int64_t now_us);
  void exitLeaf();
  void descend(StateId state, bool through_history, int64_t now_us);
  void recallDeferred();
  bool enqueue(Ring& ring, const Event& event);

  std::vector<StateDef<Ctx>> states_;
  std::vector<TransitionDef<Ctx>> transitions_;
  Topology topology_;
  Ctx& context_;
  const hal::Clock& clock_;
  OverflowPolicy policy_;
  Observer* observer_ = nullptr;

  // The active configuration: path_[0] is the top-level state, path_[depth_]
  // the leaf. depth_ is -1 before start() (and, during a transition action
  // whose LCA is the top, in between).
  std::array<StateId, kMaxDepth> path_{};
  int depth_ = -1;
  bool started_ = false;
  bool busy_ = false;
  uint32_t dropped_ = 0;
  std::vector<int64_t> entered_us_;  // per state, when it was last entered
  std::vector<StateId> history_;     // per shallow-history state: its child at its last exit
  Ring queue_;
  Ring deferred_;
  std::array<Timer, kMaxTimers> timers_{};
};

}  // namespace autochroma::hsm

#include "hsm/machine_impl.hpp"  // IWYU pragma: export
