// Parameters: the client-side range check uses the firmware's own table, and
// a set round-trips through the firmware's ParamProtocol over a loopback.
#include "groundstation/param_client.hpp"

#include <gtest/gtest.h>

#include "app/robot_params.hpp"
#include "telemetry/param_protocol.hpp"
#include "telemetry_test_support.hpp"

namespace autochroma::groundstation {
namespace {

using telemetry::testing::LoopbackPair;

TEST(ParamRanges, ComeFromTheFirmwareTable) {
  app::RobotTunables tunables;
  const telemetry::ParamTable table = app::robotParamTable(tunables);
  ASSERT_EQ(firmwareParamSpecs().size(), table.size());
  const wire::ParamSpec* spec = findParamSpec("CL_TIME_COLOR");
  ASSERT_NE(spec, nullptr);
  const wire::ParamSpec& robot = table.spec(*table.find("CL_TIME_COLOR"));
  EXPECT_EQ(spec->min, robot.min);
  EXPECT_EQ(spec->max, robot.max);
}

TEST(ParamRanges, OutOfRangeNonIntegerAndUnknownAreRefusedHere) {
  EXPECT_TRUE(checkParamValue("CL_TIME_COLOR", 30).ok());
  const auto high = checkParamValue("CL_TIME_COLOR", 900);
  ASSERT_FALSE(high.ok());
  EXPECT_NE(high.error().find("outside 1..600 s"), std::string::npos) << high.error();
  EXPECT_FALSE(checkParamValue("FIT_TRIALS", 2.5).ok());
  EXPECT_FALSE(checkParamValue("NO_SUCH_PARAM", 1).ok());
}

struct Loop {
  Loop() : out(&pair.station()), client(identity.sender(), out), decoder(state) {
    decoder.addListener(&client);
  }
  // The robot answers what has arrived with the firmware's protocol.
  void robotServes() {
    std::array<uint8_t, 4096> buf;
    while (const size_t n = pair.robot().read(buf)) {
      parser.feed(std::span<const uint8_t>(buf.data(), n), [&](const link::FrameView& f) {
        telemetry::ParamReplies replies;
        if (!protocol.handle(f, replies)) return;
        for (const link::ParamValue& v : replies.values)
          pair.robot().write(robot_sender.encode(v).bytes());
      });
    }
  }
  void stationReceives(int64_t now) {
    std::array<uint8_t, 4096> buf;
    while (const size_t n = pair.station().read(buf))
      decoder.feed(std::span<const uint8_t>(buf.data(), n), now);
  }
  LoopbackPair pair;
  app::RobotTunables tunables;
  telemetry::ParamTable table = app::robotParamTable(tunables);
  telemetry::ParamProtocol protocol{table, 1, 1};
  link::FrameParser parser;
  link::Sender robot_sender{1, 1};
  GroundIdentity identity{std::nullopt};
  LinkFrameOut out;
  ParamClient client;
  VehicleState state;
  TelemetryDecoder decoder;
};

TEST(ParamClient, ListFillsTheStateWithEveryParameter) {
  Loop loop;
  loop.client.requestList();
  loop.robotServes();
  loop.stationReceives(0);
  EXPECT_EQ(loop.state.params.size(), loop.table.size());
  EXPECT_EQ(loop.state.params["FIT_TRIALS"].value, 100.0);
}

TEST(ParamClient, ASetIsAcceptedAndTheRobotHoldsTheValue) {
  Loop loop;
  ASSERT_TRUE(loop.client.set("FIT_TRIALS", 250, 0).ok());
  loop.robotServes();
  loop.stationReceives(1000);
  ASSERT_TRUE(loop.client.lastSet());
  EXPECT_EQ(loop.client.lastSet()->phase, ParamSetRecord::Phase::kAccepted);
  EXPECT_EQ(loop.table.value(*loop.table.find("FIT_TRIALS")), 250.0);
  EXPECT_EQ(loop.state.params["FIT_TRIALS"].value, 250.0);
}

TEST(ParamClient, AnOutOfRangeSetIsNeverSent) {
  Loop loop;
  EXPECT_FALSE(loop.client.set("MAP_K_SIGMA", 11, 0).ok());
  std::array<uint8_t, 64> buf;
  EXPECT_EQ(loop.pair.robot().read(buf), 0u);
}

TEST(ParamClient, AnAnswerWithTheOldValueIsARefusal) {
  Loop loop;
  ASSERT_TRUE(loop.client.set("CL_TIME_COLOR", 30, 0).ok());
  std::array<uint8_t, 4096> buf;
  while (loop.pair.robot().read(buf)) {
  }
  // The robot refused it (as a newer firmware with a tighter range would).
  loop.pair.robot().write(loop.robot_sender.encode(loop.protocol.valueMessage(0)).bytes());
  loop.stationReceives(1000);
  EXPECT_EQ(loop.client.lastSet()->phase, ParamSetRecord::Phase::kRefused);
  EXPECT_EQ(loop.client.lastSet()->in_force, 20.0);
}

TEST(ParamClient, AnUnansweredSetIsRetriedThenTimesOut) {
  Loop loop;
  ASSERT_TRUE(loop.client.set("CL_TIME_COLOR", 30, 0).ok());
  for (int64_t t = 700'000; t <= 2'800'000; t += 700'000)
    loop.client.tick(t);
  EXPECT_EQ(loop.client.lastSet()->attempts, 4);
  EXPECT_EQ(loop.client.lastSet()->phase, ParamSetRecord::Phase::kTimedOut);
}

}  // namespace
}  // namespace autochroma::groundstation
