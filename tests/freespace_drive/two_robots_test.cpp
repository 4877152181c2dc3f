// Issue 28, item 5 with two real processes on 127.0.0.1: `autochroma
// freespace-share` (the laser robot) learns free space in the normal maze and
// serves the model over UDP; `autochroma freespace-drive` (a camera-only
// robot, no laser) asks for it over the signed link, loads it and drives a
// short route without a collision. A robot with the wrong key gets nothing,
// and the server says why. Everything waits on output lines with deadlines,
// never on sleeps.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "support/child_process.hpp"

namespace autochroma {
namespace {

using testing::ChildProcess;
using namespace std::chrono_literals;

const std::string kWorld = std::string(AUTOCHROMA_WORLDS_DIR) + "/maze-normal.textproto";

std::string tempDir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("autochroma-two-robots-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir.string();
}

void writeKey(const std::string& path, char fill) {
  std::ofstream(path, std::ios::binary) << std::string(32, fill);
}

// The port in a line "... (local port N)".
int portOf(const std::string& line) {
  const auto at = line.find("local port ");
  return at == std::string::npos ? 0 : std::atoi(line.c_str() + at + 11);
}

TEST(TwoRobots, TheCameraOnlyRobotReceivesTheSignedModelOverUdpAndDrivesWithoutCollision) {
  const std::string dir = tempDir();
  writeKey(dir + "/key", 'k');
  writeKey(dir + "/wrong", 'w');

  ChildProcess laser({AUTOCHROMA_BINARY, "freespace-share", "--world", kWorld, "--share-model",
                      "udp-listen://127.0.0.1:0", "--signing-key", dir + "/key", "--serve-count",
                      "1", "--serve-for", "90", "--out", dir + "/share"});
  ASSERT_TRUE(laser.started());
  std::string line;
  int port = 0;
  while (port == 0) {
    const auto l = laser.readLine(20s);
    ASSERT_TRUE(l) << "the laser robot never said its port:\n" << laser.output();
    port = portOf(*l);
  }
  const std::string url = "udp://127.0.0.1:" + std::to_string(port);

  // A robot with the wrong key: its requests fail the laser robot's check.
  {
    ChildProcess stranger({AUTOCHROMA_BINARY, "freespace-drive", "--world", kWorld, "--model-from",
                           url, "--signing-key", dir + "/wrong", "--model-timeout", "60", "--out",
                           dir + "/stranger"});
    ASSERT_TRUE(stranger.started());
    ASSERT_TRUE(laser.waitForLine("signature failed", 30s)) << laser.output();
    stranger.signal(SIGTERM);
    const int status = stranger.wait();
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 1) << stranger.output();
    EXPECT_NE(stranger.output().find("no signed free-space model"), std::string::npos)
        << stranger.output();
  }

  ChildProcess camera({AUTOCHROMA_BINARY, "freespace-drive", "--world", kWorld, "--sensing",
                       "camera", "--model-from", url, "--signing-key", dir + "/key",
                       "--model-timeout", "90", "--legs", "2", "--max-time", "90", "--out",
                       dir + "/camera"});
  ASSERT_TRUE(camera.started());
  const int camera_status = camera.wait();
  const std::string& out = camera.output();
  EXPECT_NE(out.find("received a signed FreeSpaceModel"), std::string::npos) << out;
  EXPECT_NE(out.find("completed, 2/2 waypoints, 0 collisions"), std::string::npos) << out;
  EXPECT_TRUE(WIFEXITED(camera_status) && WEXITSTATUS(camera_status) == 0) << out;
  EXPECT_TRUE(std::filesystem::exists(dir + "/camera/drive.png"));

  // Having served one model, the laser robot stops by itself.
  const int laser_status = laser.wait();
  EXPECT_TRUE(WIFEXITED(laser_status) && WEXITSTATUS(laser_status) == 0) << laser.output();
  EXPECT_NE(laser.output().find("1 models sent"), std::string::npos) << laser.output();
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace autochroma
