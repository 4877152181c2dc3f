// link::Router: the MAVLink routing rules, on frames built by our Sender.
#include "link/router.hpp"

#include <gtest/gtest.h>

#include "link/sender.hpp"
#include "link_test_support.hpp"

namespace autochroma::link {
namespace {

using testing::sampleHeartbeat;

constexpr EndpointId kRobots = 1;
constexpr EndpointId kForwardA = 2;
constexpr EndpointId kForwardB = 3;

Router threeEndpoints() {
  Router router;
  for (EndpointId id : {kRobots, kForwardA, kForwardB})
    router.addEndpoint(id);
  return router;
}

CommandLong commandTo(uint8_t system, uint8_t component) {
  return {.target_system = system,
          .target_component = component,
          .command = 400,
          .confirmation = 0,
          .param = {1, 0, 0, 0, 0, 0, 0}};
}

TEST(MessageTarget, ReadsTheFieldsOurEncodersWrite) {
  Sender s(1, 1);
  EXPECT_EQ(messageTarget(s.encode(commandTo(0x5A, 0xA5)).view()).system, 0x5A);
  EXPECT_EQ(messageTarget(s.encode(commandTo(0x5A, 0xA5)).view()).component, 0xA5);
  const ParamSet set{.target_system = 7,
                     .target_component = 9,
                     .param_id = "X",
                     .param_value = 1.5F,
                     .param_type = 9};
  EXPECT_EQ(messageTarget(s.encode(set).view()).system, 7);
  EXPECT_EQ(messageTarget(s.encode(set).view()).component, 9);
  const ParamRequestRead read{
      .target_system = 4, .target_component = 6, .param_id = "Y", .param_index = 300};
  EXPECT_EQ(messageTarget(s.encode(read).view()).system, 4);
  EXPECT_EQ(messageTarget(s.encode(read).view()).component, 6);
  EXPECT_EQ(
      messageTarget(s.encode(ParamRequestList{.target_system = 3, .target_component = 2}).view())
          .system,
      3);
  const CommandAck ack{.command = 400,
                       .result = 0,
                       .progress = 0,
                       .result_param2 = 0,
                       .target_system = 255,
                       .target_component = 190};
  EXPECT_EQ(messageTarget(s.encode(ack).view()).system, 255);
  EXPECT_EQ(messageTarget(s.encode(ack).view()).component, 190);
  Tunnel tunnel{.target_system = 11,
                .target_component = 12,
                .payload_type = 0xAC00,
                .payload_length = 1,
                .payload = {}};
  EXPECT_EQ(messageTarget(s.encode(tunnel).view()).system, 11);
  EXPECT_EQ(messageTarget(s.encode(tunnel).view()).component, 12);
}

TEST(MessageTarget, NoTargetFieldsAndTruncatedTargetsReadAsBroadcast) {
  Sender s(1, 1);
  const MessageTarget heartbeat = messageTarget(s.encode(sampleHeartbeat()).view());
  EXPECT_FALSE(heartbeat.system);
  EXPECT_FALSE(heartbeat.component);
  // An old sender's COMMAND_ACK without its extension fields: truncated to 3
  // bytes, so the target reads as 0, a broadcast.
  const CommandAck ack{.command = 400,
                       .result = 0,
                       .progress = 0,
                       .result_param2 = 0,
                       .target_system = 0,
                       .target_component = 0};
  const FrameBytes frame = s.encode(ack);
  EXPECT_EQ(frame.view().payloadLength(), 2);
  EXPECT_EQ(messageTarget(frame.view()).system, 0);
}

TEST(Router, BroadcastGoesEverywhereButBack) {
  Router router = threeEndpoints();
  Sender robot(1, 1);
  const Router::Decision d = router.route(robot.encode(sampleHeartbeat()).view(), kRobots, 0);
  EXPECT_EQ(d.forward_to, (std::vector<EndpointId>{kForwardA, kForwardB}));
  EXPECT_TRUE(d.deliver_locally);
}

TEST(Router, LearnsSourcesAndSendsTargetedFramesOnlyWhereTheTargetWasHeard) {
  Router router = threeEndpoints();
  Sender robot1(1, 1), robot2(2, 1), qgc(255, 190);
  router.route(robot1.encode(sampleHeartbeat()).view(), kRobots, 0);
  router.route(robot2.encode(sampleHeartbeat()).view(), kForwardB, 10);
  EXPECT_EQ(router.endpointsOf(1), std::vector<EndpointId>{kRobots});
  EXPECT_EQ(router.endpointsOf(2, 1), std::vector<EndpointId>{kForwardB});

  const Router::Decision to1 = router.route(qgc.encode(commandTo(1, 1)).view(), kForwardA, 20);
  EXPECT_EQ(to1.forward_to, std::vector<EndpointId>{kRobots});
  EXPECT_FALSE(to1.deliver_locally);  // for robot 1, not for us
  const Router::Decision to2 = router.route(qgc.encode(commandTo(2, 0)).view(), kForwardA, 30);
  EXPECT_EQ(to2.forward_to, std::vector<EndpointId>{kForwardB});
}

TEST(Router, AComponentNeverHeardFallsBackToItsSystemsLinks) {
  Router router = threeEndpoints();
  Sender camera(1, 100), qgc(255, 190);
  router.route(camera.encode(sampleHeartbeat()).view(), kRobots, 0);
  const Router::Decision d = router.route(qgc.encode(commandTo(1, 1)).view(), kForwardA, 1);
  EXPECT_EQ(d.forward_to, std::vector<EndpointId>{kRobots});
}

TEST(Router, AnUnknownTargetIsDroppedNotFlooded) {
  Router router = threeEndpoints();
  Sender qgc(255, 190);
  const Router::Decision d = router.route(qgc.encode(commandTo(42, 1)).view(), kForwardA, 0);
  EXPECT_TRUE(d.forward_to.empty());
  EXPECT_FALSE(d.deliver_locally);
  EXPECT_EQ(router.counters().unknown_target, 1U);
}

TEST(Router, FramesForOurOwnIdAreLocalAndReachAnotherStationWithThatId) {
  Router router = threeEndpoints();  // we are 255
  Sender robot(1, 1), second_station(255, 190);
  const CommandAck ack{.command = 400,
                       .result = 0,
                       .progress = 0,
                       .result_param2 = 0,
                       .target_system = 255,
                       .target_component = 190};
  Router::Decision d = router.route(robot.encode(ack).view(), kRobots, 0);
  EXPECT_TRUE(d.deliver_locally);
  EXPECT_TRUE(d.forward_to.empty());  // no other station heard yet
  router.route(second_station.encode(sampleHeartbeat()).view(), kForwardA, 1);
  d = router.route(robot.encode(ack).view(), kRobots, 2);
  EXPECT_TRUE(d.deliver_locally);
  EXPECT_EQ(d.forward_to, std::vector<EndpointId>{kForwardA});
}

TEST(Router, AFrameComingRoundACycleIsDroppedAndNotLearnt) {
  Router router = threeEndpoints();
  Sender robot(1, 1);
  const FrameBytes frame = robot.encode(sampleHeartbeat());
  EXPECT_FALSE(router.route(frame.view(), kRobots, 0).forward_to.empty());
  // The same bytes back through another station that forwarded them.
  const Router::Decision again = router.route(frame.view(), kForwardB, 1000);
  EXPECT_TRUE(again.forward_to.empty());
  EXPECT_FALSE(again.deliver_locally);
  EXPECT_TRUE(again.duplicate);
  EXPECT_EQ(router.counters().duplicates, 1U);
  EXPECT_EQ(router.endpointsOf(1), std::vector<EndpointId>{kRobots});
}

TEST(Router, TheSameSequenceNumberLaterIsANewFrame) {
  Router::Options options;
  options.duplicate_window_us = 1000;
  Router router(options);
  router.addEndpoint(kRobots);
  router.addEndpoint(kForwardA);
  Sender robot(1, 1);
  const FrameBytes frame = robot.encode(sampleHeartbeat());
  router.route(frame.view(), kRobots, 0);
  EXPECT_TRUE(router.route(frame.view(), kRobots, 500).forward_to.empty());
  EXPECT_EQ(router.route(frame.view(), kRobots, 2000).forward_to,
            std::vector<EndpointId>{kForwardA});
}

// Two stations forwarding to each other and to a third link: a broadcast from
// the robot crosses each station once, and the copies stop.
TEST(Router, TwoForwardingStationsInACycleDeliverEachFrameOnce) {
  Router first, second, third;
  for (Router* r : {&first, &second, &third})
    for (EndpointId id : {kRobots, kForwardA, kForwardB})
      r->addEndpoint(id);
  // first.kForwardA <-> second.kRobots, second.kForwardA <-> third.kRobots,
  // third.kForwardA <-> first.kForwardB: a triangle.
  struct Hop {
    Router* router;
    EndpointId in;
  };
  const auto next = [&](Router* r, EndpointId out) -> std::optional<Hop> {
    if (r == &first && out == kForwardA) return Hop{&second, kRobots};
    if (r == &second && out == kForwardA) return Hop{&third, kRobots};
    if (r == &third && out == kForwardA) return Hop{&first, kForwardB};
    if (r == &first && out == kForwardB) return Hop{&third, kForwardA};
    if (r == &second && out == kRobots) return Hop{&first, kForwardA};
    if (r == &third && out == kRobots) return Hop{&second, kForwardA};
    return std::nullopt;
  };
  Sender robot(1, 1);
  const FrameBytes frame = robot.encode(sampleHeartbeat());
  std::vector<Hop> queue{{&first, kRobots}};
  int deliveries = 0, hops = 0;
  while (!queue.empty() && hops < 100) {
    const Hop hop = queue.back();
    queue.pop_back();
    ++hops;
    const Router::Decision d = hop.router->route(frame.view(), hop.in, hops);
    deliveries += d.deliver_locally ? 1 : 0;
    for (EndpointId out : d.forward_to)
      if (const auto n = next(hop.router, out)) queue.push_back(*n);
  }
  EXPECT_EQ(deliveries, 3);
  EXPECT_LT(hops, 10);
}

TEST(Router, RemovingAnEndpointForgetsItsRoutes) {
  Router router = threeEndpoints();
  Sender robot(1, 1), qgc(255, 190);
  router.route(robot.encode(sampleHeartbeat()).view(), kForwardB, 0);
  router.removeEndpoint(kForwardB);
  EXPECT_TRUE(router.endpointsOf(1).empty());
  EXPECT_TRUE(router.route(qgc.encode(commandTo(1, 1)).view(), kForwardA, 1).forward_to.empty());
  const Router::Decision broadcast =
      router.route(robot.encode(sampleHeartbeat()).view(), kRobots, 2);
  EXPECT_EQ(broadcast.forward_to, std::vector<EndpointId>{kForwardA});
}

TEST(Router, OwnFramesGoWhereTheirTargetWasHeardWithNothingExcluded) {
  Router router = threeEndpoints();
  Sender robot(3, 1), us(255, 190);
  router.route(robot.encode(sampleHeartbeat()).view(), kRobots, 0);
  EXPECT_EQ(router.routeOwn(us.encode(commandTo(3, 1)).view()), std::vector<EndpointId>{kRobots});
  EXPECT_EQ(router.routeOwn(us.encode(sampleHeartbeat()).view()),
            (std::vector<EndpointId>{kRobots, kForwardA, kForwardB}));
  EXPECT_TRUE(router.routeOwn(us.encode(commandTo(9, 1)).view()).empty());
}

}  // namespace
}  // namespace autochroma::link
