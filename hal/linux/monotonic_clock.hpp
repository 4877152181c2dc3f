// The wall clock a real robot runs on: CLOCK_MONOTONIC, which no NTP step or
// manual date change moves, and a sleep to an absolute time on it (so a
// signal or a late wake-up never stretches a cycle).
#pragma once

#include <cstdint>

#include "hal/clock.hpp"

namespace autochroma::hal::linux_hal {

// Reads from 0 at construction, as the simulator's clock does, so that
// times in logs and reports are the run's and not the time since boot.
class MonotonicClock final : public Clock {
 public:
  MonotonicClock() : epoch_us_(rawNowUs()) {}
  int64_t nowUs() const override { return rawNowUs() - epoch_us_; }
  // CLOCK_MONOTONIC itself, the epoch sleepUntilUs takes.
  static int64_t rawNowUs();
  // This clock's reading `us` as a CLOCK_MONOTONIC time.
  int64_t toRawUs(int64_t us) const { return us + epoch_us_; }

 private:
  int64_t epoch_us_;
};

// Sleeps until CLOCK_MONOTONIC itself (rawNowUs) reads `wake_us`; returns early on a signal
// so that a stop request is seen at once.
void sleepUntilUs(int64_t wake_us);

}  // namespace autochroma::hal::linux_hal
