// The scheduler under a modelled serial line (ThrottledLink) at 57600 and
// 921600 baud, on a manual clock: it never blocks, heartbeats keep 1 Hz under
// a flood, bulk goes first when queues are full, control jumps the queue, the
// sequence numbers of what is sent have no gaps, and utilisation is the bytes
// on the line over its capacity.
#include "telemetry/scheduler.hpp"

#include <gtest/gtest.h>

#include <chrono>

#include "linux/throttled_link.hpp"
#include "telemetry/streamer.hpp"
#include "telemetry_test_support.hpp"

namespace autochroma::telemetry {
namespace {

using hal::linux_links::ThrottledLink;

std::vector<uint8_t> noise(size_t n, uint32_t seed) {
  std::vector<uint8_t> out(n);
  for (uint8_t& b : out) {
    seed = seed * 1664525u + 1013904223u;
    b = static_cast<uint8_t>(seed >> 24);
  }
  return out;
}

ImageThumbnail bigThumbnail(uint32_t seed) {
  ImageThumbnail t;
  t.set_kind(ImageThumbnail::SEGMENTED);
  t.set_width(80);
  t.set_height(60);
  const auto bytes = noise(3000, seed);
  t.set_data(std::string(bytes.begin(), bytes.end()));
  return t;
}

class SchedulerAtBaud : public ::testing::TestWithParam<int> {};

TEST_P(SchedulerAtBaud, UnderAFloodHeartbeatsKeepTheirRateAndBulkGivesWay) {
  const int baud = GetParam();
  hal::ManualClock clock;
  testing::CaptureLink sink;
  ThrottledLink line(sink, baud, clock, SchedulerConfig::lineBufferBytes(baud));
  TelemetryConfig config;
  config.scheduler = SchedulerConfig::forBaud(baud);
  Telemetry robot(line, clock, config);
  constexpr int kSteps = 2000;  // 20 s at 100 Hz
  const auto wall0 = std::chrono::steady_clock::now();
  for (int step = 0; step < kSteps; ++step) {
    // Far more than either line carries: 100 pictures a second, 300 kB/s.
    robot.publishThumbnail(bigThumbnail(static_cast<uint32_t>(step)));
    if (robot.due(TrafficKind::kStatus)) {
      Status s;
      s.set_state_path("Learning > LearningColor > Moving");
      robot.publishStatus(s);
    }
    if (robot.due(TrafficKind::kPose)) {
      Pose p;
      p.set_x_m(step);
      robot.publishPose(p);
    }
    if (step % 250 == 0) robot.publishTransition(Transition());
    robot.poll();
    clock.advanceUs(10'000);
  }
  const double wall_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  EXPECT_LT(wall_s, 5.0) << "2000 polls should take milliseconds; something waited";

  testing::Station station;
  station.feed(sink.bytes());
  EXPECT_EQ(station.parser().stats().crc_errors, 0U);
  EXPECT_EQ(station.parser().stats().frames_lost, 0U);  // drops leave no sequence gaps
  const size_t heartbeats = station.messages<link::Heartbeat>().size();
  EXPECT_GE(heartbeats, 19U);
  EXPECT_LE(heartbeats, 21U);

  const SchedulerStats s = robot.stats().scheduler;
  EXPECT_EQ(s.of(TrafficKind::kHeartbeat).dropped, 0U);
  EXPECT_EQ(s.of(TrafficKind::kTransition).dropped, 0U);
  EXPECT_EQ(s.of(TrafficKind::kTransition).sent, 8U);
  EXPECT_EQ(s.of(TrafficKind::kStatus).dropped, 0U);
  EXPECT_GE(s.of(TrafficKind::kStatus).sent, 38U);  // 2 Hz for 20 s, all but the last
  EXPECT_GE(s.of(TrafficKind::kPose).sent, 95U);    // 5 Hz
  const KindStats& bulk = s.of(TrafficKind::kThumbnail);
  EXPECT_GT(bulk.superseded + bulk.dropped, 1000U);
  // Pictures stay within their share of the line (plus one in flight).
  const double capacity = baud / 10.0 * 20.0;
  EXPECT_LE(static_cast<double>(bulk.bytes), 0.25 * capacity + 4000) << bulk.bytes;
  EXPECT_EQ(s.bytes_sent, sink.bytes().size());
  EXPECT_LE(static_cast<double>(s.bytes_sent), capacity + 64);
}

TEST_P(SchedulerAtBaud, UtilisationIsBytesOverCapacity) {
  const int baud = GetParam();
  hal::ManualClock clock;
  testing::CaptureLink sink;
  ThrottledLink line(sink, baud, clock, SchedulerConfig::lineBufferBytes(baud));
  link::Sender sender(1, 1);
  Scheduler scheduler(line, sender, SchedulerConfig::forBaud(baud));
  const double bytes_per_s = baud / 10.0;
  // Saturated: 2 transitions a millisecond, more than either line carries.
  for (int ms = 0; ms <= 3000; ++ms) {
    for (int k = 0; k < 2; ++k)
      scheduler.enqueueEnvelope(TrafficKind::kTransition, noise(100, static_cast<uint32_t>(ms)));
    scheduler.poll(clock.nowUs());
    clock.advanceUs(1000);
  }
  const SchedulerStats& s = scheduler.stats();
  // Bytes count when the link takes them, so a window may also hold what
  // still sits in the line's buffer: at most one buffer over capacity.
  const double buffer_share =
      static_cast<double>(SchedulerConfig::lineBufferBytes(baud)) / bytes_per_s;
  EXPECT_GT(s.utilisation, 0.95);
  EXPECT_LE(s.utilisation, 1.0 + buffer_share);
  EXPECT_GT(s.mean_utilisation, 0.95);
  EXPECT_LE(s.mean_utilisation, 1.0 + buffer_share / 3);
  EXPECT_NEAR(s.mean_utilisation, static_cast<double>(s.bytes_sent) / (bytes_per_s * 3.0), 1e-9);
  EXPECT_EQ(s.bytes_sent, line.counts().accepted);

  // Light: one 20-byte frame a second is 20 / capacity.
  hal::ManualClock clock2;
  testing::CaptureLink sink2;
  ThrottledLink line2(sink2, baud, clock2, SchedulerConfig::lineBufferBytes(baud));
  link::Sender sender2(1, 1);
  Scheduler light(line2, sender2, SchedulerConfig::forBaud(baud));
  for (int second = 0; second < 5; ++second) {
    light.enqueueMessage(TrafficKind::kHeartbeat, link::Heartbeat{}, link::Sender::Signing::kNever);
    for (int ms = 0; ms < 1000; ms += 10) {
      light.poll(clock2.nowUs());
      clock2.advanceUs(10'000);
    }
  }
  light.poll(clock2.nowUs());
  const double frame = static_cast<double>(sink2.bytes().size()) / 5.0;
  EXPECT_NEAR(light.stats().mean_utilisation, frame / bytes_per_s, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Baud, SchedulerAtBaud, ::testing::Values(57600, 921600));

TEST(Scheduler, WhenFullBulkIsDroppedFirstThenTheLowestPriority) {
  testing::CaptureLink sink;
  sink.refuse = true;  // the link is down: everything waits
  link::Sender sender(1, 1);
  SchedulerConfig config;
  config.max_queued_bytes = 2000;
  Scheduler scheduler(sink, sender, config);
  const auto small = noise(200, 1);  // about 222 bytes on the wire
  scheduler.enqueueEnvelope(TrafficKind::kThumbnail, small);
  scheduler.enqueueEnvelope(TrafficKind::kFreeSpaceMap, small);
  scheduler.enqueueEnvelope(TrafficKind::kColorModel, small);
  scheduler.enqueueEnvelope(TrafficKind::kPose, small);
  for (int i = 0; i < 6; ++i)
    scheduler.enqueueEnvelope(TrafficKind::kTransition, small);
  const SchedulerStats& s = scheduler.stats();
  EXPECT_EQ(s.of(TrafficKind::kThumbnail).dropped, 1U);
  EXPECT_EQ(s.of(TrafficKind::kFreeSpaceMap).dropped, 1U);
  EXPECT_EQ(s.of(TrafficKind::kColorModel).dropped, 1U);
  EXPECT_EQ(s.of(TrafficKind::kTransition).dropped, 0U);
  EXPECT_LE(scheduler.queuedBytes(), 2000U);
  // A newcomer that everything queued outranks is the one dropped.
  scheduler.enqueueEnvelope(TrafficKind::kThumbnail, small);
  EXPECT_EQ(s.of(TrafficKind::kThumbnail).dropped, 2U);
  EXPECT_EQ(s.of(TrafficKind::kTransition).dropped, 0U);
  scheduler.poll(0);  // refuses nothing of its own: returns at once
  EXPECT_EQ(s.bytes_sent, 0U);
  sink.refuse = false;
  scheduler.poll(1);
  EXPECT_TRUE(scheduler.idle());
  testing::Station station;
  station.feed(sink.bytes());
  EXPECT_EQ(station.parser().stats().frames_lost, 0U);
  EXPECT_EQ(station.reassembler().stats().completed, 7U);
}

TEST(Scheduler, ControlOvertakesTheChunksOfALargeModel) {
  hal::ManualClock clock;
  testing::CaptureLink sink;
  ThrottledLink line(sink, 57600, clock);
  link::Sender sender(1, 1);
  Scheduler scheduler(line, sender, SchedulerConfig::forBaud(57600));
  scheduler.enqueueEnvelope(TrafficKind::kColorModel, noise(118 * 20, 3));  // 20 chunks
  scheduler.poll(clock.nowUs());
  clock.advanceUs(50'000);
  scheduler.enqueueMessage(TrafficKind::kCommandAck, link::CommandAck{.command = 31012},
                           link::Sender::Signing::kNever);
  while (!scheduler.idle()) {
    clock.advanceUs(10'000);
    scheduler.poll(clock.nowUs());
  }
  testing::Station station;
  station.feed(sink.bytes());
  ASSERT_EQ(station.frames.size(), 21U);
  size_t ack_at = 0;
  for (size_t i = 0; i < station.frames.size(); ++i)
    if (station.frames[i].view().msgid() == link::CommandAck::kId) ack_at = i;
  EXPECT_GT(ack_at, 0U);
  EXPECT_LT(ack_at, 5U) << "the ACK waited behind the model";
  EXPECT_EQ(station.reassembler().stats().completed, 1U);
}

TEST(Scheduler, AFrameTheLinkTakesInPartIsFinishedBeforeAnother) {
  testing::LoopbackPair pair(50);  // 50 bytes in flight at most
  link::Sender sender(1, 1);
  Scheduler scheduler(pair.robot(), sender, {});
  for (int i = 0; i < 10; ++i)
    scheduler.enqueueEnvelope(TrafficKind::kTransition, noise(300, static_cast<uint32_t>(i)));
  testing::Station station;
  for (int i = 0; i < 1000 && !scheduler.idle(); ++i) {
    scheduler.poll(i);
    station.drain(pair.station());
  }
  EXPECT_TRUE(scheduler.idle());
  EXPECT_EQ(station.parser().stats().crc_errors, 0U);
  EXPECT_EQ(station.parser().stats().bytes_discarded, 0U);
  EXPECT_EQ(station.reassembler().stats().completed, 10U);
}

}  // namespace
}  // namespace autochroma::telemetry
