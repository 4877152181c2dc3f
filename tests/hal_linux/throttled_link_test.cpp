#include "linux/throttled_link.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <vector>

#include "hal/clock.hpp"

namespace autochroma::hal::linux_links {
namespace {

// Takes up to `capacity` bytes per write (everything by default) and keeps them.
class SinkLink final : public hal::ByteLink {
 public:
  size_t write(std::span<const uint8_t> bytes) override {
    const size_t n = std::min(bytes.size(), capacity);
    received.insert(received.end(), bytes.begin(), bytes.begin() + static_cast<ptrdiff_t>(n));
    return n;
  }
  size_t read(std::span<uint8_t> /*buffer*/) override { return 0; }
  bool isOpen() const override { return true; }

  size_t capacity = std::numeric_limits<size_t>::max();
  std::vector<uint8_t> received;
};

const std::vector<uint8_t> kOffer(100, 0x55);

TEST(ThrottledLink, FirstWriteFillsTheFifo) {
  SinkLink sink;
  ManualClock clock;
  ThrottledLink line(sink, 57600, clock);
  EXPECT_EQ(line.write(kOffer), ThrottledLink::kDefaultFifoBytes);
  EXPECT_EQ(line.write(kOffer), 0U) << "no time has passed";
  EXPECT_EQ(sink.received.size(), ThrottledLink::kDefaultFifoBytes);
  EXPECT_DOUBLE_EQ(line.lineBytesPerSecond(), 5760.0);
}

TEST(ThrottledLink, At57600BaudTheLineSends5Point76BytesPerMillisecond) {
  SinkLink sink;
  ManualClock clock;
  ThrottledLink line(sink, 57600, clock);
  ASSERT_EQ(line.write(kOffer), 64U);
  // 57600 bit/s over 10 bits a byte is 5.76 bytes/ms; the fraction carries:
  // 5.76 -> 5 (0.76 left), 6.52 -> 6, 6.28 -> 6, 6.04 -> 6, 5.80 -> 5.
  const std::vector<size_t> expected{5, 6, 6, 6, 5};
  for (size_t accepted : expected) {
    clock.advanceUs(1000);
    EXPECT_EQ(line.write(kOffer), accepted) << "at " << clock.nowUs() << " us";
  }
}

TEST(ThrottledLink, ASaturatedSecondAt57600CarriesExactly5760Bytes) {
  SinkLink sink;
  ManualClock clock;
  ThrottledLink line(sink, 57600, clock);
  ASSERT_EQ(line.write(kOffer), 64U);
  for (int ms = 1; ms <= 1000; ++ms) {
    clock.advanceUs(1000);
    line.write(kOffer);
  }
  const ThrottleCounts& counts = line.counts();
  EXPECT_EQ(counts.accepted, 64U + 5760U);
  EXPECT_EQ(counts.offered, 1001U * kOffer.size());
  EXPECT_EQ(counts.refused, counts.offered - counts.accepted);
  EXPECT_EQ(line.queuedBytes(), 64U) << "the FIFO stays full";
  EXPECT_EQ(sink.received.size(), counts.accepted);
}

TEST(ThrottledLink, AnIdleLineBanksNoMoreThanItsFifo) {
  SinkLink sink;
  ManualClock clock;
  ThrottledLink line(sink, 57600, clock);
  ASSERT_EQ(line.write(kOffer), 64U);
  clock.advanceSeconds(3600.0);
  EXPECT_EQ(line.write(kOffer), 64U);
  EXPECT_EQ(line.queuedBytes(), 64U);
}

TEST(ThrottledLink, ASmallFifoWrittenEveryMillisecondIdlesAFastLine) {
  // 921600 baud drains 92.16 bytes/ms, but a 64-byte FIFO topped up once a
  // millisecond empties in 0.69 ms and the line waits: utilisation 64/92.16.
  SinkLink sink;
  ManualClock clock;
  ThrottledLink line(sink, 921600, clock);
  ASSERT_EQ(line.write(kOffer), 64U);
  for (int ms = 1; ms <= 1000; ++ms) {
    clock.advanceUs(1000);
    EXPECT_EQ(line.write(kOffer), 64U) << ms;
  }
  const double utilisation =
      static_cast<double>(line.counts().accepted - 64) / line.lineBytesPerSecond();
  EXPECT_NEAR(utilisation, 64.0 / 92.16, 1e-9);
}

TEST(ThrottledLink, CountsOnlyWhatTheInnerLinkTook) {
  SinkLink sink;
  sink.capacity = 10;
  ManualClock clock;
  ThrottledLink line(sink, 57600, clock);
  EXPECT_EQ(line.write(kOffer), 10U);
  EXPECT_EQ(line.queuedBytes(), 10U);
  EXPECT_EQ(line.counts().accepted, 10U);
  EXPECT_EQ(line.counts().refused, 90U);
}

TEST(ThrottledLink, PartialDrainLeavesTheRestQueued) {
  SinkLink sink;
  ManualClock clock;
  ThrottledLink line(sink, 57600, clock, 16);
  ASSERT_EQ(line.write(kOffer), 16U);
  clock.advanceUs(1000);  // 5 bytes out
  EXPECT_EQ(line.write({}), 0U);
  EXPECT_EQ(line.queuedBytes(), 11U);
  clock.advanceUs(10'000);  // far more than the 11 left: idle
  EXPECT_EQ(line.write({}), 0U);
  EXPECT_EQ(line.queuedBytes(), 0U);
}

}  // namespace
}  // namespace autochroma::hal::linux_links
