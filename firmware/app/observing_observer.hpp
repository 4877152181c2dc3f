// The machine's observer slot, for what only watches the run (telemetry):
// each call is passed on inside an ObservingScope of the recording or the
// replay, so a clock read the watcher makes there is not part of the run.
#pragma once

#include "hsm/machine.hpp"
#include "log/observing_scope.hpp"

namespace autochroma::app {

template <typename Side>
class ObservingObserver final : public hsm::Observer {
 public:
  ObservingObserver(Side& side, hsm::Observer& inner) : side_(side), inner_(inner) {}
  void onEntry(hsm::StateId s) override {
    const hal_log::ObservingScope watching(side_);
    inner_.onEntry(s);
  }
  void onExit(hsm::StateId s) override {
    const hal_log::ObservingScope watching(side_);
    inner_.onExit(s);
  }
  void onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId e) override {
    const hal_log::ObservingScope watching(side_);
    inner_.onTransition(from, to, e);
  }
  void onUnhandled(hsm::StateId s, hsm::EventId e) override {
    const hal_log::ObservingScope watching(side_);
    inner_.onUnhandled(s, e);
  }
  void onDropped(hsm::EventId e) override {
    const hal_log::ObservingScope watching(side_);
    inner_.onDropped(e);
  }

 private:
  Side& side_;
  hsm::Observer& inner_;
};

}  // namespace autochroma::app
