// Marks a stretch of code as observing the run, or (on = false) as part of
// it again, until the scope ends: RecordSink and ReplaySource both take it.
#pragma once

namespace autochroma::hal_log {

template <typename Side>
class ObservingScope {
 public:
  explicit ObservingScope(Side& side, bool on = true) : side_(side), was_(side.observing()) {
    side_.setObserving(on);
  }
  ~ObservingScope() { side_.setObserving(was_); }
  ObservingScope(const ObservingScope&) = delete;
  ObservingScope& operator=(const ObservingScope&) = delete;

 private:
  Side& side_;
  bool was_;
};

}  // namespace autochroma::hal_log
