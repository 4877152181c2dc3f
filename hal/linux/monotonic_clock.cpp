#include "linux/monotonic_clock.hpp"

#include <time.h>

namespace autochroma::hal::linux_hal {

int64_t MonotonicClock::rawNowUs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<int64_t>(ts.tv_sec) * 1'000'000 + ts.tv_nsec / 1000;
}

void sleepUntilUs(int64_t wake_us) {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(wake_us / 1'000'000);
  ts.tv_nsec = static_cast<long>(wake_us % 1'000'000) * 1000;
  // EINTR (a signal) ends the sleep early: the loop then sees the stop flag.
  clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr);
}

}  // namespace autochroma::hal::linux_hal
