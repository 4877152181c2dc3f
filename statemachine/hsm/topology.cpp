#include "hsm/topology.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <unordered_set>
#include <utility>

namespace autochroma::hsm {
namespace {

// Names become Mermaid and Graphviz identifiers and are joined with " > " in
// activePath(), so they are kept to identifier characters.
bool isIdentifier(const char* name) {
  if (name == nullptr || name[0] == '\0') return false;
  const auto alpha = [](char c) {
    return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_';
  };
  if (!alpha(name[0])) return false;
  for (const char* p = name + 1; *p != '\0'; ++p) {
    if (!alpha(*p) && !(*p >= '0' && *p <= '9')) return false;
  }
  return true;
}

class Describer {
 public:
  Describer(const std::vector<StateShape>& states, std::span<const char* const> event_names)
      : states_(states), event_names_(event_names) {}

  std::string state(StateId s) const {
    if (s >= states_.size()) return "#" + std::to_string(s);
    const char* name = states_[s].name;
    return "'" + std::string(name != nullptr ? name : "") + "' (id " + std::to_string(s) + ")";
  }

  std::string transition(size_t i, const EdgeShape& e) const {
    std::string event = std::to_string(e.event);
    if (e.event < event_names_.size() && event_names_[e.event] != nullptr) {
      event = std::string("'") + event_names_[e.event] + "'";
    }
    return "hsm: transition " + std::to_string(i) + " (from state " + state(e.source) +
           " on event " + event + "): ";
  }

