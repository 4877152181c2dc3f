// The wall-clock pacer: cycles end on deadlines one period apart whatever
// their work, a late cycle is counted, and a loop more than a period behind
// starts afresh instead of bursting through the cycles it missed.
#include "hal/cycle_pacer.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace autochroma::hal {
namespace {

struct Paced {
  ManualClock wall{1'000'000};
  std::vector<int64_t> wakes;
  CyclePacer pacer{wall, [this](int64_t wake_us) {
                     wakes.push_back(wake_us);
                     wall.advanceUs(wake_us - wall.nowUs());  // the sleep
                   }};
};

TEST(CyclePacer, DeadlinesDoNotDriftWithTheWork) {
  Paced p;
  for (int work_us : {1000, 5000, 20000, 0}) {
    p.wall.advanceUs(work_us);
    EXPECT_EQ(p.pacer.endCycle(0.025), 0);
  }
  // The first deadline is one period after the first endCycle's start.
  ASSERT_EQ(p.wakes.size(), 4U);
  EXPECT_EQ(p.wakes[0], 1'001'000 + 25'000);
  for (size_t i = 1; i < p.wakes.size(); ++i)
    EXPECT_EQ(p.wakes[i] - p.wakes[i - 1], 25'000);
  EXPECT_EQ(p.pacer.lateCycles(), 0);
}

TEST(CyclePacer, ALateCycleIsCountedAndTheNextKeepsTheGrid) {
  Paced p;
  p.pacer.endCycle(0.010);  // deadline t0 + 10 ms
  const int64_t grid = p.wakes.back();
  p.wall.advanceUs(14'000);  // 4 ms past the next deadline
  EXPECT_EQ(p.pacer.endCycle(0.010), 4'000);
  EXPECT_EQ(p.pacer.lateCycles(), 1);
  p.pacer.endCycle(0.010);  // back on the grid
  EXPECT_EQ(p.wakes.back(), grid + 20'000);
}

TEST(CyclePacer, FarBehindStartsAfreshRatherThanBursting) {
  Paced p;
  p.pacer.endCycle(0.010);
  p.wall.advanceUs(95'000);  // nine periods lost
  EXPECT_GT(p.pacer.endCycle(0.010), 10'000);
  const size_t wakes = p.wakes.size();
  const int64_t rebased_at = p.wall.nowUs();
  p.pacer.endCycle(0.010);  // a full period from the re-basing, not at once
  ASSERT_EQ(p.wakes.size(), wakes + 1);
  EXPECT_EQ(p.wakes.back(), rebased_at + 10'000);
  EXPECT_EQ(p.pacer.lateCycles(), 1);
}

}  // namespace
}  // namespace autochroma::hal
