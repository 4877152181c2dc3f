// The wall clock a real robot runs on: CLOCK_MONOTONIC, which no NTP step or
// manual date change moves, and a sleep to an absolute time on it (so a
// signal or a late wake-up never stretches a cycle).
#pragma once

#include <cstdint>

#include "hal/clock.hpp"

namespace autochroma::hal::linux_hal {

class MonotonicClock final : public Clock {
 public:
  int64_t nowUs() const override;
};

// Sleeps until CLOCK_MONOTONIC reads `wake_us`; returns early on a signal
// so that a stop request is seen at once.
void sleepUntilUs(int64_t wake_us);

}  // namespace autochroma::hal::linux_hal
