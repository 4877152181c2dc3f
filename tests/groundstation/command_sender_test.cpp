// The command sender against the firmware's own CommandHandler over an
// in-memory link: retries until COMMAND_ACK, timeouts, signing.
#include "groundstation/command_sender.hpp"

#include <gtest/gtest.h>

#include "telemetry/command_handler.hpp"
#include "telemetry_test_support.hpp"

namespace autochroma::groundstation {
namespace {

using telemetry::testing::LoopbackPair;
using wire::CommandResult;

struct PausingSink final : telemetry::CommandSink {
  CommandResult start() override { return CommandResult::kDenied; }
  CommandResult pause() override {
    ++pauses;
    return CommandResult::kAccepted;
  }
  CommandResult resume() override { return CommandResult::kAccepted; }
  CommandResult abort() override { return CommandResult::kAccepted; }
  CommandResult relearnColor(int c) override {
    relearnt = c;
    return CommandResult::kUnsupported;
  }
  CommandResult saveMap() override { return CommandResult::kAccepted; }
  int pauses = 0;
  int relearnt = -1;
};

// The robot end: the firmware's handler, answering over the loopback.
class RobotEnd {
 public:
  explicit RobotEnd(hal::ByteLink& link, std::optional<link::SecretKey> key = std::nullopt)
      : link_(link), handler_(1, 1), sender_(1, 1) {
    handler_.setSink(&sink);
    if (key) {
      verifier_ = std::make_unique<link::Verifier>(*key);
      handler_.setRequireSigned(true);
    }
    parser_ = link::FrameParser(verifier_.get());
  }
  // Reads what arrived; answers unless told to drop it.
  int serve(bool drop = false) {
    int commands = 0;
    std::array<uint8_t, 4096> buf;
    while (const size_t n = link_.read(buf)) {
      parser_.feed(std::span<const uint8_t>(buf.data(), n), [&](const link::FrameView& f) {
        if (f.msgid() != link::CommandLong::kId) return;
        ++commands;
        last_confirmation = link::decodeMessage<link::CommandLong>(f).value().confirmation;
        if (drop) return;
        if (auto ack = handler_.handle(f)) link_.write(sender_.encode(*ack).bytes());
      });
    }
    return commands;
  }
  PausingSink sink;
  int last_confirmation = -1;
  const telemetry::CommandStats& stats() const { return handler_.stats(); }

 private:
  hal::ByteLink& link_;
  telemetry::CommandHandler handler_;
  link::Sender sender_;
  std::unique_ptr<link::Verifier> verifier_;
  link::FrameParser parser_;
};

struct Station {
  explicit Station(hal::ByteLink& link, std::optional<link::SecretKey> key = std::nullopt)
      : link_(link),
        identity(key, [this] { return unix_us += 1000; }),
        out(&link),
        commands(identity.sender(), out, {.retry_interval_us = 500'000, .max_attempts = 3}),
        decoder(state) {
    decoder.addListener(&commands);
  }
  void receive(int64_t now_us) {
    std::array<uint8_t, 4096> buf;
    while (const size_t n = link_.read(buf))
      decoder.feed(std::span<const uint8_t>(buf.data(), n), now_us);
  }
  hal::ByteLink& link_;
  int64_t unix_us = 1'700'000'000'000'000;
  GroundIdentity identity;
  LinkFrameOut out;
  CommandSender commands;
  VehicleState state;
  TelemetryDecoder decoder;
};

TEST(CommandSender, AnAnsweredCommandIsAckedOnce) {
  LoopbackPair pair;
  RobotEnd robot(pair.robot());
  Station station(pair.station());
  station.commands.send(Command::kPause, 0);
  EXPECT_EQ(robot.serve(), 1);
  station.receive(10'000);
  ASSERT_EQ(station.commands.history().size(), 1u);
  const CommandRecord& r = station.commands.history().back();
  EXPECT_EQ(r.phase, CommandRecord::Phase::kAcked);
  EXPECT_EQ(r.result, 0);
  station.commands.tick(5'000'000);  // no retries after the ACK
  EXPECT_EQ(robot.serve(), 0);
  EXPECT_EQ(robot.sink.pauses, 1);
}

TEST(CommandSender, RetriesUntilTheAckArrivesCountingConfirmations) {
  LoopbackPair pair;
  RobotEnd robot(pair.robot());
  Station station(pair.station());
  station.commands.send(Command::kRelearnColor, 0, 2);
  EXPECT_EQ(robot.serve(/*drop=*/true), 1);  // the first is lost
  station.commands.tick(400'000);            // before the retry interval
  EXPECT_EQ(robot.serve(), 0);
  station.commands.tick(500'000);
  EXPECT_EQ(robot.serve(), 1);
  EXPECT_EQ(robot.last_confirmation, 1);
  station.receive(510'000);
  const CommandRecord& r = station.commands.history().back();
  EXPECT_EQ(r.phase, CommandRecord::Phase::kAcked);
  EXPECT_EQ(r.attempts, 2);
  EXPECT_STREQ(mavResultName(r.result), "UNSUPPORTED");
  EXPECT_EQ(robot.sink.relearnt, 2);
}

TEST(CommandSender, GivesUpAfterMaxAttempts) {
  LoopbackPair pair;
  RobotEnd robot(pair.robot());
  Station station(pair.station());
  station.commands.send(Command::kAbort, 0);
  for (int64_t t = 500'000; t <= 2'000'000; t += 500'000) {
    station.commands.tick(t);
    robot.serve(/*drop=*/true);
  }
  const CommandRecord& r = station.commands.history().back();
  EXPECT_EQ(r.phase, CommandRecord::Phase::kTimedOut);
  EXPECT_EQ(r.attempts, 3);
}

TEST(CommandSender, SignedCommandsPassARobotThatRequiresSigning) {
  const link::SecretKey key = link::keyFromPassphrase("gs test");
  LoopbackPair pair;
  RobotEnd robot(pair.robot(), key);
  Station signed_station(pair.station(), key);
  signed_station.commands.send(Command::kPause, 0);
  robot.serve();
  signed_station.receive(1000);
  EXPECT_EQ(signed_station.commands.history().back().result, 0);
  EXPECT_EQ(robot.stats().unsigned_refused, 0u);
}

TEST(CommandSender, UnsignedCommandsAreDeniedByASigningRobot) {
  LoopbackPair pair;
  RobotEnd robot(pair.robot(), link::keyFromPassphrase("gs test"));
  Station station(pair.station());
  station.commands.send(Command::kPause, 0);
  robot.serve();
  station.receive(1000);
  EXPECT_STREQ(mavResultName(station.commands.history().back().result), "DENIED");
  EXPECT_EQ(robot.stats().unsigned_refused, 1u);
  EXPECT_EQ(robot.sink.pauses, 0);
}

}  // namespace
}  // namespace autochroma::groundstation
