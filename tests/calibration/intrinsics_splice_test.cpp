// Writing a calibration into a robot description's text: only the camera's
// intrinsics block changes, the user's comments and layout elsewhere stay
// byte for byte, braces in comments and strings do not confuse it, and the
// result must pass robot_file::parseRobot before the file is replaced.
#include "calibration/intrinsics_splice.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "base/atomic_file.hpp"
#include "robot/robot_file.hpp"
#include "support/calibration_views.hpp"

namespace autochroma::calibration {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

CameraCalibration calibration640() {
  CameraCalibration c;
  c.fx = 612.3456;
  c.fy = 611.25;
  c.cx = 321.5;
  c.cy = 238.75;
  c.k1 = -0.2312345;
  c.k2 = 0.0612;
  c.p1 = 1.25e-4;
  c.p2 = -3e-5;
  c.k3 = 0;
  c.width_px = 640;
  c.height_px = 480;
  c.rms_px = 0.1234;
  return c;
}

const std::string kFields = intrinsicsFields(calibration640(), "a \"quoted\" note");

std::string turtlebotText() {
  return base::readFile(std::string(AUTOCHROMA_SOURCE_DIR) + "/robots/turtlebot3-pantilt.textproto")
      .value();
}

// A V4L2 robot whose camera block is `camera_block`.
std::string robotWith(const std::string& camera_block) {
  return "# my robot\nname: \"r\"\n" + camera_block +
         "\njoints {\n  dynamixel { port: \"/dev/x\" baud: 1000000 head { pan_id: 1 tilt_id: 2 } "
         "}\n"
         "  head_limits { pan_min_deg: -90 pan_max_deg: 90 tilt_min_deg: -45 tilt_max_deg: 30 }\n"
         "}\n";
}

const char* kCameraBody =
    "v4l2 { device: \"/dev/video0\" }\n  width_px: 640\n  height_px: 480\n  frame_rate_hz: 30\n"
    "  controls { exposure_ms: 10 gain: 1 white_balance_k: 4000 }\n  mount { height_m: 0.3 }";

TEST(IntrinsicsSplice, ReplacesOnlyTheBlockInTheExampleRobot) {
  const std::string before = turtlebotText();
  const auto after = spliceIntrinsics(before, "t.textproto", kFields);
  ASSERT_TRUE(after) << after.error();
  const std::string& text = after.value();
  // Everything up to the block's name and after its brace is the same bytes.
  const size_t start = before.find("intrinsics {");
  const size_t old_end = before.find('}', start) + 1;
  const size_t new_end = text.find("    note: \"a \\\"quoted\\\" note\"\n  }") +
                         std::string("    note: \"a \\\"quoted\\\" note\"\n  }").size();
  ASSERT_NE(start, std::string::npos);
  EXPECT_EQ(text.substr(0, start), before.substr(0, start));
  EXPECT_EQ(text.substr(new_end), before.substr(old_end));
  EXPECT_THAT(text, HasSubstr("  # Written by `autochroma calibrate --images DIR"));
  EXPECT_THAT(text, HasSubstr("\n  intrinsics {\n    fx_px: 612.346\n    fy_px: 611.25\n"));
  EXPECT_THAT(text, Not(HasSubstr("nominal, not calibrated")));

  const auto robot = robot_file::parseRobot(text, "t.textproto");
  ASSERT_TRUE(robot) << robot.error();
  const robot::Intrinsics& k = robot.value().camera().intrinsics();
  EXPECT_NEAR(k.fx_px(), 612.3456, 1e-3);
  EXPECT_NEAR(k.k1(), -0.2312345, 1e-6);
  EXPECT_NEAR(k.p1(), 1.25e-4, 1e-9);
  EXPECT_EQ(k.width_px(), 640);
  EXPECT_EQ(k.height_px(), 480);
  EXPECT_NEAR(k.rms_reprojection_px(), 0.1234, 1e-9);
  EXPECT_EQ(k.note(), "a \"quoted\" note");
  // The rest of the description is what it was.
  const auto original = robot_file::parseRobot(before, "t.textproto");
  ASSERT_TRUE(original);
  EXPECT_EQ(robot.value().camera().v4l2().device(), original.value().camera().v4l2().device());
  EXPECT_EQ(robot.value().joints().DebugString(), original.value().joints().DebugString());
}

TEST(IntrinsicsSplice, AddsTheBlockBeforeTheCamerasClosingBrace) {
  const std::string before = robotWith(std::string("camera {\n  ") + kCameraBody + "\n}");
  const auto after = spliceIntrinsics(before, "r", kFields);
  ASSERT_TRUE(after) << after.error();
  EXPECT_THAT(after.value(),
              HasSubstr("mount { height_m: 0.3 }\n  intrinsics {\n    fx_px: 612.346\n"));
  EXPECT_THAT(after.value(), HasSubstr("    note: \"a \\\"quoted\\\" note\"\n  }\n}\n"));
  const auto robot = robot_file::parseRobot(after.value(), "r");
  ASSERT_TRUE(robot) << robot.error() << "\n" << after.value();
  EXPECT_NEAR(robot.value().camera().intrinsics().cy_px(), 238.75, 1e-9);
}

TEST(IntrinsicsSplice, AddsToACameraBlockOnOneLine) {
  const std::string before = robotWith(
      "camera { v4l2 { device: \"/dev/video0\" } width_px: 640 height_px: 480 frame_rate_hz: 30 "
      "controls { exposure_ms: 10 gain: 1 white_balance_k: 4000 } mount { height_m: 0.3 } }");
  const auto after = spliceIntrinsics(before, "r", kFields);
  ASSERT_TRUE(after) << after.error();
  const auto robot = robot_file::parseRobot(after.value(), "r");
  ASSERT_TRUE(robot) << robot.error() << "\n" << after.value();
  EXPECT_NEAR(robot.value().camera().intrinsics().fx_px(), 612.346, 1e-9);
}

TEST(IntrinsicsSplice, BracesAndNamesInCommentsAndStringsAreNotBlocks) {
  const std::string before = robotWith(
      "camera {  # camera { intrinsics { fx_px: 1 } }\n"
      "  " +
      std::string(kCameraBody) +
      "\n  # intrinsics { this is a comment, not the block }\n"
      "  intrinsics: <\n    fx_px: 500 fy_px: 500 cx_px: 320 cy_px: 240\n"
      "    width_px: 640 height_px: 480 note: \"a } and a { in a note, # not a comment\"\n  >\n"
      "}");
  const auto after = spliceIntrinsics(before, "r", kFields);
  ASSERT_TRUE(after) << after.error();
  EXPECT_THAT(after.value(), HasSubstr("# camera { intrinsics { fx_px: 1 } }\n"));
  EXPECT_THAT(after.value(), HasSubstr("# intrinsics { this is a comment, not the block }\n"));
  EXPECT_THAT(after.value(), Not(HasSubstr("a } and a {")));
  const auto robot = robot_file::parseRobot(after.value(), "r");
  ASSERT_TRUE(robot) << robot.error() << "\n" << after.value();
  EXPECT_NEAR(robot.value().camera().intrinsics().fx_px(), 612.346, 1e-9);
}

TEST(IntrinsicsSplice, NoCameraBlockIsAnError) {
  const auto r =
      spliceIntrinsics("name: \"x\"\n# camera { }\njoints { sim {} }\n", "x.textproto", kFields);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error(),
            "x.textproto: no top-level camera { ... } block to write the intrinsics into");
  EXPECT_FALSE(spliceIntrinsics("camera { v4l2 {", "y", kFields));
}

