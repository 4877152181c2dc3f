// `autochroma calibrate` through the real executable: rendered chessboard
// views in, the lens printed, the report and the corners picture written,
// the robot description's intrinsics replaced with its comments kept (and
// refused, the file untouched, when the sizes disagree); and every bad input
// failing with the exit code and a message naming the option or the file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "base/atomic_file.hpp"
#include "robot/robot_file.hpp"
#include "support/calibration_views.hpp"

#ifndef AUTOCHROMA_BINARY
#error "AUTOCHROMA_BINARY must name the autochroma executable"
#endif

namespace autochroma {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

struct RunResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string quote(const std::string& s) {
  std::string q = "'";
  for (const char c : s)
    q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string describe(const RunResult& r) {
  return "exit " + std::to_string(r.exit_code) + "\n--- stdout\n" + r.out + "--- stderr\n" + r.err;
}

class CalibrateCli : public ::testing::Test {
 protected:
  RunResult run(const std::vector<std::string>& args) const {
    std::string command = quote(AUTOCHROMA_BINARY) + " calibrate";
    for (const std::string& a : args)
      command += " " + quote(a);
    command += " >" + quote(files_.path("stdout.txt")) + " 2>" + quote(files_.path("stderr.txt"));
    const int status = std::system(command.c_str());
    RunResult r;
    if (status != -1 && WIFEXITED(status)) r.exit_code = WEXITSTATUS(status);
    r.out = base::readFile(files_.path("stdout.txt")).value();
    r.err = base::readFile(files_.path("stderr.txt")).value();
    return r;
  }
  // Twelve rendered views and a blank frame, in DIR/views.
  std::string views() const {
    auto poses = test_support::calibrationPoses();
    poses.resize(12);
    files_.renderViews("views", test_support::trueLens(), {}, poses);
    files_.writeGrey("views/zz_blank.png", 640, 480, std::vector<uint8_t>(640 * 480, 128));
    return files_.path("views");
  }
  std::string copyOfRobot(const std::string& name, const std::string& from_text) const {
    const std::string path = files_.path(name);
    std::ofstream(path) << from_text;
    return path;
  }

  test_support::CalibrationDir files_;
};

TEST_F(CalibrateCli, CalibratesReportsAndWritesTheRobotsIntrinsics) {
  const std::string images = views();
  const std::string example =
      base::readFile(std::string(AUTOCHROMA_SOURCE_DIR) + "/robots/turtlebot3-pantilt.textproto")
          .value();
  // The camera asks for 320x240: the 640x480 calibration does not fit it.
  std::string small = example;
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"width_px: 640", "width_px: 320"},
        {"height_px: 480", "height_px: 240"}}) {
    for (size_t at = small.find(from); at != std::string::npos; at = small.find(from, at))
      small.replace(at, from.size(), to);
  }
  const std::string small_robot = copyOfRobot("small.textproto", small);
  const RunResult refused = run({"--images", images, "--board", "9x6", "--square-mm", "25",
                                 "--robot", small_robot, "--out", files_.path("out1")});
  EXPECT_EQ(refused.exit_code, 1) << describe(refused);
  EXPECT_THAT(
      refused.err,
      HasSubstr("autochroma calibrate: not written: with the new intrinsics, " + small_robot +
                ": camera.intrinsics.width_px: calibrated at "
                "640x480 but the camera asks for 320x240"));
  EXPECT_EQ(base::readFile(small_robot).value(), small);

  const std::string robot = copyOfRobot("robot.textproto", example);
  const RunResult r = run({"--images", images, "--board", "9x6", "--square-mm", "25", "--robot",
                           robot, "--out", files_.path("out")});
  ASSERT_EQ(r.exit_code, 0) << describe(r);
  EXPECT_THAT(r.out, HasSubstr("calibrate: 12 of 13 images show the 9x6 board (25 mm squares), "
                               "640x480 px"));
  EXPECT_THAT(r.out, HasSubstr("  fx 6"));
  EXPECT_THAT(r.out, HasSubstr(" k1 -0.2"));
  EXPECT_THAT(r.out, HasSubstr("k3 0.0000 (held at 0)"));
  EXPECT_THAT(r.out, HasSubstr("RMS reprojection error 0."));
  EXPECT_THAT(r.out, HasSubstr("no board in: zz_blank.png"));
  EXPECT_THAT(r.out, HasSubstr("wrote camera.intrinsics into " + robot));
  for (const char* f : {"corners.png", "report.json", "report.md"})
    EXPECT_TRUE(std::filesystem::exists(files_.path(std::string("out/") + f))) << f;
  const std::string json = base::readFile(files_.path("out/report.json")).value();
  EXPECT_THAT(json, HasSubstr("\"views_used\":12"));
  EXPECT_THAT(json, HasSubstr("\"board_not_found\":[\"" + images + "/zz_blank.png\"]"));

  const std::string written = base::readFile(robot).value();
  EXPECT_THAT(written, HasSubstr("# The by-id link survives re-plugging"));
  EXPECT_THAT(written, HasSubstr("note: \"autochroma calibrate: 12 views of a 9x6 board, 25.0 mm "
                                 "squares, "));
  EXPECT_THAT(written, Not(HasSubstr("nominal, not calibrated")));
  const auto loaded = robot_file::loadRobot(robot);
  ASSERT_TRUE(loaded) << loaded.error();
  const robot::Intrinsics& k = loaded.value().camera().intrinsics();
  const test_support::TrueLens truth = test_support::trueLens();
  EXPECT_NEAR(k.fx_px(), truth.fx, 0.01 * truth.fx);
  EXPECT_NEAR(k.cy_px(), truth.cy, 0.01 * truth.cy);
  EXPECT_NEAR(k.k1(), truth.k1, 0.02);
  EXPECT_GT(k.rms_reprojection_px(), 0.0);
}

