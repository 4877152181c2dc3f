// Several RunHooks in the one slot RunOptions::hook has: telemetry and the
// state keeper, say. Each call goes to every hook in the order they were
// added, so for configure() the last one added has the last word: the state
// keeper goes last, and a resumed run keeps the parameters its saved colours
// were learnt with.
#pragma once

#include <vector>

#include "app/learning_run.hpp"

namespace autochroma::app {

class RunHooks final : public RunHook {
 public:
  // Null is ignored, so optional hooks can be added as they are.
  void add(RunHook* hook);
  bool empty() const { return hooks_.empty(); }
  // The one hook if there is one (no fan-out needed), else this, else null.
  RunHook* asHook();

  void configure(color_learning::ColorLearningParams& params,
                 planning::PlannerWeights& weights) override;
  void onRunStart(const RunScope& scope) override;
  hsm::Observer* observer() override;
  void onStep() override;
  void onRunEnd(const RunResult& result) override;

 private:
  class Observers final : public hsm::Observer {
   public:
    void onEntry(hsm::StateId s) override;
    void onExit(hsm::StateId s) override;
    void onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId e) override;
    void onUnhandled(hsm::StateId s, hsm::EventId e) override;
    void onDropped(hsm::EventId e) override;
    std::vector<hsm::Observer*> each;
  };

  std::vector<RunHook*> hooks_;
  Observers observers_;
};

}  // namespace autochroma::app
