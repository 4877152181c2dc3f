#include "vision/histogram_model.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <map>
#include <numeric>
#include <span>
#include <vector>

#include "base/random.hpp"

namespace autochroma::vision {
namespace {

using ::testing::HasSubstr;
using Bin = HistogramModel::Bin;

Color3 rgb(int a, int b, int c) {
  return Color3{{static_cast<uint8_t>(a), static_cast<uint8_t>(b), static_cast<uint8_t>(c)}};
}

uint8_t clampToByte(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

// Smallest channel value that falls in bin b of n bins: binOf(v) = v * n / 256 >= b.
uint8_t firstValueOfBin(uint32_t b, uint32_t n) {
  return static_cast<uint8_t>((b * 256U + n - 1U) / n);
}

Color3 colorOfBin(const HistogramModel& h, uint32_t b0, uint32_t b1, uint32_t b2) {
  return Color3{{firstValueOfBin(b0, h.bins()[0]), firstValueOfBin(b1, h.bins()[1]),
                 firstValueOfBin(b2, h.bins()[2])}};
}

std::vector<Bin> binsOf(const HistogramModel& h) {
  std::vector<Bin> out;
  h.forEachBin([&](const Bin& b) { out.push_back(b); });
  return out;
}

double sumOf(const std::vector<float>& v) {
  return std::accumulate(v.begin(), v.end(), 0.0, [](double s, float x) { return s + x; });
}

// Random colours spread over the whole cube, plus every corner of it (bin 0 and last bin
// on each channel), so edge renormalisation is exercised.
std::vector<Color3> spreadSamples(uint64_t seed, size_t n) {
  base::Random random(seed);
  std::vector<Color3> out;
  for (int corner = 0; corner < 8; ++corner) {
    out.push_back(rgb((corner & 1) ? 255 : 0, (corner & 2) ? 255 : 0, (corner & 4) ? 255 : 0));
  }
  for (size_t i = 0; i < n; ++i) {
    out.push_back(
        Color3{{static_cast<uint8_t>(random.below(256)), static_cast<uint8_t>(random.below(256)),
                static_cast<uint8_t>(random.below(256))}});
  }
  return out;
}

std::vector<Color3> regionSamples(uint64_t seed, size_t n, double sigma) {
  base::Random random(seed);
  std::vector<Color3> out;
  for (size_t i = 0; i < n; ++i) {
    out.push_back(
        Color3{{clampToByte(random.normal(120.0, sigma)), clampToByte(random.normal(130.0, sigma)),
                clampToByte(random.normal(140.0, sigma))}});
  }
  return out;
}

// ---------------------------------------------------------------------------

TEST(HistogramModel, Defaults) {
  const HistogramModel h;
  EXPECT_EQ(h.bins(), (std::array<uint16_t, 3>{64, 64, 64}));
  EXPECT_EQ(h.smoothing(), HistogramSmoothing::kBinomial);
  EXPECT_EQ(h.binCount(), 262144U);  // 64^3
  EXPECT_EQ(h.total(), 0U);
  EXPECT_TRUE(h.isSparse());
  EXPECT_EQ(h.occupiedBins(), 0U);
  // Empty: every probability 0, probabilities() all zero.
  EXPECT_EQ(h.probability(rgb(1, 2, 3)), 0.0);
  std::vector<float> p;
  h.probabilities(p);
  ASSERT_EQ(p.size(), 262144U);
  EXPECT_EQ(sumOf(p), 0.0);
}

TEST(HistogramModel, ConstructorClampsBinCounts) {
  const HistogramModel h({0, 300, 64}, HistogramSmoothing::kNone);
  EXPECT_EQ(h.bins(), (std::array<uint16_t, 3>{1, 256, 64}));
}

TEST(HistogramModel, BinOfMapping) {
  const HistogramModel h;  // 64 bins: 4 channel values a bin, bin = v * 64 / 256 = v / 4
  EXPECT_EQ(h.binOf(0, 0), 0U);
  EXPECT_EQ(h.binOf(0, 3), 0U);     // 3 * 64 / 256 = 0.75 -> 0
  EXPECT_EQ(h.binOf(1, 4), 1U);     // 4 * 64 / 256 = 1
  EXPECT_EQ(h.binOf(2, 131), 32U);  // 131 / 4 = 32.75 -> 32
  EXPECT_EQ(h.binOf(2, 255), 63U);  // 255 / 4 = 63.75 -> 63
  // binIndex: channel 0 slowest: (b0 * 64 + b1) * 64 + b2.
  EXPECT_EQ(h.binIndex(1, 0, 0), 4096U);
  EXPECT_EQ(h.binIndex(0, 1, 0), 64U);
  EXPECT_EQ(h.binIndex(0, 0, 1), 1U);
  EXPECT_EQ(h.binIndex(rgb(255, 255, 255)), h.binCount() - 1);
  // {4,8,255} -> bins {1,2,63} -> 4096 + 128 + 63 = 4287
  EXPECT_EQ(h.binIndex(rgb(4, 8, 255)), 4287U);

  // Bin counts that do not divide 256: 3 bins -> v * 3 / 256.
  const HistogramModel odd({3, 5, 256}, HistogramSmoothing::kNone);
  EXPECT_EQ(odd.binOf(0, 85), 0U);   // 255 / 256 -> 0
  EXPECT_EQ(odd.binOf(0, 86), 1U);   // 258 / 256 -> 1
  EXPECT_EQ(odd.binOf(0, 255), 2U);  // 765 / 256 -> 2
  EXPECT_EQ(odd.binOf(1, 255), 4U);  // 1275 / 256 -> 4
  EXPECT_EQ(odd.binOf(2, 200), 200U);
  for (int v = 0; v <= 255; ++v) {
    for (int ch = 0; ch < 3; ++ch) {
      ASSERT_LT(odd.binOf(ch, static_cast<uint8_t>(v)), odd.bins()[static_cast<size_t>(ch)]);
    }
  }
}

TEST(HistogramModel, BinVolumeAndDensity) {
  const HistogramModel h;  // 4 x 4 x 4 channel units a bin
  EXPECT_DOUBLE_EQ(h.binVolume(), 64.0);
  const HistogramModel mixed({16, 32, 64}, HistogramSmoothing::kNone);
  EXPECT_DOUBLE_EQ(mixed.binVolume(), 16.0 * 8.0 * 4.0);  // 512

  // One sample, unsmoothed: probability 1 in its bin, density 1 / 64.
  HistogramModel one({64, 64, 64}, HistogramSmoothing::kNone);
  one.add(rgb(10, 20, 30));
  EXPECT_DOUBLE_EQ(one.density(rgb(11, 22, 31)), 1.0 / 64.0);

  HistogramModel smoothed;
  smoothed.add(spreadSamples(5, 300));
  for (const Color3& c : {rgb(0, 0, 0), rgb(128, 7, 250), rgb(255, 255, 255)}) {
    EXPECT_DOUBLE_EQ(smoothed.density(c), smoothed.probability(c) / 64.0);
  }
}

TEST(HistogramModel, UnsmoothedProbabilityIsCountOverTotal) {
  HistogramModel h({64, 64, 64}, HistogramSmoothing::kNone);
  // Three samples in bin {25,12,3} (values 100..103, 48..51, 12..15), one in bin {0,0,0}.
  h.add(rgb(100, 48, 12));
  h.add(rgb(103, 51, 15));
  h.add(rgb(101, 50, 13));
  h.add(rgb(0, 0, 0));
  EXPECT_EQ(h.total(), 4U);
  EXPECT_EQ(h.count(h.binIndex(25, 12, 3)), 3U);
  EXPECT_EQ(h.count(0), 1U);
  // Eq. 4: 3 / 4 and 1 / 4; an empty bin, even a neighbour, is 0.
  EXPECT_DOUBLE_EQ(h.probability(rgb(102, 49, 14)), 0.75);
  EXPECT_DOUBLE_EQ(h.probability(rgb(3, 3, 3)), 0.25);
  EXPECT_DOUBLE_EQ(h.probability(rgb(104, 48, 12)), 0.0);
  std::vector<float> p;
  h.probabilities(p);
  EXPECT_FLOAT_EQ(p[h.binIndex(25, 12, 3)], 0.75F);
  EXPECT_FLOAT_EQ(p[0], 0.25F);
  EXPECT_NEAR(sumOf(p), 1.0, 1e-6);
}

TEST(HistogramModel, ProbabilitiesSumToOne) {
  const std::vector<Color3> samples = spreadSamples(11, 2000);
  for (HistogramSmoothing s : {HistogramSmoothing::kNone, HistogramSmoothing::kBinomial}) {
    for (std::array<uint16_t, 3> bins :
         {HistogramModel::kDefaultBins, std::array<uint16_t, 3>{16, 8, 4},
          std::array<uint16_t, 3>{1, 3, 256}}) {
      SCOPED_TRACE(::testing::Message() << "smoothing " << static_cast<int>(s) << " bins "
                                        << bins[0] << "x" << bins[1] << "x" << bins[2]);
      HistogramModel h(bins, s);
      h.add(samples);
      std::vector<float> p;
      h.probabilities(p);
      ASSERT_EQ(p.size(), h.binCount());
      EXPECT_NEAR(sumOf(p), 1.0, 1e-5);
      EXPECT_TRUE(std::all_of(p.begin(), p.end(), [](float x) { return x >= 0.0F; }));
    }
  }
}

TEST(HistogramModel, ProbabilitiesSumToOneForSamplesOnlyAtEdges) {
  // All mass in bin 0 and the last bin of each channel: half the smoothing kernel of each
  // axis would fall outside, and the normaliser must account for it.
  for (HistogramSmoothing s : {HistogramSmoothing::kNone, HistogramSmoothing::kBinomial}) {
    HistogramModel h(HistogramModel::kDefaultBins, s);
    h.add(rgb(0, 0, 0));
    h.add(rgb(255, 255, 255));
    h.add(rgb(0, 255, 3));
    h.add(rgb(254, 128, 0));
    std::vector<float> p;
    h.probabilities(p);
    EXPECT_NEAR(sumOf(p), 1.0, 1e-6) << static_cast<int>(s);
  }
}

TEST(HistogramModel, SmoothedSingleSampleInterior) {
  HistogramModel h;           // 64 bins, binomial [1 2 1] / 4 per axis
  h.add(rgb(128, 128, 128));  // bin {32,32,32}, far from every edge: kept mass 1
  // Centre: 0.5^3 = 0.125
  EXPECT_DOUBLE_EQ(h.probability(rgb(128, 128, 128)), 0.125);
  EXPECT_DOUBLE_EQ(h.probability(rgb(131, 130, 129)), 0.125);  // same bin
  // Face neighbour (one axis off): 0.25 * 0.5 * 0.5 = 0.0625
  EXPECT_DOUBLE_EQ(h.probability(rgb(132, 128, 128)), 0.0625);
  EXPECT_DOUBLE_EQ(h.probability(rgb(128, 124, 128)), 0.0625);
  // Edge neighbour (two axes off): 0.25 * 0.25 * 0.5 = 0.03125
  EXPECT_DOUBLE_EQ(h.probability(rgb(132, 124, 128)), 0.03125);
  // Corner neighbour: 0.25^3 = 0.015625
  EXPECT_DOUBLE_EQ(h.probability(rgb(124, 132, 124)), 0.015625);
  // Two bins away: outside the kernel.
  EXPECT_DOUBLE_EQ(h.probability(rgb(136, 128, 128)), 0.0);
  // Whole kernel: 0.125 + 6 * 0.0625 + 12 * 0.03125 + 8 * 0.015625 = 1
  std::vector<float> p;
  h.probabilities(p);
  EXPECT_FLOAT_EQ(p[h.binIndex(32, 32, 32)], 0.125F);
  EXPECT_FLOAT_EQ(p[h.binIndex(33, 32, 32)], 0.0625F);
  EXPECT_FLOAT_EQ(p[h.binIndex(31, 31, 32)], 0.03125F);
  EXPECT_FLOAT_EQ(p[h.binIndex(33, 31, 33)], 0.015625F);
  EXPECT_EQ(std::count_if(p.begin(), p.end(), [](float x) { return x > 0.0F; }), 27);
  EXPECT_NEAR(sumOf(p), 1.0, 1e-6);
}

TEST(HistogramModel, SmoothedSingleSampleAtCornerIsRenormalised) {
  HistogramModel h;
  h.add(rgb(0, 1, 3));  // bin {0,0,0}
  // On each axis the tap at -1 falls outside: kept 0.75 per axis, 0.75^3 = 27/64 in all.
  // Centre: 0.125 / (27/64) = 8/27
  EXPECT_DOUBLE_EQ(h.probability(rgb(0, 0, 0)), 8.0 / 27.0);
  // Face neighbour {1,0,0}: 0.0625 / (27/64) = 4/27
  EXPECT_DOUBLE_EQ(h.probability(rgb(4, 0, 0)), 4.0 / 27.0);
  // Edge neighbour {1,1,0}: 0.03125 / (27/64) = 2/27
  EXPECT_DOUBLE_EQ(h.probability(rgb(4, 4, 0)), 2.0 / 27.0);
  // Corner neighbour {1,1,1}: 0.015625 / (27/64) = 1/27
  EXPECT_DOUBLE_EQ(h.probability(rgb(7, 7, 7)), 1.0 / 27.0);
  // 8/27 + 3 * 4/27 + 3 * 2/27 + 1/27 = 27/27
  std::vector<float> p;
  h.probabilities(p);
  EXPECT_FLOAT_EQ(p[0], static_cast<float>(8.0 / 27.0));
  EXPECT_NEAR(sumOf(p), 1.0, 1e-6);
}

TEST(HistogramModel, SmoothedSingleSampleAtLastBinOfOneChannel) {
  HistogramModel h;
  h.add(rgb(255, 128, 128));  // bin {63,32,32}: only channel 0 loses its +1 tap
  // Kept 0.75 * 1 * 1. Centre 0.125 / 0.75 = 1/6; face neighbour {62,32,32}: 0.0625 / 0.75
  // = 1/12; neighbour {63,33,32}: also 0.0625 / 0.75 = 1/12.
  EXPECT_DOUBLE_EQ(h.probability(rgb(252, 128, 128)), 1.0 / 6.0);
  EXPECT_DOUBLE_EQ(h.probability(rgb(248, 128, 128)), 1.0 / 12.0);
  EXPECT_DOUBLE_EQ(h.probability(rgb(255, 132, 128)), 1.0 / 12.0);
  // {62,33,31}: 0.25^3 / 0.75 = 1/48
  EXPECT_DOUBLE_EQ(h.probability(rgb(248, 132, 124)), 1.0 / 48.0);
}

TEST(HistogramModel, SmoothedSingleBinHistogram) {
  // One bin a channel: only the centre tap survives (0.5^3 of the mass), renormalised to 1.
  HistogramModel h({1, 1, 1}, HistogramSmoothing::kBinomial);
  h.add(rgb(7, 200, 33));
  h.add(rgb(250, 0, 90));
  EXPECT_DOUBLE_EQ(h.probability(rgb(0, 0, 0)), 1.0);
  std::vector<float> p;
  h.probabilities(p);
  ASSERT_EQ(p.size(), 1U);
  EXPECT_FLOAT_EQ(p[0], 1.0F);
}

TEST(HistogramModel, ProbabilityAgreesWithProbabilitiesForEveryBin) {
  for (HistogramSmoothing s : {HistogramSmoothing::kBinomial, HistogramSmoothing::kNone}) {
    for (std::array<uint16_t, 3> bins :
         {HistogramModel::kDefaultBins, std::array<uint16_t, 3>{16, 8, 4},
          std::array<uint16_t, 3>{3, 5, 7}}) {
      SCOPED_TRACE(::testing::Message() << "smoothing " << static_cast<int>(s) << " bins "
                                        << bins[0] << "x" << bins[1] << "x" << bins[2]);
      HistogramModel h(bins, s);
      h.add(spreadSamples(3, 1500));
      h.add(regionSamples(4, 1500, 6.0));  // a dense cluster too, for large counts
      std::vector<float> p;
      h.probabilities(p);
      int mismatches = 0;
      for (uint32_t b0 = 0; b0 < bins[0]; ++b0) {
        for (uint32_t b1 = 0; b1 < bins[1]; ++b1) {
          for (uint32_t b2 = 0; b2 < bins[2]; ++b2) {
            const Color3 c = colorOfBin(h, b0, b1, b2);
            const uint32_t index = h.binIndex(b0, b1, b2);
            ASSERT_EQ(h.binIndex(c), index);
            const double expected = h.probability(c);
            // probabilities() accumulates up to 27 float terms: relative error ~27 * 2^-24.
            if (std::abs(p[index] - expected) > 4e-6 * expected + 1e-12 && ++mismatches <= 5) {
              ADD_FAILURE() << "bin " << b0 << "," << b1 << "," << b2 << ": probabilities() "
                            << p[index] << " vs probability() " << expected;
            }
          }
        }
      }
      EXPECT_EQ(mismatches, 0);
    }
  }
}

TEST(HistogramModel, BatchAddEqualsOneByOne) {
  const std::vector<Color3> samples = spreadSamples(21, 3000);
  const std::span<const Color3> all(samples);
  for (std::array<uint16_t, 3> bins :
       {HistogramModel::kDefaultBins, std::array<uint16_t, 3>{8, 8, 8}}) {
    HistogramModel one(bins);
    for (const Color3& c : samples)
      one.add(c);
    // Batches of mixed sizes, so merges into existing bins (and, for 8^3, into a dense
    // histogram) are covered.
    HistogramModel batch(bins);
    batch.add(all.first(1));
    batch.add(all.subspan(1, 99));
    batch.add(all.subspan(100, 0));
    batch.add(all.subspan(100, 1400));
    batch.add(all.subspan(1500));
    EXPECT_EQ(batch.total(), one.total());
    EXPECT_EQ(batch.isSparse(), one.isSparse());
    EXPECT_EQ(batch.occupiedBins(), one.occupiedBins());
    EXPECT_EQ(binsOf(batch), binsOf(one));
    std::vector<float> pb;
    std::vector<float> po;
    batch.probabilities(pb);
    one.probabilities(po);
    EXPECT_EQ(pb, po);
    EXPECT_DOUBLE_EQ(batch.probability(rgb(100, 100, 100)), one.probability(rgb(100, 100, 100)));
  }
}

TEST(HistogramModel, CountsAndForEachBinMatchReference) {
  const std::vector<Color3> samples = regionSamples(8, 4000, 10.0);
  HistogramModel h;
  h.add(samples);
  std::map<uint32_t, uint32_t> reference;
  for (const Color3& c : samples) {
    // Independent bin computation: (r/4 * 64 + g/4) * 64 + b/4.
    ++reference[(static_cast<uint32_t>(c[0] / 4) * 64 + c[1] / 4) * 64 + c[2] / 4];
  }
  std::vector<Bin> expected;
  for (const auto& [index, count] : reference)
    expected.push_back(Bin{index, count});
  EXPECT_EQ(binsOf(h), expected);
  EXPECT_EQ(h.occupiedBins(), reference.size());
  EXPECT_EQ(h.total(), samples.size());
  for (const auto& [index, count] : reference)
    EXPECT_EQ(h.count(index), count);
  EXPECT_EQ(h.count(0), 0U);
}

TEST(HistogramModel, SparseSwitchesToDenseWhenSmaller) {
  // 4^3 = 64 bins: dense is 64 * 4 = 256 bytes, a sparse pair 8 bytes, so the switch is at
  // 8 * occupied > 4 * 64, i.e. the 33rd occupied bin. Bin b of a channel is values 64b..
  HistogramModel h({4, 4, 4}, HistogramSmoothing::kNone);
  const size_t header = h.storageBytes();  // no bins yet
  std::map<uint32_t, uint32_t> reference;
  for (uint32_t i = 0; i < 64; ++i) {
    const uint32_t b0 = i / 16;
    const uint32_t b1 = (i / 4) % 4;
    const uint32_t b2 = i % 4;
    // Add bin i (i + 1) times, alternating between two colours inside the bin.
    for (uint32_t k = 0; k <= i; ++k) {
      const Color3 c = rgb(static_cast<int>(b0 * 64 + (k % 2) * 63), static_cast<int>(b1 * 64),
                           static_cast<int>(b2 * 64 + k % 3));
      ASSERT_EQ(h.binIndex(c), i);
      h.add(c);
      ++reference[i];
    }
    const size_t occupied = i + 1;
    ASSERT_EQ(h.occupiedBins(), occupied);
    if (occupied <= 32) {
      EXPECT_TRUE(h.isSparse()) << occupied;
      EXPECT_EQ(h.storageBytes(), header + occupied * sizeof(Bin)) << occupied;
    } else {
      EXPECT_FALSE(h.isSparse()) << occupied;
      EXPECT_EQ(h.storageBytes(), header + 64 * sizeof(uint32_t)) << occupied;
    }
    // Stays correct across the switch.
    std::vector<Bin> expected;
    for (const auto& [index, count] : reference)
      expected.push_back(Bin{index, count});
    ASSERT_EQ(binsOf(h), expected) << occupied;
    for (const auto& [index, count] : reference)
      ASSERT_EQ(h.count(index), count);
  }
  // Totals: 1 + 2 + ... + 64 = 2080. Bin 63 holds 64: 64 / 2080.
  EXPECT_EQ(h.total(), 2080U);
  EXPECT_DOUBLE_EQ(h.probability(rgb(255, 255, 255)), 64.0 / 2080.0);
  std::vector<float> p;
  h.probabilities(p);
  EXPECT_NEAR(sumOf(p), 1.0, 1e-6);
  // Dense histograms keep accepting samples, singly and in batches.
  h.add(rgb(0, 0, 0));
  const std::vector<Color3> more{rgb(0, 0, 0), rgb(255, 255, 255)};
  h.add(more);
  EXPECT_EQ(h.count(0), 3U);    // 1 + 1 + 1
  EXPECT_EQ(h.count(63), 65U);  // 64 + 1
  EXPECT_EQ(h.total(), 2083U);
}

TEST(HistogramModel, BatchAddCanSwitchToDense) {
  HistogramModel h({4, 4, 4}, HistogramSmoothing::kBinomial);
  std::vector<Color3> batch;
  for (int i = 0; i < 40; ++i)
    batch.push_back(rgb(i / 16 * 64, i / 4 % 4 * 64, i % 4 * 64));
  h.add(std::span<const Color3>(batch).first(32));
  EXPECT_TRUE(h.isSparse());  // 32 * 8 = 256 = dense size: not smaller yet
  h.add(std::span<const Color3>(batch).subspan(32));
  EXPECT_FALSE(h.isSparse());  // 40 * 8 = 320 > 256
  EXPECT_EQ(h.occupiedBins(), 40U);
  for (uint32_t i = 0; i < 64; ++i)
    EXPECT_EQ(h.count(i), i < 40 ? 1U : 0U) << i;
  std::vector<float> p;
  h.probabilities(p);
  EXPECT_NEAR(sumOf(p), 1.0, 1e-6);
}

TEST(HistogramModel, StorageOfOneTypicalRegionIsSmall) {
  // 5000 pixels of one region, sigma 6 per channel (1.5 bins of 4 values): a few hundred
  // occupied bins, 8 bytes each, far below the 1 MiB dense array and the 64 KiB budget.
  HistogramModel h;
  h.add(regionSamples(2024, 5000, 6.0));
  EXPECT_EQ(h.total(), 5000U);
  EXPECT_TRUE(h.isSparse());
  EXPECT_LE(h.storageBytes(), 64U * 1024U);
  EXPECT_EQ(h.storageBytes(), HistogramModel().storageBytes() + h.occupiedBins() * sizeof(Bin));
}

TEST(HistogramModel, FromBinsRebuildsHistogram) {
  const std::vector<Bin> stored{{5, 2}, {100, 3}, {262143, 1}};
  auto result =
      HistogramModel::fromBins(HistogramModel::kDefaultBins, HistogramSmoothing::kNone, stored);
  ASSERT_TRUE(result.ok()) << result.error();
  const HistogramModel& h = result.value();
  EXPECT_EQ(h.total(), 6U);
  EXPECT_EQ(binsOf(h), stored);
  EXPECT_EQ(h.count(100), 3U);
  // Bin 100 = {0,1,36}: values {0,4,144}; unsmoothed 3 / 6.
  EXPECT_DOUBLE_EQ(h.probability(rgb(0, 4, 144)), 0.5);

  // Empty is fine too.
  auto empty = HistogramModel::fromBins({8, 8, 8}, HistogramSmoothing::kBinomial, {});
  ASSERT_TRUE(empty.ok()) << empty.error();
  EXPECT_EQ(empty.value().total(), 0U);
}

TEST(HistogramModel, FromBinsRoundTripOfLearntHistogram) {
  HistogramModel learnt;
  learnt.add(regionSamples(31, 5000, 8.0));
  const std::vector<Bin> stored = binsOf(learnt);
  auto result = HistogramModel::fromBins(learnt.bins(), learnt.smoothing(), stored);
  ASSERT_TRUE(result.ok()) << result.error();
  const HistogramModel& rebuilt = result.value();
  EXPECT_EQ(rebuilt.total(), learnt.total());
  EXPECT_EQ(binsOf(rebuilt), stored);
  std::vector<float> pl;
  std::vector<float> pr;
  learnt.probabilities(pl);
  rebuilt.probabilities(pr);
  EXPECT_EQ(pl, pr);
  EXPECT_DOUBLE_EQ(rebuilt.probability(rgb(120, 130, 140)), learnt.probability(rgb(120, 130, 140)));
}

TEST(HistogramModel, FromBinsKeepsTheSmallerRepresentation) {
  // A histogram learnt past the sparse/dense switch is dense; rebuilt from the same bins
  // it should be too, and occupy the same storage ("stored sparsely while that is
  // smaller than a dense array").
  HistogramModel learnt({4, 4, 4}, HistogramSmoothing::kNone);
  for (int i = 0; i < 40; ++i)
    learnt.add(rgb(i / 16 * 64, i / 4 % 4 * 64, i % 4 * 64));
  ASSERT_FALSE(learnt.isSparse());
  const std::vector<Bin> stored = binsOf(learnt);
  auto result = HistogramModel::fromBins(learnt.bins(), learnt.smoothing(), stored);
  ASSERT_TRUE(result.ok()) << result.error();
  EXPECT_EQ(binsOf(result.value()), stored);
  EXPECT_EQ(result.value().isSparse(), learnt.isSparse());
  EXPECT_EQ(result.value().storageBytes(), learnt.storageBytes());
}

TEST(HistogramModel, FromBinsRejectsBadBinCounts) {
  auto zero = HistogramModel::fromBins({0, 64, 64}, HistogramSmoothing::kNone, {});
  ASSERT_FALSE(zero.ok());
  EXPECT_THAT(zero.error(), HasSubstr("bins[0] = 0"));
  EXPECT_THAT(zero.error(), HasSubstr("1..256"));

  auto big = HistogramModel::fromBins({64, 64, 257}, HistogramSmoothing::kNone, {});
  ASSERT_FALSE(big.ok());
  EXPECT_THAT(big.error(), HasSubstr("bins[2] = 257"));

  auto smoothing = HistogramModel::fromBins({64, 64, 64}, static_cast<HistogramSmoothing>(2), {});
  ASSERT_FALSE(smoothing.ok());
  EXPECT_THAT(smoothing.error(), HasSubstr("smoothing 2"));

  // Edges of the valid range are accepted.
  EXPECT_TRUE(HistogramModel::fromBins({1, 256, 1}, HistogramSmoothing::kNone, {}).ok());
}

TEST(HistogramModel, FromBinsRejectsBadIndexOrderAndCount) {
  const std::array<uint16_t, 3> bins{8, 8, 8};  // 512 bins: indices 0..511
  const HistogramSmoothing s = HistogramSmoothing::kBinomial;

  const std::vector<Bin> out_of_range{{3, 1}, {512, 1}};
  auto a = HistogramModel::fromBins(bins, s, out_of_range);
  ASSERT_FALSE(a.ok());
  EXPECT_THAT(a.error(), HasSubstr("bin 1"));
  EXPECT_THAT(a.error(), HasSubstr("512"));
  EXPECT_TRUE(HistogramModel::fromBins(bins, s, std::vector<Bin>{{511, 1}}).ok());

  const std::vector<Bin> unsorted{{10, 1}, {20, 1}, {15, 1}};
  auto b = HistogramModel::fromBins(bins, s, unsorted);
  ASSERT_FALSE(b.ok());
  EXPECT_THAT(b.error(), HasSubstr("bin 2"));
  EXPECT_THAT(b.error(), HasSubstr("increasing order"));

  const std::vector<Bin> duplicate{{10, 1}, {10, 2}};
  auto c = HistogramModel::fromBins(bins, s, duplicate);
  ASSERT_FALSE(c.ok());
  EXPECT_THAT(c.error(), HasSubstr("bin 1"));
  EXPECT_THAT(c.error(), HasSubstr("increasing order"));

  const std::vector<Bin> zero_count{{0, 4}, {7, 0}};
  auto d = HistogramModel::fromBins(bins, s, zero_count);
  ASSERT_FALSE(d.ok());
  EXPECT_THAT(d.error(), HasSubstr("bin 1"));
  EXPECT_THAT(d.error(), HasSubstr("zero count"));
}

}  // namespace
}  // namespace autochroma::vision
