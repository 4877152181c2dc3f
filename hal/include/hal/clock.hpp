// Monotonic time, injected into every component that needs it, so that the
// simulator can run faster than real time and tests can move time by hand.
#pragma once

#include <cstdint>

namespace autochroma::hal {

class Clock {
 public:
  virtual ~Clock() = default;
  // Microseconds since an arbitrary epoch; never decreases.
  virtual int64_t nowUs() const = 0;
};

// A clock that moves only when told to: the simulator's time, and tests' time.
class ManualClock final : public Clock {
 public:
  explicit ManualClock(int64_t start_us = 0) : now_us_(start_us) {}
  int64_t nowUs() const override { return now_us_; }
  // Negative steps are ignored: a monotonic clock never goes back.
  void advanceUs(int64_t us) {
    if (us > 0) now_us_ += us;
  }
  void advanceSeconds(double s) { advanceUs(static_cast<int64_t>(s * 1e6)); }

 private:
  int64_t now_us_;
};

}  // namespace autochroma::hal
