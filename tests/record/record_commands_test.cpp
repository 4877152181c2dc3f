// Operator commands are inputs too: a simulated run recorded with commands
// arriving over telemetry (start, pause, resume, relearn, save, abort) is
// replayed with each applied where it arrived, and ends with the same
// transitions and colour map. In process: the recorder and replay command
// are called as `run --record` and `autochroma replay` call them.
#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "app/learning_run.hpp"
#include "app/run_record.hpp"
#include "app/run_telemetry.hpp"
#include "app/sim/sim_learning_run.hpp"
#include "app/state_line.hpp"
#include "support/small_world.hpp"
#include "telemetry/telemetry_test_support.hpp"
#include "vision/color_map_file.hpp"
#include "wire/commands.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

namespace fs = std::filesystem;
using telemetry::testing::LoopbackPair;
using telemetry::testing::Station;

// The robot's end of the loopback, owned by the telemetry but not its own.
struct Borrowed final : hal::ByteLink {
  explicit Borrowed(hal::ByteLink& l) : inner(l) {}
  size_t write(std::span<const uint8_t> b) override { return inner.write(b); }
  size_t read(std::span<uint8_t> b) override { return inner.read(b); }
  bool isOpen() const override { return true; }
  hal::ByteLink& inner;
};

link::CommandLong command(uint16_t id, float p1 = 0) {
  link::CommandLong c;
  c.target_system = 1;
  c.target_component = 1;
  c.command = id;
  c.param[0] = p1;
  return c;
}

std::string readText(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(RecordCommands, CommandsOverTelemetryAreReplayedWhereTheyArrived) {
  const fs::path dir = fs::temp_directory_path() / "autochroma_record_commands";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "commands.log").string();
  auto world = planning::parseWorld(autochroma::testing::kSmallWorld, "small");
  ASSERT_TRUE(world.ok()) << world.error();
  auto robot = buildSimRobot(world.value(), 1);
  ASSERT_TRUE(robot.ok()) << robot.error();

  LoopbackPair pair;
  RunTelemetrySettings settings;
  settings.out_dir = (dir / "run").string();
  fs::create_directories(settings.out_dir);
  auto telemetry = RunTelemetry::over(std::make_unique<Borrowed>(pair.robot()), settings);
  ASSERT_TRUE(telemetry.ok()) << telemetry.error();
  Station station;
  RunOptions options;
  options.seed = 1;
  options.max_sim_time_s = 20;
  options.hook = telemetry.value().get();
  std::vector<std::string> lines;
  options.on_state_change = [&lines](const StateChange& s) { lines.push_back(stateLine(s)); };
  int frame = 0;
  options.on_frame = [&](const FrameTrace& f) {
    station.drain(pair.station());
    ++frame;
    if (frame == 30) station.send(pair.station(), command(wire::kCmdStart));
    if (frame == 60) station.send(pair.station(), command(wire::kCmdPauseResume, 0));
    if (frame == 90) station.send(pair.station(), command(wire::kCmdPauseResume, 1));
    if (frame == 100) {
      const int other = (std::max(f.context.currentColor(), 0) + 1) % 3;
      station.send(pair.station(), command(wire::kCmdRelearnColor, static_cast<float>(other)));
    }
    if (frame == 110) station.send(pair.station(), command(wire::kCmdSaveMap));
    if (frame == 500) station.send(pair.station(), command(wire::kCmdAbort));
  };
  const hal::Pose2D start = planning::startPose(world.value());
  auto recorder = RunRecorder::open({log, world.value(), "small", "gausshist", start, "sim", {}},
                                    options, *robot.value(), telemetry.value().get());
  ASSERT_TRUE(recorder.ok()) << recorder.error();
  options.hook = recorder.value()->hook();
  const auto ran =
      runLearning(recorder.value()->robot(), planning::toWorldModel(world.value()), start,
                  learningParams(world.value(), learning::ModelPolicy::kGaussHist), options);
  ASSERT_TRUE(ran.ok()) << ran.error();
  (void)recorder.value()->finish();
  EXPECT_FALSE(ran.value().finished) << "aborted";
  ASSERT_FALSE(lines.empty());
  EXPECT_NE(lines.back().find("Aborted"), std::string::npos) << lines.back();

  const std::string out = (dir / "replay").string();
  std::vector<std::string> args = {"autochroma", "replay", log, "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  ::testing::internal::CaptureStdout();
  const int code = replayCommand(static_cast<int>(argv.size()), argv.data());
  const std::string printed = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0) << printed;
  std::vector<std::string> replayed;
  for (const std::string& l : lines)
    if (printed.find(l + "\n") != std::string::npos) replayed.push_back(l);
  EXPECT_EQ(replayed, lines) << printed;
  EXPECT_NE(printed.find(", 6 commands)"), std::string::npos) << printed;
  const std::vector<uint8_t> map = vision::serializeColorMap(*ran.value().map);
  EXPECT_EQ(readText(out + "/colormap.bin"), std::string(map.begin(), map.end()));
  EXPECT_NE(readText(out + "/report.json").find("\"commands\":6"), std::string::npos);
}

// A stop request (what SIGTERM raises) is an input too: raised here at frame
// 100, it is recorded where the loop saw it, and the replay stops there.
TEST(RecordCommands, AStopRequestIsReplayedAtTheCycleItWasSeen) {
  const fs::path dir = fs::temp_directory_path() / "autochroma_record_stop";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string log = (dir / "stop.log").string();
  auto world = planning::parseWorld(autochroma::testing::kSmallWorld, "small");
  ASSERT_TRUE(world.ok()) << world.error();
  auto robot = buildSimRobot(world.value(), 2);
  ASSERT_TRUE(robot.ok()) << robot.error();
  RunOptions options;
  options.seed = 2;
  options.max_sim_time_s = 20;
  std::vector<std::string> lines;
  options.on_state_change = [&lines](const StateChange& s) { lines.push_back(stateLine(s)); };
  std::atomic<bool> signal{false};
  int frame = 0;
  options.on_frame = [&](const FrameTrace&) {
    if (++frame == 100) signal = true;
  };
  const hal::Pose2D start = planning::startPose(world.value());
  auto recorder = RunRecorder::open({log, world.value(), "small", "allhist", start, "sim", {}},
                                    options, *robot.value(), nullptr);
  ASSERT_TRUE(recorder.ok()) << recorder.error();
  options.hook = recorder.value()->hook();
  options.stop = recorder.value()->stopFlag(&signal);
  options.policy = learning::ModelPolicy::kAllHist;
  const auto ran = runLearning(recorder.value()->robot(), planning::toWorldModel(world.value()),
                               start, learningParams(world.value(), options.policy), options);
  ASSERT_TRUE(ran.ok()) << ran.error();
  (void)recorder.value()->finish();
  EXPECT_TRUE(ran.value().interrupted);
  EXPECT_EQ(ran.value().frames, 100);

  const std::string out = (dir / "replay").string();
  std::vector<std::string> args = {"autochroma", "replay", log, "--out", out};
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  ::testing::internal::CaptureStdout();
  const int code = replayCommand(static_cast<int>(argv.size()), argv.data());
  const std::string printed = ::testing::internal::GetCapturedStdout();
  ASSERT_EQ(code, 0) << printed;
  for (const std::string& l : lines)
    EXPECT_NE(printed.find(l + "\n"), std::string::npos) << l;
  EXPECT_NE(printed.find("identical to the recording's"), std::string::npos) << printed;
  EXPECT_NE(readText(out + "/report.json").find("\"frames\":100"), std::string::npos);
}

}  // namespace
}  // namespace autochroma::app
