// `autochroma run` stopped by SIGTERM or SIGINT in the middle of learning:
// it stops, writes its map and a report that says it was interrupted, and
// exits 0, as a service manager expects of a clean stop. The run is paced by
// the wall clock (--realtime) as on a robot, so the signal lands mid-run.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "emulators/dynamixel/dynamixel_bus_emulator.hpp"
#include "emulators/pty_host.hpp"
#include "emulators/scip2/scip2_emulator.hpp"
#include "support/child_process.hpp"
#include "support/emulated_servos.hpp"
#include "support/footage_robot.hpp"
#include "vision/color_map_file.hpp"

namespace autochroma {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;
using testing::footageRobot;

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void stopsCleanlyOn(int signo, const std::string& name) {
  const fs::path out = fs::path(::testing::TempDir()) / ("run-signal-" + name);
  fs::remove_all(out);
  testing::ChildProcess child({AUTOCHROMA_BINARY, "run", "--world",
                               AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto", "--realtime",
                               "--skip-localization", "--out", out.string()});
  ASSERT_TRUE(child.started());
  // Once it is moving toward its first colour, it is mid-run.
  ASSERT_TRUE(child.waitForLine("LearningColor > Moving", 30s)) << child.output();
  child.signal(signo);
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status)) << child.output();
  EXPECT_EQ(WEXITSTATUS(status), 0) << child.output();
  EXPECT_NE(child.output().find("stopped by signal " + std::to_string(signo)), std::string::npos)
      << child.output();
  const std::string report = readText(out / "report.json");
  EXPECT_NE(report.find("\"interrupted\":true"), std::string::npos) << report;
  EXPECT_NE(report.find("\"finished\":false"), std::string::npos) << report;
  EXPECT_NE(report.find("\"loop\":{"), std::string::npos) << report;
  const auto map = vision::loadColorMap((out / "colormap.bin").string());
  EXPECT_TRUE(map) << map.error();
}

TEST(RunSignals, SigtermStopsSavesAndExitsZero) {
  stopsCleanlyOn(SIGTERM, "term");
}

TEST(RunSignals, SigintStopsSavesAndExitsZero) {
  stopsCleanlyOn(SIGINT, "int");
}

// The simulated Aibo's description runs the same learning run as the
// default robot, with the state directory it names.
TEST(RunRobotDescription, TheSimulatedAiboRunsFromItsDescription) {
  const fs::path out = fs::path(::testing::TempDir()) / "run-robot-sim";
  fs::remove_all(out);
  testing::ChildProcess child(
      {AUTOCHROMA_BINARY, "run", "--robot", AUTOCHROMA_SOURCE_DIR "/robots/sim-ers7.textproto",
       "--world", AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto", "--max-time", "5",
       "--skip-localization", "--out", out.string(), "--state-dir", (out / "state").string()});
  ASSERT_TRUE(child.started());
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << child.output();
  EXPECT_TRUE(fs::exists(out / "report.json"));
}

