// An Observer that keeps every step as a line of text, for tests that assert
// exact sequences (HFSM2's assertSequence habit) and for printing a trace.
// It allocates on every step, so it belongs in tests and tools, not on the
// robot's control loop.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "hsm/machine.hpp"

namespace autochroma::hsm {

class RecordingObserver : public Observer {
 public:
  // Lines name states and events through `machine`, which must outlive this.
  template <typename MachineT>
  explicit RecordingObserver(const MachineT& machine)
      : state_name_([&machine](StateId s) { return std::string(machine.state(s).name); }),
        event_name_([&machine](EventId e) { return std::string(machine.eventName(e)); }) {}

  void onEntry(StateId state) override { lines_.push_back("enter " + state_name_(state)); }
  void onExit(StateId state) override { lines_.push_back("exit " + state_name_(state)); }
  void onTransition(StateId from, StateId to, EventId event) override {
    lines_.push_back(state_name_(from) + " -> " + state_name_(to) + " on " + event_name_(event));
  }
  void onUnhandled(StateId active, EventId event) override {
    lines_.push_back("unhandled " + event_name_(event) + " in " + state_name_(active));
  }
  void onDropped(EventId event) override { lines_.push_back("dropped " + event_name_(event)); }

  // Appends a line of the test's own (e.g. from an action), to check where it
  // falls among the machine's steps.
  void note(std::string line) { lines_.push_back(std::move(line)); }

  const std::vector<std::string>& lines() const { return lines_; }
  // The lines so far, leaving none: each test step then asserts only its own.
  std::vector<std::string> take() { return std::exchange(lines_, {}); }

 private:
  std::function<std::string(StateId)> state_name_;
  std::function<std::string(EventId)> event_name_;
  std::vector<std::string> lines_;
};

}  // namespace autochroma::hsm
