// Definitions of Machine's members; included at the end of hsm/machine.hpp,
// not meant to be included on its own.
#pragma once

#include <algorithm>
#include <stdexcept>
#include <string>

#include "hsm/diagram.hpp"
#include "hsm/machine.hpp"

namespace autochroma::hsm {

template <typename Ctx, size_t kQueueCapacity>
Machine<Ctx, kQueueCapacity>::Machine(std::span<const StateDef<Ctx>> states,
                                      std::span<const TransitionDef<Ctx>> transitions,
                                      std::span<const char* const> event_names, StateId initial,
                                      Ctx& context, const hal::Clock& clock, OverflowPolicy policy)
    : states_(states.begin(), states.end()),
      transitions_(transitions.begin(), transitions.end()),
      topology_(shapesOf(states), edgesOf(transitions), event_names, initial),
      context_(context),
      clock_(clock),
      policy_(policy),
      entered_us_(states.size(), 0),
      history_(states.size(), kNoState) {}

template <typename Ctx, size_t kQueueCapacity>
std::vector<StateShape> Machine<Ctx, kQueueCapacity>::shapesOf(
    std::span<const StateDef<Ctx>> states) {
  std::vector<StateShape> shapes;
  shapes.reserve(states.size());
  for (const StateDef<Ctx>& s : states) {
    shapes.push_back({s.name, s.parent, s.initial, s.history, s.deferred});
  }
  return shapes;
}

template <typename Ctx, size_t kQueueCapacity>
std::vector<EdgeShape> Machine<Ctx, kQueueCapacity>::edgesOf(
    std::span<const TransitionDef<Ctx>> transitions) {
  std::vector<EdgeShape> edges;
  edges.reserve(transitions.size());
  for (const TransitionDef<Ctx>& t : transitions) {
    edges.push_back({t.source, t.event, t.target, t.guard != nullptr, t.guard_name, t.to_history});
  }
  return edges;
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::start() {
  if (started_) throw std::logic_error("hsm: start() called on a machine already started");
  started_ = true;
  {
    const BusyScope busy(busy_);
    const int64_t now_us = clock_.nowUs();
    for (StateId s : topology_.startPath())
      enter(s, now_us);
    descend(topology_.initial(), false, now_us);
  }
  run();
}

template <typename Ctx, size_t kQueueCapacity>
bool Machine<Ctx, kQueueCapacity>::post(const Event& event) {
  return enqueue(queue_, event);
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::dispatch(const Event& event) {
  // With nothing ahead of it the event can run straight away, sparing the
  // copy into and out of the queue; the order of events is the same.
  if (started_ && !busy_ && queue_.empty()) {
    const BusyScope busy(busy_);
    process(event);
    drainQueue();
    return;
  }
  post(event);
  run();
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::run() {
  // Inside a step (busy_), the outer loop will get to the queue.
  if (!started_ || busy_) return;
  const BusyScope busy(busy_);
  drainQueue();
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::drainQueue() {
  while (!queue_.empty()) {
    // A copy: processing may recall deferred events into the freed slot.
    const Event event = queue_.front();
    queue_.dropFront();
    process(event);
  }
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::tick() {
  const int64_t now_us = clock_.nowUs();
  for (;;) {
    int due = -1;
    for (int i = 0; i < kMaxTimers; ++i) {
      const Timer& t = timers_[static_cast<size_t>(i)];
      if (!t.armed || t.due_us > now_us) continue;
      if (due < 0 || t.due_us < timers_[static_cast<size_t>(due)].due_us) due = i;
    }
    if (due < 0) break;
    Timer& t = timers_[static_cast<size_t>(due)];
    t.armed = false;
    post(t.event);
  }
  run();
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::startTimer(int slot, int64_t delay_us, const Event& event) {
  if (slot < 0 || slot >= kMaxTimers) throw std::out_of_range("hsm: timer slot out of range");
  timers_[static_cast<size_t>(slot)] = {true, clock_.nowUs() + std::max<int64_t>(delay_us, 0),
                                        event};
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::cancelTimer(int slot) {
  if (slot < 0 || slot >= kMaxTimers) throw std::out_of_range("hsm: timer slot out of range");
  timers_[static_cast<size_t>(slot)].armed = false;
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::process(const Event& event) {
  const StateId leaf = path_[static_cast<size_t>(depth_)];
  if (event.id < 64 && ((topology_.deferredMask(leaf) >> event.id) & 1U) != 0) {
    enqueue(deferred_, event);
    return;
  }
  for (int d = depth_; d >= 0; --d) {
    for (uint32_t i : topology_.transitionsFrom(path_[static_cast<size_t>(d)])) {
      const TransitionDef<Ctx>& t = transitions_[i];
      if (t.event != event.id) continue;
      if (t.guard != nullptr && !t.guard(context_, event)) continue;
      take(i, t, event);
      return;
    }
  }
  if (observer_ != nullptr) observer_->onUnhandled(leaf, event.id);
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::take(uint32_t index, const TransitionDef<Ctx>& transition,
                                        const Event& event) {
  if (transition.target == kNoState) {
    if (transition.action != nullptr) transition.action(context_, event);
    return;
  }
  const StateId from = path_[static_cast<size_t>(depth_)];
  const int lca_depth = topology_.lcaDepth(index);
  while (depth_ > lca_depth)
    exitLeaf();
  if (transition.action != nullptr) transition.action(context_, event);
  const int64_t now_us = clock_.nowUs();
  for (StateId s : topology_.entryPath(index))
    enter(s, now_us);
  descend(transition.target, transition.to_history, now_us);
  if (observer_ != nullptr)
    observer_->onTransition(from, path_[static_cast<size_t>(depth_)], event.id);
  recallDeferred();
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::enter(StateId state, int64_t now_us) {
  path_[static_cast<size_t>(++depth_)] = state;
  entered_us_[state] = now_us;
  const StateDef<Ctx>& def = states_[state];
  if (def.entry != nullptr) def.entry(context_);
  if (observer_ != nullptr) observer_->onEntry(state);
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::exitLeaf() {
  const StateId state = path_[static_cast<size_t>(depth_)];
  const StateDef<Ctx>& def = states_[state];
  if (def.exit != nullptr) def.exit(context_);
  // Only composites keep a history (validated), so depth_ + 1 is its child.
  if (def.history == History::kShallow) history_[state] = path_[static_cast<size_t>(depth_ + 1)];
  --depth_;
  if (observer_ != nullptr) observer_->onExit(state);
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::descend(StateId state, bool through_history, int64_t now_us) {
  StateId child = topology_.initialChild(state);
  // Shallow: history picks the target's child only; below it, initials.
  if (through_history && history_[state] != kNoState) child = history_[state];
  while (child != kNoState) {
    enter(child, now_us);
    child = topology_.initialChild(child);
  }
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::recallDeferred() {
  if (deferred_.empty()) return;
  const size_t count = std::min(deferred_.size(), Ring::capacity() - queue_.size());
  // Pushed to the front newest first, so that they run oldest first.
  for (size_t k = count; k-- > 0;)
    queue_.pushFront(deferred_.at(k));
  deferred_.dropFront(count);
}

template <typename Ctx, size_t kQueueCapacity>
bool Machine<Ctx, kQueueCapacity>::enqueue(Ring& ring, const Event& event) {
  if (!ring.full()) {
    ring.pushBack(event);
    return true;
  }
  ++dropped_;
  if (policy_ == OverflowPolicy::kDropNewest) {
    if (observer_ != nullptr) observer_->onDropped(event.id);
    return false;
  }
  const EventId oldest = ring.front().id;
  ring.dropFront();
  ring.pushBack(event);
  if (observer_ != nullptr) observer_->onDropped(oldest);
  return true;
}

template <typename Ctx, size_t kQueueCapacity>
StateId Machine<Ctx, kQueueCapacity>::active() const {
  return depth_ >= 0 ? path_[static_cast<size_t>(depth_)] : kNoState;
}

template <typename Ctx, size_t kQueueCapacity>
bool Machine<Ctx, kQueueCapacity>::isIn(StateId state) const {
  if (state >= states_.size()) return false;
  const int d = topology_.depth(state);
  return d <= depth_ && path_[static_cast<size_t>(d)] == state;
}

template <typename Ctx, size_t kQueueCapacity>
int64_t Machine<Ctx, kQueueCapacity>::timeInStateUs(StateId state) const {
  return isIn(state) ? clock_.nowUs() - entered_us_[state] : 0;
}

template <typename Ctx, size_t kQueueCapacity>
std::string Machine<Ctx, kQueueCapacity>::activePath() const {
  std::string path;
  for (int d = 0; d <= depth_; ++d) {
    if (d > 0) path += " > ";
    path += states_[path_[static_cast<size_t>(d)]].name;
  }
  return path;
}

template <typename Ctx, size_t kQueueCapacity>
const StateDef<Ctx>& Machine<Ctx, kQueueCapacity>::state(StateId id) const {
  if (id >= states_.size()) throw std::out_of_range("hsm: no state " + std::to_string(id));
  return states_[id];
}

template <typename Ctx, size_t kQueueCapacity>
const char* Machine<Ctx, kQueueCapacity>::eventName(EventId id) const {
  const char* name = topology_.eventName(id);
  return name != nullptr ? name : "?";
}

template <typename Ctx, size_t kQueueCapacity>
size_t Machine<Ctx, kQueueCapacity>::stateCount() const {
  return states_.size();
}

template <typename Ctx, size_t kQueueCapacity>
uint32_t Machine<Ctx, kQueueCapacity>::droppedEvents() const {
  return dropped_;
}

template <typename Ctx, size_t kQueueCapacity>
size_t Machine<Ctx, kQueueCapacity>::queued() const {
  return queue_.size();
}

template <typename Ctx, size_t kQueueCapacity>
size_t Machine<Ctx, kQueueCapacity>::deferredEvents() const {
  return deferred_.size();
}

template <typename Ctx, size_t kQueueCapacity>
void Machine<Ctx, kQueueCapacity>::setObserver(Observer* observer) {
  observer_ = observer;
}

template <typename Ctx, size_t kQueueCapacity>
std::string Machine<Ctx, kQueueCapacity>::toMermaid() const {
  return hsm::toMermaid(topology_);
}

template <typename Ctx, size_t kQueueCapacity>
std::string Machine<Ctx, kQueueCapacity>::toGraphviz() const {
  return hsm::toGraphviz(topology_);
}

}  // namespace autochroma::hsm
