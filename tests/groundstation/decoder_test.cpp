// The decoding core on constructed frames: messages and reassembled envelopes
// into the VehicleState, loss from sequence gaps, CRC errors, and the lost
// link under an injected clock.
#include "groundstation/decoder.hpp"

#include <gtest/gtest.h>

#include "fake_robot.hpp"
#include "link/sender.hpp"
#include "link/tunnel_chunks.hpp"
#include "vision/wire/thumbnail.hpp"
#include "wire/mav_constants.hpp"
#include "wire/param_spec.hpp"

namespace autochroma::groundstation {
namespace {

using Robot = testing::FakeRobot;

void feed(TelemetryDecoder& d, const link::FrameBytes& f, int64_t now_us) {
  d.feed(f.bytes(), now_us);
}

TEST(Decoder, HeartbeatStatusTextAndAckFillTheState) {
  VehicleState state;
  TelemetryDecoder decoder(state);
  Robot robot;
  feed(decoder, robot.frame(link::Heartbeat{.type = 10, .custom_mode = 7, .system_status = 4}),
       1000);
  feed(decoder, robot.frame(link::StatusText{.severity = 4, .text = "low light"}), 2000);
  feed(decoder, robot.frame(link::CommandAck{.command = 31011, .result = 0}), 3000);
  ASSERT_TRUE(state.sysid);
  EXPECT_EQ(*state.sysid, 1);
  EXPECT_EQ(state.state_id, 7u);
  ASSERT_EQ(state.log.size(), 1u);
  EXPECT_EQ(state.log[0].text, "low light");
  EXPECT_EQ(state.log[0].severity, 4);
  ASSERT_TRUE(state.last_ack);
  EXPECT_EQ(state.last_ack->command, 31011);
  EXPECT_EQ(state.link.frames, 3u);
}

TEST(Decoder, ReassembledEnvelopesFillStatusColoursTransitionsPoseAndThumbnail) {
  VehicleState state;
  TelemetryDecoder decoder(state);
  Robot robot;
  int64_t t = 0;
  auto send = [&](const telemetry::Envelope& e) {
    for (const auto& f : robot.envelope(e))
      feed(decoder, f, t += 1000);
  };
  telemetry::Envelope status;
  status.mutable_status()->set_state_path("Learning > LearningColor > Collecting");
  status.mutable_status()->set_time_in_state_s(1.5);
  send(status);
  telemetry::Envelope digest;
  for (const char* n : {"pink", "yellow"})
    digest.mutable_color_map_digest()->add_color_names(n);
  send(digest);
  telemetry::Envelope model;
  model.mutable_color_model()->set_name("yellow");
  model.mutable_color_model()->set_type(models::GAUSSIAN);
  model.mutable_color_model()->set_samples(1234);
  model.mutable_color_model()->set_valid(true);
  send(model);
  telemetry::Envelope transition;
  transition.mutable_transition()->set_from_name("Moving");
  transition.mutable_transition()->set_to_name("Collecting");
  transition.mutable_transition()->set_to_path("Learning > LearningColor > Modelling > Collecting");
  send(transition);
  telemetry::Envelope pose;
  pose.mutable_pose()->set_x_m(1.25);
  send(pose);
  // A thumbnail spans several chunks.
  vision::LabelImage labels(320, 240);
  for (int y = 0; y < 240; ++y)
    for (int x = 0; x < 320; ++x)
      labels.at(x, y) = static_cast<vision::Label>((x * 7 + y * 13) % 3);
  telemetry::Envelope thumb;
  *thumb.mutable_thumbnail() = vision::segmentedThumbnail(labels, 80);
  thumb.set_time_us(41'500'000);
  ASSERT_GT(robot.envelope(thumb).size(), 1u);
  send(thumb);

  EXPECT_EQ(state.envelopes, 6u);
  EXPECT_EQ(state.state_path, "Learning > LearningColor > Modelling > Collecting");
  ASSERT_EQ(state.colors.size(), 1u);
  EXPECT_EQ(state.colors[0].index, 1);  // its place in the digest's names
  EXPECT_EQ(state.colors[0].model.samples(), 1234u);
  ASSERT_EQ(state.transitions.size(), 1u);
  EXPECT_EQ(state.transitions[0].to, "Collecting");
  ASSERT_TRUE(state.pose);
  EXPECT_EQ(state.pose->x_m(), 1.25);
  ASSERT_TRUE(state.thumbnail);
  EXPECT_EQ(state.thumbnail->width(), 80);
  EXPECT_EQ(state.thumbnail_time_us, 41'500'000);  // the robot's time, for the export
  EXPECT_EQ(state.link.dropped_chunks, 0u);
}

TEST(Decoder, SequenceGapsCountAsLoss) {
  VehicleState state;
  TelemetryDecoder decoder(state);
  Robot robot;
  for (int i = 0; i < 100; ++i) {
    const auto f = robot.frame(link::Heartbeat{});
    if (i % 10 != 5) feed(decoder, f, i * 1000);  // every tenth frame lost
  }
  EXPECT_EQ(state.link.frames, 90u);
  EXPECT_EQ(state.link.frames_lost, 10u);
  EXPECT_DOUBLE_EQ(state.link.loss_percent, 10.0);
}

TEST(Decoder, CorruptBytesCountAsCrcErrorsAndTheNextFrameIsFound) {
  VehicleState state;
  TelemetryDecoder decoder(state);
  Robot robot;
  link::FrameBytes bad = robot.frame(link::Heartbeat{.custom_mode = 3});
  bad.data[12] ^= 0xFF;
  feed(decoder, bad, 0);
  feed(decoder, robot.frame(link::Heartbeat{.custom_mode = 4}), 1);
  EXPECT_EQ(state.link.crc_errors, 1u);
  EXPECT_EQ(state.state_id, 4u);
}

TEST(Decoder, TheLinkIsLostAfterSilenceAndRecoversOnTheNextFrame) {
  VehicleState state;
  TelemetryDecoder decoder(state, {.key = std::nullopt, .lost_after_us = 2'000'000});
  Robot robot;
  feed(decoder, robot.frame(link::Heartbeat{}), 1'000'000);
  decoder.tick(2'900'000);
  EXPECT_FALSE(state.link.lost);
  decoder.tick(3'000'000);
  EXPECT_TRUE(state.link.lost);
  EXPECT_EQ(state.link.lost_since_us, 1'000'000);
  feed(decoder, robot.frame(link::Heartbeat{}), 7'000'000);
  EXPECT_FALSE(state.link.lost);
  EXPECT_EQ(*state.link.last_heard_us, 7'000'000);
}

TEST(Decoder, RatesAreOverTheLastSecond) {
  VehicleState state;
  TelemetryDecoder decoder(state);
  Robot robot;
  for (int i = 0; i < 20; ++i)
    feed(decoder, robot.frame(link::Heartbeat{}), 10'000'000 + i * 100'000);  // 10 Hz for 2 s
  EXPECT_DOUBLE_EQ(state.link.frames_per_s, 10.0);
  EXPECT_GT(state.link.bytes_per_s, 100.0);
}

TEST(Decoder, Int32ParametersAreDecodedBytewise) {
  VehicleState state;
  TelemetryDecoder decoder(state);
  Robot robot;
  link::ParamValue pv{.param_id = "FIT_TRIALS",
                      .param_value = wire::encodeParamValue(wire::ParamType::kInt32, 250),
                      .param_type = wire::mav::kParamTypeInt32,
                      .param_count = 18,
                      .param_index = 6};
  feed(decoder, robot.frame(pv), 0);
  ASSERT_TRUE(state.params.count("FIT_TRIALS"));
  EXPECT_EQ(state.params["FIT_TRIALS"].value, 250.0);
}

TEST(Decoder, ABadSignatureIsCounted) {
  const link::SecretKey key = link::keyFromPassphrase("right");
  VehicleState state;
  TelemetryDecoder decoder(state, {.key = key, .lost_after_us = 3'000'000});
  link::Sender wrong(1, 1);
  link::Signer signer(link::keyFromPassphrase("wrong"), 0);
  wrong.setSigner(&signer);
  feed(decoder, wrong.encode(link::CommandAck{.command = 1}), 0);
  EXPECT_EQ(state.link.bad_signatures, 1u);
  EXPECT_FALSE(state.last_ack);
}

}  // namespace
}  // namespace autochroma::groundstation
