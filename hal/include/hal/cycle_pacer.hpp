// Paces a control loop by a wall clock: each cycle ends at a deadline one
// period after the previous one, so that time per cycle does not drift with
// the work done in it. A loop that falls more than a period behind starts
// afresh from now rather than bursting through the missed cycles, which is
// what a robot wants: the frames of the missed cycles are gone anyway.
//
// The clock and the sleep are injected, so tests pace a loop by hand.
#pragma once

#include <cstdint>
#include <functional>

#include "hal/clock.hpp"

namespace autochroma::hal {

class CyclePacer {
 public:
  // Sleeps until the clock reads `wake_us` (or later).
  using SleepUntil = std::function<void(int64_t wake_us)>;

  CyclePacer(const Clock& wall, SleepUntil sleep_until)
      : wall_(wall), sleep_until_(std::move(sleep_until)) {}

  // Ends one cycle of `period_s`: waits for its deadline. Returns how late
  // the cycle was (us, 0 when on time); a cycle later than a whole period
  // re-bases the deadlines on now.
  int64_t endCycle(double period_s) {
    const auto period_us = static_cast<int64_t>(period_s * 1e6);
    const int64_t now = wall_.nowUs();
    if (deadline_us_ == 0) deadline_us_ = now;  // the first cycle starts now
    deadline_us_ += period_us;
    if (now <= deadline_us_) {
      sleep_until_(deadline_us_);
      return 0;
    }
    const int64_t late = now - deadline_us_;
    if (late > period_us) deadline_us_ = now;
    ++late_cycles_;
    return late;
  }

  int64_t lateCycles() const { return late_cycles_; }

 private:
  const Clock& wall_;
  SleepUntil sleep_until_;
  int64_t deadline_us_ = 0;
  int64_t late_cycles_ = 0;
};

}  // namespace autochroma::hal