TEST(IntrinsicsSplice, WritesTheFileOnlyWhenTheResultIsAValidRobot) {
  test_support::CalibrationDir dir;
  const std::string path = dir.path("robot.textproto");
  const std::string before = turtlebotText();
  ASSERT_TRUE(base::writeFileAtomically(
      path, std::span(reinterpret_cast<const uint8_t*>(before.data()), before.size())));

  // Calibrated at another size than the camera runs at: refused, untouched.
  CameraCalibration other = calibration640();
  other.width_px = 800;
  other.height_px = 600;
  const base::Status refused = writeIntrinsicsInto(path, other, "n");
  ASSERT_FALSE(refused);
  EXPECT_THAT(refused.error(), HasSubstr("not written: with the new intrinsics, " + path +
                                         ": camera.intrinsics.width_px: calibrated at 800x600"));
  EXPECT_EQ(base::readFile(path).value(), before);

  ASSERT_TRUE(writeIntrinsicsInto(path, calibration640(), "n"));
  const auto robot = robot_file::loadRobot(path);
  ASSERT_TRUE(robot) << robot.error();
  EXPECT_NEAR(robot.value().camera().intrinsics().fx_px(), 612.346, 1e-9);
  EXPECT_THAT(base::readFile(path).value(), HasSubstr("# The by-id link survives re-plugging"));

  const base::Status missing = writeIntrinsicsInto(dir.path("none.textproto"), other, "n");
  ASSERT_FALSE(missing);
  EXPECT_THAT(missing.error(), HasSubstr("--robot: cannot open " + dir.path("none.textproto")));
}

TEST(IntrinsicsSplice, ASimulatedCameraIsNotWritten) {
  test_support::CalibrationDir dir;
  const std::string path = dir.path("sim.textproto");
  const std::string text =
      base::readFile(std::string(AUTOCHROMA_SOURCE_DIR) + "/robots/sim-ers7.textproto").value();
  ASSERT_TRUE(base::writeFileAtomically(
      path, std::span(reinterpret_cast<const uint8_t*>(text.data()), text.size())));
  const base::Status s = writeIntrinsicsInto(path, calibration640(), "n");
  ASSERT_FALSE(s);
  EXPECT_THAT(s.error(), HasSubstr("camera.sim: a simulated camera takes its lens from the world"));
  EXPECT_EQ(base::readFile(path).value(), text);
}

}  // namespace
}  // namespace autochroma::calibration