TEST_F(CalibrateCli, BadOptionsAreUsageErrors) {
  files_.dir("empty");
  struct Case {
    std::vector<std::string> args;
    std::string says;
  };
  const std::vector<Case> cases{
      {{"--images", files_.path("empty")},
       "needs --images DIR, --board COLUMNSxROWS and --square-mm"},
      {{"--images", files_.path("empty"), "--board", "9by6", "--square-mm", "25"},
       "--board '9by6': not COLUMNSxROWS of inner corners"},
      {{"--images", files_.path("empty"), "--board", "9x6", "--square-mm", "wide"},
       "--square-mm 'wide': not a positive number"},
      {{"--images", files_.path("empty"), "--board", "9x6", "--square-mm", "25", "--min-views",
        "1"},
       "--min-views"},
      {{"--images", files_.path("empty"), "--board", "9x6", "--square-mm", "25", "--colour"},
       "--colour"},
  };
  for (const Case& c : cases) {
    const RunResult r = run(c.args);
    EXPECT_EQ(r.exit_code, 2) << describe(r);
    EXPECT_THAT(r.err, HasSubstr(c.says)) << describe(r);
  }
}

TEST_F(CalibrateCli, BadImagesAreErrorsNamingTheFile) {
  const std::string empty = files_.dir("empty");
  const RunResult none = run({"--images", empty, "--board", "9x6", "--square-mm", "25"});
  EXPECT_EQ(none.exit_code, 1) << describe(none);
  EXPECT_THAT(none.err, HasSubstr("--images " + empty + ": no images in it"));

  const RunResult missing =
      run({"--images", files_.path("nowhere"), "--board", "9x6", "--square-mm", "25"});
  EXPECT_EQ(missing.exit_code, 1) << describe(missing);
  EXPECT_THAT(missing.err, HasSubstr(files_.path("nowhere") + ": not a directory"));

  files_.dir("broken");
  files_.writeGrey("broken/a.png", 64, 48, std::vector<uint8_t>(64 * 48, 128));
  files_.writeText("broken/b.png", "not a PNG");
  const RunResult broken =
      run({"--images", files_.path("broken"), "--board", "9x6", "--square-mm", "25"});
  EXPECT_EQ(broken.exit_code, 1) << describe(broken);
  EXPECT_THAT(broken.err,
              HasSubstr(files_.path("broken/b.png") + ": not an image OpenCV can decode"));

  files_.dir("blank");
  files_.writeGrey("blank/a.png", 64, 48, std::vector<uint8_t>(64 * 48, 128));
  files_.writeGrey("blank/b.png", 64, 48, std::vector<uint8_t>(64 * 48, 90));
  const RunResult blank =
      run({"--images", files_.path("blank"), "--board", "9x6", "--square-mm", "25"});
  EXPECT_EQ(blank.exit_code, 1) << describe(blank);
  EXPECT_THAT(blank.err, HasSubstr("no image of 2 shows the 9x6 board (at least 10 needed"));
  EXPECT_THAT(blank.err, HasSubstr("not found in " + files_.path("blank/a.png")));

  const RunResult no_robot = run({"--images", files_.path("blank"), "--board", "9x6", "--square-mm",
                                  "25", "--robot", files_.path("none.textproto")});
  EXPECT_EQ(no_robot.exit_code, 1) << describe(no_robot);
  EXPECT_THAT(no_robot.err, HasSubstr("--robot: cannot open " + files_.path("none.textproto")));
}

}  // namespace
}  // namespace autochroma