TEST(RunRobotDescription, ABrokenDescriptionIsNamedAndNothingRuns) {
  const fs::path dir = fs::path(::testing::TempDir()) / "run-robot-bad";
  fs::create_directories(dir);
  std::ofstream(dir / "bad.textproto") << "name: \"x\"\ncamera { sim {} }\njoints { sim {} }\n"
                                          "system_id: 999\n";
  testing::ChildProcess child(
      {AUTOCHROMA_BINARY, "run", "--robot", (dir / "bad.textproto").string(), "--world",
       AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto", "--out", (dir / "out").string()});
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(child.output().find("bad.textproto: system_id: must be in [0, 255]"), std::string::npos)
      << child.output();
  EXPECT_FALSE(fs::exists(dir / "out" / "colormap.bin"));
}

// Three seconds of the firmware without the simulator on the robot in `dir`:
// its report.json, or "" (with the failure reported) if it did not exit 0.
std::string runThreeSeconds(const fs::path& dir) {
  testing::ChildProcess child({AUTOCHROMA_NOSIM_BINARY, "run", "--robot",
                               (dir / "robot.textproto").string(), "--world",
                               AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto", "--max-time", "3",
                               "--out", (dir / "out").string()});
  const int status = child.wait();
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0;
  EXPECT_TRUE(ok) << child.output();
  return ok ? readText(dir / "out" / "report.json") : std::string();
}

TEST(RunRealRobot, TheFirmwareWithoutTheSimulatorRunsOnFootage) {
  const fs::path dir = footageRobot("run-footage", "AS_FAST_AS_POSSIBLE");
  const std::string report = runThreeSeconds(dir);
  ASSERT_FALSE(report.empty());
  // Three seconds of the video's own time at 30 Hz, 33 333 us a frame: the
  // 92nd frame is the first at or past 3 s; each delivered and worked.
  EXPECT_NE(report.find("\"frames\":92,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"cycles\":92,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"camera\":{\"frames\":92,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"robot\":\"desk\""), std::string::npos) << report;
  EXPECT_NE(report.find("\"fixed_mount\":{\"walk_commands\":"), std::string::npos) << report;
  EXPECT_TRUE(fs::exists(dir / "out" / "colormap.bin"));
}

TEST(RunRealRobot, FootageInRealTimeStopsOnSigterm) {
  const fs::path dir = footageRobot("run-footage-rt", "REALTIME");
  testing::ChildProcess child(
      {AUTOCHROMA_NOSIM_BINARY, "run", "--robot", (dir / "robot.textproto").string(), "--world",
       AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto", "--out", (dir / "out").string()});
  ASSERT_TRUE(child.waitForLine("LearningColor > Moving", 30s)) << child.output();
  child.signal(SIGTERM);
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << child.output();
  EXPECT_NE(readText(dir / "out" / "report.json").find("\"interrupted\":true"), std::string::npos);
}

TEST(RunRealRobot, ARobotWhoseServoBusIsNotThereSaysWhichPort) {
  testing::ChildProcess child({AUTOCHROMA_NOSIM_BINARY, "run", "--robot",
                               AUTOCHROMA_SOURCE_DIR "/robots/turtlebot3-pantilt.textproto",
                               "--world", AUTOCHROMA_SOURCE_DIR "/worlds/lab.textproto", "--out",
                               ::testing::TempDir() + "/run-turtlebot"});
  const int status = child.wait();
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1);
  EXPECT_NE(child.output().find("joints.dynamixel: "), std::string::npos) << child.output();
  EXPECT_NE(child.output().find("/dev/autochroma-servos"), std::string::npos) << child.output();
}

// The firmware without the simulator on a robot with real drivers: footage
// for the camera, and a Dynamixel bus (a wheeled base and a pan/tilt head)
// and a SCIP 2.0 laser emulated here, on the wall clock, behind ptys the
// description names as it would name /dev/ttyUSB0.
TEST(RunRealRobot, TheDriversRunOnEmulatedDevicesWithNoSimulatorInTheProcess) {
  hal::emulators::DynamixelBusEmulator bus(testing::promptServos({1, 2, 3, 4}), {.baud = 1000000});
  auto bus_host = hal::emulators::PtyHost::start(bus, {.baud = 1000000});
  ASSERT_TRUE(bus_host) << bus_host.error();
  hal::emulators::Scip2Emulator laser(hal::emulators::Scip2Model::urg04lxUg01(),
                                      [](int64_t, std::span<const double>, std::span<float> r) {
                                        std::fill(r.begin(), r.end(), 2.0F);
                                      });
  auto laser_host = hal::emulators::PtyHost::start(laser, {});
  ASSERT_TRUE(laser_host) << laser_host.error();
  const fs::path dir = footageRobot("run-drivers", "REALTIME");
  {
    std::string text = readText(dir / "robot.textproto");
    const std::string fixed = "joints { fixed {} }\n";
    text.replace(text.find(fixed), fixed.size(),
                 "joints {\n  dynamixel {\n    port: \"" + bus_host.value()->path() +
                     "\" baud: 1000000\n    head { pan_id: 3 tilt_id: 4 }\n"
                     "    base { left_id: 1 right_id: 2 wheel_radius_m: 0.033 track_m: 0.16 "
                     "max_speed_mps: 0.2 right_reversed: true }\n  }\n"
                     "  head_limits { pan_min_deg: -90 pan_max_deg: 90 tilt_min_deg: -45 "
                     "tilt_max_deg: 30 }\n}\n"
                     "range_sensor { scip2 { port: \"" +
                     laser_host.value()->path() + "\" model: \"URG-04LX-UG01\" } }\n");
    std::ofstream(dir / "robot.textproto") << text;
  }
  const std::string report = runThreeSeconds(dir);
  ASSERT_FALSE(report.empty());
  EXPECT_NE(report.find("\"dynamixel\":{\"requests\":"), std::string::npos) << report;
  EXPECT_EQ(report.find("\"dynamixel\":{\"requests\":0,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"hardware_faults\":0,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"scip2\":{\"scans\":"), std::string::npos) << report;
  EXPECT_EQ(report.find("\"scip2\":{\"scans\":0,"), std::string::npos) << report;
  EXPECT_NE(report.find("\"answering\":true"), std::string::npos) << report;
  EXPECT_NE(report.find("\"joint_faults\":[]"), std::string::npos) << report;
  // The servos were configured by the driver: wheels in velocity mode, head in position.
  bus_host.value()->withDevice([&](hal::emulators::EmulatedDevice&) {
    EXPECT_TRUE(bus.torqueEnabled(1));
    EXPECT_TRUE(bus.torqueEnabled(3));
  });
  EXPECT_GT(laser.scansSent(), 0U);
}

}  // namespace
}  // namespace autochroma
