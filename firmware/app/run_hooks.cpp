#include "app/run_hooks.hpp"

namespace autochroma::app {

void RunHooks::add(RunHook* hook) {
  if (hook != nullptr) hooks_.push_back(hook);
}

RunHook* RunHooks::asHook() {
  if (hooks_.empty()) return nullptr;
  if (hooks_.size() == 1) return hooks_.front();
  return this;
}

void RunHooks::configure(color_learning::ColorLearningParams& params,
                         planning::PlannerWeights& weights) {
  for (RunHook* h : hooks_)
    h->configure(params, weights);
}

void RunHooks::onRunStart(const RunScope& scope) {
  for (RunHook* h : hooks_)
    h->onRunStart(scope);
}

hsm::Observer* RunHooks::observer() {
  observers_.each.clear();
  for (RunHook* h : hooks_)
    if (hsm::Observer* o = h->observer()) observers_.each.push_back(o);
  return observers_.each.empty() ? nullptr : &observers_;
}

void RunHooks::onStep() {
  for (RunHook* h : hooks_)
    h->onStep();
}

void RunHooks::onRunEnd(const RunResult& result) {
  for (RunHook* h : hooks_)
    h->onRunEnd(result);
}

void RunHooks::Observers::onEntry(hsm::StateId s) {
  for (hsm::Observer* o : each)
    o->onEntry(s);
}
void RunHooks::Observers::onExit(hsm::StateId s) {
  for (hsm::Observer* o : each)
    o->onExit(s);
}
void RunHooks::Observers::onTransition(hsm::StateId from, hsm::StateId to, hsm::EventId e) {
  for (hsm::Observer* o : each)
    o->onTransition(from, to, e);
}
void RunHooks::Observers::onUnhandled(hsm::StateId s, hsm::EventId e) {
  for (hsm::Observer* o : each)
    o->onUnhandled(s, e);
}
void RunHooks::Observers::onDropped(hsm::EventId e) {
  for (hsm::Observer* o : each)
    o->onDropped(e);
}

}  // namespace autochroma::app
