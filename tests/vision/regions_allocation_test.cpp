// Replaces the global allocation functions with counting ones, to prove that
// RegionExtractor::extract() stops allocating once warmed up. A binary of its
// own so the replacement cannot disturb other suites.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include "support/counting_new.hpp"
#include "vision/regions.hpp"

namespace autochroma::vision {
namespace {

constexpr int kWidth = 208;
constexpr int kHeight = 160;

int64_t allocations() {
  return autochroma::testing::allocationCount();
}

LabelImage blobs(std::mt19937& rng, int count) {
  LabelImage image(kWidth, kHeight);
  std::fill(image.data().begin(), image.data().end(), kUnlabeled);
  std::uniform_int_distribution<int> xs(0, kWidth - 1);
  std::uniform_int_distribution<int> ys(0, kHeight - 1);
  std::uniform_int_distribution<int> sizes(1, 12);
  std::uniform_int_distribution<int> colors(0, 7);
  for (int i = 0; i < count; ++i) {
    const int x0 = xs(rng);
    const int y0 = ys(rng);
    const int w = sizes(rng);
    const int h = sizes(rng);
    const auto color = static_cast<Label>(colors(rng));
    for (int y = y0; y < std::min(kHeight, y0 + h); ++y) {
      for (int x = x0; x < std::min(kWidth, x0 + w); ++x)
        image.at(x, y) = color;
    }
  }
  return image;
}

// The worst case: with two colours every pixel is its own run and region.
LabelImage checkerboard() {
  LabelImage image(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x)
      image.at(x, y) = static_cast<Label>((x + y) % 2);
  }
  return image;
}

LabelImage filled(Label label) {
  LabelImage image(kWidth, kHeight);
  std::fill(image.data().begin(), image.data().end(), label);
  return image;
}

TEST(RegionAllocation, CounterSeesAllocations) {
  // Without this, a replacement the linker ignored would pass everything.
  // Direct calls, which unlike new-expressions the optimiser may not elide.
  const int64_t before = allocations();
  void* volatile p = ::operator new(16);
  ::operator delete(p);
  void* volatile q = ::operator new[](16, std::align_val_t{64});
  ::operator delete[](q, std::align_val_t{64});
  EXPECT_EQ(allocations() - before, 2);
}

TEST(RegionAllocation, FirstFrameAllocates) {
  const LabelImage image = filled(0);
  RegionExtractor extractor;
  const int64_t before = allocations();
  extractor.extract(image);
  EXPECT_GT(allocations(), before);
  EXPECT_EQ(extractor.all().size(), 1U);
}

TEST(RegionAllocation, NoAllocationAfterWarmUp) {
  // Every frame is built before counting starts; only extract() runs inside.
  std::mt19937 rng(7);
  std::vector<LabelImage> frames;
  frames.push_back(blobs(rng, 10));
  frames.push_back(blobs(rng, 200));  // many more regions than the warm-up frame
  frames.push_back(checkerboard());
  frames.push_back(blobs(rng, 3));  // and fewer again
  frames.push_back(filled(kUnlabeled));
  frames.push_back(filled(4));
  frames.push_back(blobs(rng, 60));
  const LabelImage warm_up = blobs(rng, 5);

  RegionExtractor extractor;
  extractor.extract(warm_up);
  ASSERT_FALSE(extractor.all().empty());

  std::vector<size_t> region_counts(frames.size(), 0);
  for (size_t i = 0; i < frames.size(); ++i) {
    const RegionOptions options{.min_area_px = i % 2 == 0 ? 1 : 4};
    const int64_t before = allocations();
    extractor.extract(frames[i], options);
    const int64_t made = allocations() - before;
    region_counts[i] = extractor.all().size();
    EXPECT_EQ(made, 0) << "frame " << i << " with " << region_counts[i] << " regions";
  }
  // The frames really exercised different loads.
  EXPECT_EQ(region_counts[2], static_cast<size_t>(kWidth * kHeight));
  EXPECT_EQ(region_counts[4], 0U);
  EXPECT_EQ(region_counts[5], 1U);
  EXPECT_GT(region_counts[1], region_counts[3]);
}

TEST(RegionAllocation, SmallerFramesReuseTheBuffers) {
  RegionExtractor extractor;
  extractor.extract(checkerboard());
  LabelImage small(50, 40);
  std::fill(small.data().begin(), small.data().end(), 2);
  small.at(10, 10) = 3;
  const int64_t before = allocations();
  extractor.extract(small);
  EXPECT_EQ(allocations() - before, 0);
  EXPECT_EQ(extractor.regions(3).size(), 1U);
}

}  // namespace
}  // namespace autochroma::vision
