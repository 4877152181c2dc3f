// The loop's work per cycle: percentiles within the histogram's 2 % buckets,
// the exact maximum, and overruns of the frame period.
#include "app/cycle_timing.hpp"

#include <gtest/gtest.h>

#include "base/random.hpp"

namespace autochroma::app {
namespace {

TEST(WorkHistogram, EmptyIsAllZero) {
  const CycleTiming t = WorkHistogram(1.0 / 30).summary();
  EXPECT_EQ(t.cycles, 0);
  EXPECT_EQ(t.work_p50_ms, 0.0);
  EXPECT_EQ(t.work_max_ms, 0.0);
  EXPECT_EQ(t.overruns, 0);
}

TEST(WorkHistogram, PercentilesOfAKnownSpreadWithinTwoPercent) {
  WorkHistogram h(1.0 / 30);
  // 1..1000 us, each once: the median is 500 us, the 99th percentile 990 us.
  for (int us = 1; us <= 1000; ++us)
    h.add(us);
  const CycleTiming t = h.summary();
  EXPECT_EQ(t.cycles, 1000);
  EXPECT_NEAR(t.work_p50_ms, 0.500, 0.500 * 0.02);
  EXPECT_GE(t.work_p50_ms, 0.500);  // an upper bucket edge, never below
  EXPECT_NEAR(t.work_p99_ms, 0.990, 0.990 * 0.02);
  EXPECT_DOUBLE_EQ(t.work_max_ms, 1.0);
  EXPECT_EQ(t.overruns, 0);
}

TEST(WorkHistogram, ShuffledOrderGivesTheSameFigures) {
  base::Random rng(7);
  std::vector<double> values;
  for (int i = 0; i < 5000; ++i)
    values.push_back(10.0 + 4000.0 * rng.uniform());
  WorkHistogram a(0.01), b(0.01);
  for (double v : values)
    a.add(v);
  for (size_t i = values.size(); i-- > 0;)
    b.add(values[i]);
  EXPECT_EQ(a.summary().work_p99_ms, b.summary().work_p99_ms);
  EXPECT_EQ(a.summary().work_p50_ms, b.summary().work_p50_ms);
}

TEST(WorkHistogram, CountsOverrunsOfThePeriodAndDroppedFrames) {
  WorkHistogram h(0.010);  // 10 ms
  h.add(9'999);
  h.add(10'000);  // exactly the period is on time
  h.add(10'001);
  h.add(250'000);
  h.dropped(2);
  h.dropped(1);
  const CycleTiming t = h.summary();
  EXPECT_EQ(t.overruns, 2);
  EXPECT_EQ(t.frames_dropped, 3);
  EXPECT_DOUBLE_EQ(t.work_max_ms, 250.0);
  EXPECT_DOUBLE_EQ(t.period_ms, 10.0);
}

TEST(WorkHistogram, NonsenseDurationsCountAsZeroNotAsCrashes) {
  WorkHistogram h(0.01);
  h.add(-5);
  h.add(std::numeric_limits<double>::quiet_NaN());
  h.add(1e12);  // beyond the last bucket: held there, maximum exact
  const CycleTiming t = h.summary();
  EXPECT_EQ(t.cycles, 3);
  EXPECT_DOUBLE_EQ(t.work_max_ms, 1e9);
  EXPECT_EQ(t.overruns, 1);
}

}  // namespace
}  // namespace autochroma::app
