// COMMAND_LONG -> CommandSink -> COMMAND_ACK, and signing: with a key,
// unsigned commands and PARAM_SETs are refused and counted, a good signature
// is accepted, a wrong key never reaches the handler; replies are signed.
#include "telemetry/command_handler.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "app/robot_params.hpp"
#include "telemetry/streamer.hpp"
#include "telemetry_test_support.hpp"
#include "wire/commands.hpp"
#include "wire/mav_constants.hpp"

namespace autochroma::telemetry {
namespace {

using namespace wire;  // NOLINT(google-build-using-namespace): command ids and results
using app::robotParamTable;
using app::RobotTunables;

class RecordingSink final : public CommandSink {
 public:
  CommandResult start() override { return note("start"); }
  CommandResult pause() override { return note("pause"); }
  CommandResult resume() override { return note("resume"); }
  CommandResult abort() override { return note("abort"); }
  CommandResult relearnColor(int color) override {
    note("relearn " + std::to_string(color));
    return CommandResult::kUnsupported;
  }
  CommandResult saveMap() override { return note("save"); }
  std::vector<std::string> calls;

 private:
  CommandResult note(const std::string& what) {
    calls.push_back(what);
    return CommandResult::kAccepted;
  }
};

link::CommandLong command(uint16_t id, float p1 = 0, uint8_t target = 1) {
  link::CommandLong c;
  c.target_system = target;
  c.target_component = 1;
  c.command = id;
  c.param[0] = p1;
  return c;
}

const link::SecretKey kKey = link::keyFromPassphrase("robot key");
const link::SecretKey kWrongKey = link::keyFromPassphrase("not the key");

struct Fixture {
  explicit Fixture(std::optional<link::SecretKey> robot_key = std::nullopt,
                   std::optional<link::SecretKey> station_key = std::nullopt)
      : robot(pair.robot(), clock, configWith(robot_key)), station(station_key, robot_key) {
    robot.setCommandSink(&sink);
    robot.setParams(&table);
  }
  static TelemetryConfig configWith(std::optional<link::SecretKey> key) {
    TelemetryConfig c;
    c.key = key;
    c.unix_clock = [] { return int64_t{1'700'000'000'000'000}; };
    return c;
  }
  void exchange() {
    robot.poll();
    station.drain(pair.station());
  }
  std::vector<link::CommandAck> acks() const { return station.messages<link::CommandAck>(); }

  testing::LoopbackPair pair;
  hal::ManualClock clock;
  RecordingSink sink;
  RobotTunables tunables;
  ParamTable table = robotParamTable(tunables);
  Telemetry robot;
  testing::Station station;
};

TEST(Commands, MapUserCommandsToTheSinkAndAcknowledge) {
  Fixture f;
  auto& link = f.pair.station();
  f.station.send(link, command(kCmdStart));
  f.station.send(link, command(kCmdPauseResume, 0));
  f.station.send(link, command(kCmdPauseResume, 1));
  f.station.send(link, command(kCmdDoPauseContinue, 0));
  f.station.send(link, command(kCmdAbort));
  f.station.send(link, command(kCmdRelearnColor, 2));
  f.station.send(link, command(kCmdSaveMap));
  f.station.send(link, command(kCmdPauseResume, 7));     // bad param1
  f.station.send(link, command(kCmdRelearnColor, 1.5));  // not an index
  f.station.send(link, command(400));                    // not ours to support
  f.station.send(link, command(kCmdStart, 0, 42));       // another system: no answer
  f.exchange();
  EXPECT_EQ(f.sink.calls, (std::vector<std::string>{"start", "pause", "resume", "pause", "abort",
                                                    "relearn 2", "save"}));
  const auto acks = f.acks();
  ASSERT_EQ(acks.size(), 10U);
  const uint8_t accepted = static_cast<uint8_t>(CommandResult::kAccepted);
  for (int i : {0, 1, 2, 3, 4, 6})
    EXPECT_EQ(acks[static_cast<size_t>(i)].result, accepted) << i;
  EXPECT_EQ(acks[5].result, static_cast<uint8_t>(CommandResult::kUnsupported));
  EXPECT_EQ(acks[7].result, static_cast<uint8_t>(CommandResult::kDenied));
  EXPECT_EQ(acks[8].result, static_cast<uint8_t>(CommandResult::kDenied));
  EXPECT_EQ(acks[9].result, static_cast<uint8_t>(CommandResult::kUnsupported));
  EXPECT_EQ(acks[0].command, kCmdStart);
  EXPECT_EQ(acks[0].target_system, 255);
  EXPECT_EQ(acks[0].target_component, 190);
  EXPECT_EQ(f.robot.stats().commands.received, 10U);
}

TEST(Commands, RelearnMinusOneIsWhatTheLightBrokeAndOtherNegativesAreDenied) {
  Fixture f;
  auto& link = f.pair.station();
  f.station.send(link, command(kCmdRelearnColor, -1));  // relearn what the light broke
  f.station.send(link, command(kCmdRelearnColor, -2));  // no such colour
  f.station.send(link, command(kCmdRelearnColor, -0.5f));
  f.station.send(link, command(kCmdRelearnColor, 1.5f));  // still not an index
  f.station.send(link, command(kCmdRelearnColor, std::nanf("")));
  f.exchange();
  EXPECT_EQ(f.sink.calls, (std::vector<std::string>{"relearn -1"}));
  EXPECT_EQ(kRelearnChanged, -1);
  const auto acks = f.acks();
  ASSERT_EQ(acks.size(), 5U);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(CommandResult::kUnsupported))
      << "what the sink answered";
  for (size_t i = 1; i < acks.size(); ++i)
    EXPECT_EQ(acks[i].result, static_cast<uint8_t>(CommandResult::kDenied)) << i;
}

TEST(Commands, WithAKeyUnsignedCommandsAndSetsAreRefusedAndCounted) {
  Fixture f(kKey, std::nullopt);  // the station does not sign
  f.station.send(f.pair.station(), command(kCmdAbort));
  f.station.send(f.pair.station(), link::ParamSet{1, 1, "CL_ANG_TH", 1.0f, mav::kParamTypeReal32});
  f.station.send(f.pair.station(), link::ParamRequestList{1, 1});  // may be unsigned
  f.exchange();
  EXPECT_TRUE(f.sink.calls.empty());
  EXPECT_EQ(f.tunables.learning.rotation_limit_rad, 6.283185307179586);
  const auto acks = f.acks();
  ASSERT_EQ(acks.size(), 1U);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(CommandResult::kDenied));
  const TelemetryStats s = f.robot.stats();
  EXPECT_EQ(s.commands.unsigned_refused, 1U);
  EXPECT_EQ(s.params.unsigned_sets_refused, 1U);
  EXPECT_EQ(s.params.list_requests, 1U);
  EXPECT_EQ(f.station.messages<link::ParamValue>().size(), f.table.size() + 1);  // list + refusal
  // Replies are signed with the robot's key; heartbeats are not.
  for (const link::FrameBytes& frame : f.station.frames) {
    const uint32_t id = frame.view().msgid();
    if (id == link::CommandAck::kId || id == link::ParamValue::kId) {
      EXPECT_TRUE(frame.view().isSigned());
      EXPECT_TRUE(frame.view().authenticated());
    }
    if (id == link::Heartbeat::kId) {
      EXPECT_FALSE(frame.view().isSigned());
    }
  }
}

TEST(Commands, AGoodSignatureIsAccepted) {
  Fixture f(kKey, kKey);
  f.station.send(f.pair.station(), command(kCmdAbort));
  f.station.send(f.pair.station(), link::ParamSet{1, 1, "CL_ANG_TH", 1.0f, mav::kParamTypeReal32});
  f.exchange();
  EXPECT_EQ(f.sink.calls, std::vector<std::string>{"abort"});
  EXPECT_EQ(f.tunables.learning.rotation_limit_rad, 1.0f);
  const auto acks = f.acks();
  ASSERT_EQ(acks.size(), 1U);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(CommandResult::kAccepted));
  EXPECT_EQ(f.robot.stats().verifier.accepted, 2U);
}

TEST(Commands, AWrongKeyIsRefusedBeforeTheHandler) {
  Fixture f(kKey, kWrongKey);
  f.station.send(f.pair.station(), command(kCmdAbort));
  f.station.send(f.pair.station(), link::ParamSet{1, 1, "CL_ANG_TH", 1.0f, mav::kParamTypeReal32});
  f.exchange();
  EXPECT_TRUE(f.sink.calls.empty());
  EXPECT_EQ(f.tunables.learning.rotation_limit_rad, 6.283185307179586);
  EXPECT_TRUE(f.acks().empty());
  const TelemetryStats s = f.robot.stats();
  EXPECT_EQ(s.parser.signature_failures, 2U);
  EXPECT_EQ(s.verifier.bad_signature, 2U);
}

TEST(Commands, WithoutASinkCommandsAreTemporarilyRejected) {
  testing::LoopbackPair pair;
  hal::ManualClock clock;
  Telemetry robot(pair.robot(), clock, {});
  testing::Station station;
  station.send(pair.station(), command(kCmdStart));
  robot.poll();
  station.drain(pair.station());
  const auto acks = station.messages<link::CommandAck>();
  ASSERT_EQ(acks.size(), 1U);
  EXPECT_EQ(acks[0].result, static_cast<uint8_t>(CommandResult::kTemporarilyRejected));
}

}  // namespace
}  // namespace autochroma::telemetry
