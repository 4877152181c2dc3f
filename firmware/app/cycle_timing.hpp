// How long each control cycle's work takes, as the embedded budget needs it:
// the median, the 99th percentile and the worst over a whole run, and how
// often the work outlasted the camera's frame period (an overrun: the next
// frame waited, or was lost).
//
// Work is the cycle's own computing: the loop's step minus the time spent
// waiting inside Camera::grab, which on a real robot is the wait for the
// sensor and on the simulator is the rendering, neither of them firmware.
//
// Durations go into a histogram of logarithmic buckets, 2 % wide, so memory
// stays bounded on a robot that runs all day and a percentile is exact to
// within 2 %; the maximum is kept exactly.
#pragma once

#include <array>
#include <cstdint>

namespace autochroma::app {

struct CycleTiming {
  int64_t cycles = 0;
  double work_p50_ms = 0.0;
  double work_p99_ms = 0.0;
  double work_max_ms = 0.0;
  double period_ms = 0.0;      // the camera's frame period the work is held to
  int64_t overruns = 0;        // cycles whose work exceeded period_ms
  int64_t frames_dropped = 0;  // gaps in the camera's sequence numbers
};

class WorkHistogram {
 public:
  explicit WorkHistogram(double period_s) : period_us_(period_s * 1e6) {}

  void add(double work_us);
  // A gap in frame sequence numbers of `missing` frames.
  void dropped(int64_t missing) { dropped_ += missing; }
  // The value below which `q` (0..1) of the cycles fall, in microseconds.
  double quantileUs(double q) const;
  CycleTiming summary() const;

 private:
  static constexpr int kBuckets = 1024;  // 1 us * 1.02^1023: about 6e8 us
  static int bucketOf(double us);
  static double bucketUpperUs(int bucket);

  double period_us_;
  std::array<int64_t, kBuckets> counts_{};
  int64_t cycles_ = 0;
  int64_t overruns_ = 0;
  int64_t dropped_ = 0;
  double max_us_ = 0.0;
};

}  // namespace autochroma::app
