// The shape of a machine, independent of its context type: the state tree, the
// transition routes and everything the engine can work out once instead of on
// every event. Built (and validated) when a Machine is constructed, so that
// the template only carries the hot path and bad tables are refused before
// anything runs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hsm/event.hpp"
#include "hsm/types.hpp"

namespace autochroma::hsm {

// A StateDef without its context-typed actions.
struct StateShape {
  const char* name = "";
  StateId parent = kNoState;
  StateId initial = kNoState;
  History history = History::kNone;
  uint64_t deferred = 0;
};

// A TransitionDef without its context-typed guard and action.
struct EdgeShape {
  StateId source = kNoState;
  EventId event = 0;
  StateId target = kNoState;
  bool guarded = false;
  const char* guard_name = nullptr;
  bool to_history = false;
};

class Topology {
 public:
  // Throws std::invalid_argument, naming the state or transition, when the
  // tables are inconsistent: see validate() in topology.cpp for the rules.
  Topology(std::vector<StateShape> states, std::vector<EdgeShape> edges,
           std::span<const char* const> event_names, StateId initial);

  size_t stateCount() const { return states_.size(); }
  const StateShape& shape(StateId s) const { return states_[s]; }
  const std::vector<EdgeShape>& edges() const { return edges_; }
  StateId initial() const { return initial_; }
  // The event's name, or nullptr when the table gives none.
  const char* eventName(EventId id) const;

  StateId parent(StateId s) const { return states_[s].parent; }
  StateId initialChild(StateId s) const { return states_[s].initial; }
  // 0 for a top-level state.
  int depth(StateId s) const { return depth_[s]; }
  // The deferred bits of `s` and all its ancestors: with `s` the active leaf,
  // the events the active configuration defers.
  uint64_t deferredMask(StateId s) const { return deferred_mask_[s]; }
  bool hasChildren(StateId s) const { return has_children_[s] != 0; }

  // Indices into the transition table of the transitions whose source is `s`,
  // in table order.
  std::span<const uint32_t> transitionsFrom(StateId s) const {
    return {by_source_.data() + source_begin_[s], by_source_.data() + source_begin_[s + 1]};
  }
  // The state a transition exits up to and enters down from (kNoState: above
  // the top-level states). For an external transition: the least common
  // ancestor of source and target, where a state counts as its own ancestor,
  // except that a self-transition's is the source's parent (so the source is
  // exited and re-entered).
  StateId lca(size_t transition) const { return routes_[transition].lca; }
  // depth(lca), or -1 when the LCA is above the top-level states.
  int lcaDepth(size_t transition) const { return routes_[transition].lca_depth; }
  // The states a transition enters before following initial children: from
  // just below its LCA down to its target, in entry order.
  std::span<const StateId> entryPath(size_t transition) const {
    const Route& r = routes_[transition];
    return {entry_states_.data() + r.entry_begin, r.entry_count};
  }
  // From the top-level state down to the machine's initial state.
  std::span<const StateId> startPath() const { return start_path_; }

 private:
  struct Route {
    StateId lca = kNoState;
    int8_t lca_depth = -1;
    uint8_t entry_count = 0;
    uint32_t entry_begin = 0;
  };

  void validate(std::span<const char* const> event_names) const;
  void computeDepths();
  void computeRoutes();
  std::vector<StateId> pathFromTop(StateId s) const;

  std::vector<StateShape> states_;
  std::vector<EdgeShape> edges_;
  std::vector<const char*> event_names_;
  StateId initial_;
  std::vector<int> depth_;
  std::vector<uint64_t> deferred_mask_;
  std::vector<uint8_t> has_children_;
  std::vector<uint32_t> by_source_;
  std::vector<uint32_t> source_begin_;  // stateCount() + 1 offsets into by_source_
  std::vector<Route> routes_;
  std::vector<StateId> entry_states_;
  std::vector<StateId> start_path_;
};

}  // namespace autochroma::hsm
