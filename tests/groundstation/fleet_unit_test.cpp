// The fleet's pieces on constructed frames and loopback sockets: two systems'
// interleaved chunks decode into two states; a ground station's commands make
// no vehicle; commands go to the system addressed; an ACK for another ground
// station is not ours; a udp-listen port answers each robot at its own
// address; and the text orders of --stdin parse or say what is wrong.
#include <gtest/gtest.h>
#include <poll.h>

#include <array>
#include <map>

#include "fake_robot.hpp"
#include "groundstation/fleet.hpp"
#include "groundstation/links.hpp"
#include "groundstation/text_commands.hpp"
#include "link/parser.hpp"
#include "link/sender.hpp"
#include "link/tunnel_chunks.hpp"
#include "linux/udp_link.hpp"
#include "wire/commands.hpp"

namespace autochroma::groundstation {
namespace {

using Robot = testing::FakeRobot;

telemetry::Envelope bigStatus(const std::string& path) {
  telemetry::Envelope e;
  // Long enough for several chunks, so the two systems' chunks interleave.
  e.mutable_status()->set_state_path(path + std::string(600, '.'));
  e.mutable_status()->set_colors_learnt(2);
  return e;
}

struct Sent {
  std::map<uint8_t, std::vector<link::FrameBytes>> to;
};

TEST(Fleet, TwoSystemsInterleavedDecodeIntoTwoStates) {
  link::Sender ground(255, 190);
  Sent sent;
  Fleet fleet(ground, [&](uint8_t sysid, const link::FrameBytes& f) {
    sent.to[sysid].push_back(f);
    return true;
  });
  Robot one(1), two(2);
  int64_t t = 1000;
  fleet.take(link::FrameView(one.frame(link::Heartbeat{.type = 10, .custom_mode = 3}).bytes()), 0,
             t);
  fleet.take(link::FrameView(two.frame(link::Heartbeat{.type = 10, .custom_mode = 5}).bytes()), 1,
             t);
  const auto a = one.envelope(bigStatus("Learning > A"));
  const auto b = two.envelope(bigStatus("Learning > B"));
  ASSERT_GT(a.size(), 1u);
  for (size_t i = 0; i < std::max(a.size(), b.size()); ++i) {
    if (i < a.size()) fleet.take(link::FrameView(a[i].bytes()), 0, t += 1000);
    if (i < b.size()) fleet.take(link::FrameView(b[i].bytes()), 1, t += 1000);
  }
  ASSERT_EQ(fleet.vehicles().size(), 2u);
  const VehicleState& s1 = fleet.find(1)->state();
  const VehicleState& s2 = fleet.find(2)->state();
  EXPECT_EQ(s1.state_id, 3u);
  EXPECT_EQ(s2.state_id, 5u);
  EXPECT_EQ(s1.state_path.substr(0, 12), "Learning > A");
  EXPECT_EQ(s2.state_path.substr(0, 12), "Learning > B");
  EXPECT_EQ(s1.link.frames, 1 + a.size());
  EXPECT_EQ(s1.link.frames_lost, 0u);
  EXPECT_EQ(fleet.find(1)->heardOn(), std::vector<EndpointId>{0});
  EXPECT_EQ(fleet.find(2)->heardOn(), std::vector<EndpointId>{1});

  // A command to vehicle 2 is addressed to it and sent its way only.
  fleet.find(2)->commands().send(Command::kPause, t);
  ASSERT_EQ(sent.to.size(), 1u);
  ASSERT_EQ(sent.to[2].size(), 1u);
  const auto cmd = link::decodeMessage<link::CommandLong>(link::FrameView(sent.to[2][0].bytes()));
  ASSERT_TRUE(cmd);
  EXPECT_EQ(cmd.value().target_system, 2);
  EXPECT_EQ(cmd.value().command, wire::kCmdPauseResume);
}

TEST(Fleet, OwnTrafficAndAnotherGroundStationsCommandsMakeNoVehicle) {
  link::Sender ground(255, 190);
  Fleet fleet(ground, [](uint8_t, const link::FrameBytes&) { return true; });
  link::Sender other_gs(250, 190);
  fleet.take(link::FrameView(ground.encode(link::CommandLong{.target_system = 1}).bytes()), 0, 1);
  fleet.take(link::FrameView(other_gs.encode(link::CommandLong{.target_system = 1}).bytes()), 0, 2);
  fleet.take(link::FrameView(other_gs.encode(link::Heartbeat{.type = 6}).bytes()), 0, 3);
  EXPECT_TRUE(fleet.vehicles().empty());
}

TEST(Fleet, AnAckForAnotherGroundStationIsNotOurs) {
  link::Sender ground(255, 190);
  Fleet fleet(ground, [](uint8_t, const link::FrameBytes&) { return true; });
  Robot one(1);
  fleet.take(link::FrameView(one.frame(link::Heartbeat{.type = 10}).bytes()), 0, 1000);
  Vehicle& v = *fleet.find(1);
  v.commands().send(Command::kPause, 2000);
  fleet.take(link::FrameView(
                 one.frame(link::CommandAck{.command = wire::kCmdPauseResume, .target_system = 250})
                     .bytes()),
             0, 3000);
  EXPECT_EQ(v.commands().history().back().phase, CommandRecord::Phase::kPending);
  fleet.take(link::FrameView(
                 one.frame(link::CommandAck{.command = wire::kCmdPauseResume, .target_system = 255})
                     .bytes()),
             0, 4000);
  EXPECT_EQ(v.commands().history().back().phase, CommandRecord::Phase::kAcked);
}

// Two robots send to one udp-listen port; each is its own endpoint, and a
// frame sent to one endpoint arrives at that robot only.
TEST(LinkSet, AUdpListenPortAnswersEachRobotAtItsOwnAddress) {
  LinkSet links(nullptr);
  ASSERT_TRUE(links.open("udp-listen://127.0.0.1:0", false));
  const uint16_t port = *links.opened()[0].udp_port;
  auto r1 = hal::linux_links::UdpLink::sendTo("127.0.0.1", port).value();
  auto r2 = hal::linux_links::UdpLink::sendTo("127.0.0.1", port).value();
  Robot one(1), two(2);
  ASSERT_GT(r1->write(one.frame(link::Heartbeat{.type = 10}).bytes()), 0u);
  ASSERT_GT(r2->write(two.frame(link::Heartbeat{.type = 10}).bytes()), 0u);
  std::map<uint8_t, EndpointId> heard;
  for (int i = 0; i < 200 && heard.size() < 2; ++i) {
    links.pump(i, [&](const link::FrameView& f, Endpoint& from) { heard[f.sysid()] = from.id; });
    if (heard.size() < 2) ::poll(nullptr, 0, 5);  // the datagrams cross the loopback
  }
  ASSERT_EQ(heard.size(), 2u);
  EXPECT_NE(heard[1], heard[2]);
  EXPECT_EQ(links.endpoints().size(), 2u);

  link::Sender ground(255, 190);
  ASSERT_TRUE(links.send(heard[2], ground.encode(link::CommandLong{.target_system = 2}).bytes()));
  std::array<uint8_t, 512> buf{};
  size_t got2 = 0;
  for (int i = 0; i < 200 && got2 == 0; ++i) {
    got2 = r2->read(buf);
    if (got2 == 0) ::poll(nullptr, 0, 5);
  }
  EXPECT_GT(got2, 0u);
  EXPECT_EQ(r1->read(buf), 0u) << "robot 1 got robot 2's command";
}

TEST(TextOrders, ParseOrSayWhatIsWrong) {
  auto pause = parseTextOrder("2 pause");
  ASSERT_TRUE(pause);
  const auto& c = std::get<TextCommand>(pause.value());
  EXPECT_EQ(c.sysid, 2);
  EXPECT_EQ(c.command, Command::kPause);
  auto relearn = parseTextOrder("3 relearn 1");
  ASSERT_TRUE(relearn);
  EXPECT_EQ(std::get<TextCommand>(relearn.value()).color, 1);
  auto param = parseTextOrder("1 param CL_TIME_COLOR 30");
  ASSERT_TRUE(param);
  EXPECT_EQ(std::get<TextParamSet>(param.value()).name, "CL_TIME_COLOR");
  EXPECT_DOUBLE_EQ(std::get<TextParamSet>(param.value()).value, 30.0);
  for (const char* bad : {"pause", "0 pause", "2 fly", "2 relearn x", "2 param X"}) {
    auto r = parseTextOrder(bad);
    ASSERT_FALSE(r) << bad;
    EXPECT_EQ(r.error().rfind(std::string("'") + bad + "'", 0), 0u) << r.error();
  }
}

}  // namespace
}  // namespace autochroma::groundstation