 private:
  const std::vector<StateShape>& states_;
  std::span<const char* const> event_names_;
};

[[noreturn]] void fail(const std::string& message) {
  throw std::invalid_argument(message);
}

}  // namespace

Topology::Topology(std::vector<StateShape> states, std::vector<EdgeShape> edges,
                   std::span<const char* const> event_names, StateId initial)
    : states_(std::move(states)),
      edges_(std::move(edges)),
      event_names_(event_names.begin(), event_names.end()),
      initial_(initial) {
  validate(event_names);
  computeDepths();
  computeRoutes();
}

const char* Topology::eventName(EventId id) const {
  return id < event_names_.size() ? event_names_[id] : nullptr;
}

// The rules, each failing with the offending state or transition named:
//  - at least one state, and fewer than kNoState;
//  - every name a unique identifier;
//  - every parent exists, and following parents ends at a top-level state
//    (no cycles) within kMaxDepth levels;
//  - a state's initial is one of its direct children; a state with children
//    has an initial; only a composite state may keep a shallow history;
//  - the machine's initial state exists;
//  - transitions name existing states; an entry through history targets a
//    state with History::kShallow.
void Topology::validate(std::span<const char* const> event_names) const {
  const Describer describe(states_, event_names);
  if (states_.empty()) fail("hsm: the machine has no states");
  if (states_.size() >= kNoState) {
    fail("hsm: " + std::to_string(states_.size()) + " states; at most " +
         std::to_string(kNoState - 1) + " are allowed");
  }
  const auto count = static_cast<StateId>(states_.size());

  std::unordered_set<std::string> names;
  for (StateId s = 0; s < count; ++s) {
    if (!isIdentifier(states_[s].name)) {
      fail("hsm: state " + describe.state(s) +
           ": the name must be an identifier ([A-Za-z_][A-Za-z0-9_]*)");
    }
    if (!names.insert(states_[s].name).second) {
      fail("hsm: state " + describe.state(s) + ": the name is used by another state");
    }
  }

  for (StateId s = 0; s < count; ++s) {
    const StateId p = states_[s].parent;
    if (p != kNoState && p >= count) {
      fail("hsm: state " + describe.state(s) + ": parent " + std::to_string(p) + " does not exist");
    }
    // A chain longer than the number of states must revisit one: a cycle.
    int levels = 1;
    for (StateId a = p; a != kNoState; a = states_[a].parent) {
      if (a == s || levels > count) {
        fail("hsm: state " + describe.state(s) + ": its parents form a cycle");
      }
      ++levels;
    }
    if (levels > kMaxDepth) {
      fail("hsm: state " + describe.state(s) + ": nested " + std::to_string(levels) +
           " levels deep; at most " + std::to_string(kMaxDepth) + " are allowed");
    }
  }

  std::vector<bool> has_children(count, false);
  for (const StateShape& st : states_) {
    if (st.parent != kNoState) has_children[st.parent] = true;
  }
  for (StateId s = 0; s < count; ++s) {
    const StateId init = states_[s].initial;
    if (init != kNoState && (init >= count || states_[init].parent != s)) {
      fail("hsm: state " + describe.state(s) + ": initial " + describe.state(init) +
           " is not one of its children");
    }
    if (has_children[s] && init == kNoState) {
      fail("hsm: state " + describe.state(s) + ": a composite state needs an initial child");
    }
    if (states_[s].history == History::kShallow && !has_children[s]) {
      fail("hsm: state " + describe.state(s) + ": a leaf state cannot keep a history");
    }
  }
  if (initial_ >= count) {
    fail("hsm: the machine's initial state " + std::to_string(initial_) + " does not exist");
  }

  for (size_t i = 0; i < edges_.size(); ++i) {
    const EdgeShape& e = edges_[i];
    if (e.source >= count) fail(describe.transition(i, e) + "the source does not exist");
    if (e.target != kNoState && e.target >= count) {
      fail(describe.transition(i, e) + "target " + std::to_string(e.target) + " does not exist");
    }
    if (e.to_history && e.target == kNoState) {
      fail(describe.transition(i, e) + "an internal transition cannot enter through history");
    }
    if (e.to_history && states_[e.target].history != History::kShallow) {
      fail(describe.transition(i, e) + "enters " + describe.state(e.target) +
           " through history, but that state keeps none");
    }
  }
}

void Topology::computeDepths() {
  const size_t count = states_.size();
  depth_.assign(count, 0);
  deferred_mask_.assign(count, 0);
  has_children_.assign(count, 0);
  for (size_t s = 0; s < count; ++s) {
    uint64_t mask = states_[s].deferred;
    int depth = 0;
    for (StateId a = states_[s].parent; a != kNoState; a = states_[a].parent) {
      mask |= states_[a].deferred;
      ++depth;
    }
    depth_[s] = depth;
    deferred_mask_[s] = mask;
    if (states_[s].parent != kNoState) has_children_[states_[s].parent] = 1;
  }
}

std::vector<StateId> Topology::pathFromTop(StateId s) const {
  std::vector<StateId> path;
  for (StateId a = s; a != kNoState; a = states_[a].parent)
    path.push_back(a);
  std::reverse(path.begin(), path.end());
  return path;
}

void Topology::computeRoutes() {
  const size_t count = states_.size();
  // Group transition indices by source, keeping table order within a source:
  // the order in which guards are tried.
  source_begin_.assign(count + 1, 0);
  for (const EdgeShape& e : edges_)
    ++source_begin_[e.source + 1];
  for (size_t s = 0; s < count; ++s)
    source_begin_[s + 1] += source_begin_[s];
  by_source_.assign(edges_.size(), 0);
  std::vector<uint32_t> next(source_begin_.begin(), source_begin_.end() - 1);
  for (size_t i = 0; i < edges_.size(); ++i) {
    by_source_[next[edges_[i].source]++] = static_cast<uint32_t>(i);
  }

  routes_.assign(edges_.size(), Route{});
  for (size_t i = 0; i < edges_.size(); ++i) {
    const EdgeShape& e = edges_[i];
    if (e.target == kNoState) continue;  // internal: no route
    const std::vector<StateId> from = pathFromTop(e.source);
    const std::vector<StateId> to = pathFromTop(e.target);
    size_t common = 0;
    while (common < from.size() && common < to.size() && from[common] == to[common])
      ++common;
    // A self-transition leaves and re-enters its source.
    if (e.source == e.target) common = from.size() - 1;
    Route& r = routes_[i];
    r.lca = common == 0 ? kNoState : to[common - 1];
    r.lca_depth = static_cast<int8_t>(static_cast<int>(common) - 1);
    r.entry_begin = static_cast<uint32_t>(entry_states_.size());
    r.entry_count = static_cast<uint8_t>(to.size() - common);
    entry_states_.insert(entry_states_.end(), to.begin() + static_cast<std::ptrdiff_t>(common),
                         to.end());
  }
  start_path_ = pathFromTop(initial_);
}

}  // namespace autochroma::hsm
