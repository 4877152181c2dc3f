// The pieces the goodness-of-fit test and the map-health monitor share: bins
// at a sample's quantiles, and the log-table KL for sets of unequal size
// against the textbook formula.
#include "learning/binned_divergence.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

namespace autochroma::learning {
namespace {

TEST(BinnedDivergence, SampleQuantileBinsSplitTheSampleEvenly) {
  std::array<uint32_t, 256> counts{};
  for (int v = 100; v < 160; ++v)
    counts[static_cast<size_t>(v)] = 10;  // 600 items, uniform on 100..159
  const ChannelBins bins = sampleQuantileBins(counts, 3);
  EXPECT_EQ(bins[0], 0) << "below the sample: the first bin";
  EXPECT_EQ(bins[255], 2) << "above it: the last";
  std::array<int, 3> per_bin{};
  for (int v = 100; v < 160; ++v)
    per_bin[bins[static_cast<size_t>(v)]] += 10;
  EXPECT_EQ(per_bin, (std::array<int, 3>{200, 200, 200}));
  for (int v = 1; v < 256; ++v)
    EXPECT_GE(bins[static_cast<size_t>(v)], bins[static_cast<size_t>(v - 1)]) << "monotone";
}

TEST(BinnedDivergence, OneValueGoesToOneBin) {
  std::array<uint32_t, 256> counts{};
  counts[128] = 50;  // a flat channel
  const ChannelBins bins = sampleQuantileBins(counts, 4);
  EXPECT_EQ(bins[127], 0);
  EXPECT_EQ(bins[128], 2);  // its mid-rank, 1/2
  EXPECT_EQ(bins[129], 3);
  EXPECT_EQ(sampleQuantileBins(std::array<uint32_t, 256>{}, 4)[200], 0) << "an empty sample";
}

TEST(BinnedDivergence, TheBootstrapsKlIsTheSmoothedKlForUnequalSets) {
  // A: 6 items over 8 cells, B: 14 items.
  const std::vector<uint16_t> a{0, 0, 1, 2, 7, 7};
  const std::vector<uint16_t> b{0, 1, 1, 1, 3, 3, 4, 5, 5, 6, 6, 6, 7, 2};
  std::vector<uint16_t> cells = a;
  cells.insert(cells.end(), b.begin(), b.end());
  std::array<uint32_t, 8> ca{};
  std::array<uint32_t, 8> cb{};
  for (uint16_t c : a)
    ++ca[c];
  for (uint16_t c : b)
    ++cb[c];
  base::Random rng(1);
  BinnedBootstrap boot;
  const BootstrapResult r = boot.run(cells, a.size(), 8, 200, 0.5, rng);
  EXPECT_NEAR(r.distance, smoothedKlDivergence(ca, cb, 0.5), 1e-12);
  EXPECT_GT(r.p_value, 0.0);
  EXPECT_LE(r.p_value, 1.0);
  // Nothing to compare: p = 1, distance 0.
  const BootstrapResult none = boot.run(a, a.size(), 8, 10, 0.5, rng);
  EXPECT_EQ(none.p_value, 1.0);
  EXPECT_EQ(none.distance, 0.0);
}

TEST(BinnedDivergence, BinsPerChannelFollowTheSampleSize) {
  EXPECT_EQ(binsPerChannelFor(600, 18.0, 2, 8), 3);
  EXPECT_EQ(binsPerChannelFor(2000, 18.0, 2, 8), 5);
  EXPECT_EQ(binsPerChannelFor(10, 18.0, 2, 8), 2);
  EXPECT_EQ(binsPerChannelFor(1'000'000, 18.0, 2, 99), 8) << "never beyond the tables";
}

}  // namespace
}  // namespace autochroma::learning
