// Calibration on chessboards rendered through a known lens (pinhole plus
// Brown-Conrady k1, k2, tests/support/checkerboard_renderer.hpp): the fit
// must find the lens again, fx, fy, cx, cy within 1 % and k1 within 0.02;
// and the ways a set of photographs can be wrong fail with the file named.
#include "calibration/camera_calibration.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdio>

#include "calibration/board.hpp"
#include "calibration/board_detection.hpp"
#include "support/calibration_views.hpp"

namespace autochroma::calibration {
namespace {

using test_support::CalibrationDir;
using ::testing::HasSubstr;

BoardSpec board() {
  return parseBoard("9x6", 25).value();
}

// The views are rendered when a test first asks for them, once per process
// (ctest runs each test in a process of its own, and most need only a few).
class CalibrationTest : public ::testing::Test {
 protected:
  static void TearDownTestSuite() {
    delete files_;
    files_ = nullptr;
  }
  // The first `count` of the fifteen views.
  static std::vector<std::string> views(size_t count = 15) {
    if (files_ == nullptr) files_ = new CalibrationDir;
    const auto poses = test_support::calibrationPoses();
    std::vector<std::string> paths;
    for (size_t i = 0; i < count && i < poses.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "view_%02zu.png", i);
      if (i >= rendered_) {
        files_->writeGrey(name, 640, 480,
                          test_support::renderBoard(test_support::trueLens(), {}, poses[i]));
        rendered_ = i + 1;
      }
      paths.push_back(files_->path(name));
    }
    return paths;
  }
  static CalibrationDir* files_;
  static size_t rendered_;
};
size_t CalibrationTest::rendered_ = 0;
CalibrationDir* CalibrationTest::files_ = nullptr;

TEST_F(CalibrationTest, FindsTheRenderedLensAgain) {
  const auto found = detectBoards(views(), board());
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(found.value().found(), 15) << ::testing::PrintToString(found.value().missed());
  EXPECT_EQ(found.value().width_px, 640);
  EXPECT_EQ(found.value().height_px, 480);
  const auto result = calibrate(found.value(), board(), {});
  ASSERT_TRUE(result) << result.error();
  const CameraCalibration& c = result.value();
  const test_support::TrueLens truth = test_support::trueLens();
  std::printf(
      "recovered fx %.3f (%.3f) fy %.3f (%.3f) cx %.3f (%.3f) cy %.3f (%.3f)\n"
      "          k1 %.5f (%.5f) k2 %.5f (%.5f) p1 %.6f p2 %.6f, RMS %.4f px\n",
      c.fx, truth.fx, c.fy, truth.fy, c.cx, truth.cx, c.cy, truth.cy, c.k1, truth.k1, c.k2,
      truth.k2, c.p1, c.p2, c.rms_px);
  EXPECT_NEAR(c.fx, truth.fx, 0.01 * truth.fx);
  EXPECT_NEAR(c.fy, truth.fy, 0.01 * truth.fy);
  EXPECT_NEAR(c.cx, truth.cx, 0.01 * truth.cx);
  EXPECT_NEAR(c.cy, truth.cy, 0.01 * truth.cy);
  EXPECT_NEAR(c.k1, truth.k1, 0.02);
  EXPECT_NEAR(c.k2, truth.k2, 0.05);
  EXPECT_NEAR(c.p1, 0.0, 0.002);
  EXPECT_NEAR(c.p2, 0.0, 0.002);
  EXPECT_EQ(c.k3, 0.0);  // held
  EXPECT_FALSE(c.k3_fitted);
  EXPECT_LT(c.rms_px, 0.2);  // rendered corners: sub-pixel everywhere
  EXPECT_EQ(c.views.size(), 15u);
  for (const ViewFit& v : c.views)
    EXPECT_LT(v.rms_px, 0.3) << v.file;
  EXPECT_EQ(c.width_px, 640);
  EXPECT_TRUE(c.missed.empty());
}

TEST_F(CalibrationTest, TooFewViewsSaysHowManyAndWhichFilesFailed) {
  CalibrationDir few;
  const std::string dir = few.dir("few");
  auto poses = test_support::calibrationPoses();
  poses.resize(4);
  few.renderViews("few", test_support::trueLens(), {}, poses);
  few.writeGrey("few/blank.png", 640, 480, std::vector<uint8_t>(640 * 480, 128));
  const auto found = detectBoards(calibrationImages(dir).value(), board());
  ASSERT_TRUE(found) << found.error();
  const auto result = calibrate(found.value(), board(), {});
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error(),
              HasSubstr("only 4 of 5 images show the 9x6 board (at least 10 needed)"));
  EXPECT_THAT(result.error(), HasSubstr("not found in " + dir + "/blank.png"));
}

TEST_F(CalibrationTest, NoBoardAnywhereHintsAtTheInnerCornerCount) {
  // The rendered 9x6 board searched for as 10x7 (its squares, not its corners).
  const auto found = detectBoards(views(3), parseBoard("10x7", 25).value());
  ASSERT_TRUE(found) << found.error();
  EXPECT_EQ(found.value().found(), 0);
  const auto result = calibrate(found.value(), parseBoard("10x7", 25).value(), {});
  ASSERT_FALSE(result);
  EXPECT_THAT(result.error(), HasSubstr("no image of 3 shows the 10x7 board"));
  EXPECT_THAT(result.error(), HasSubstr("a board of 10 x 7 squares is 9x6"));
  EXPECT_THAT(result.error(), HasSubstr("view_00.png"));
}

TEST_F(CalibrationTest, ImagesOfAnotherSizeAreAnErrorNamingBoth) {
  CalibrationDir mixed;
  std::vector<std::string> files = views(2);
  mixed.writeGrey("small.png", 320, 240, std::vector<uint8_t>(320 * 240, 100));
  files.push_back(mixed.path("small.png"));
  const auto found = detectBoards(files, board());
  ASSERT_FALSE(found);
  EXPECT_THAT(found.error(), HasSubstr(mixed.path("small.png") + ": 320x240, but "));
  EXPECT_THAT(found.error(),
              HasSubstr("view_00.png is 640x480: calibrate from images of one size"));
}

TEST_F(CalibrationTest, AnUnreadableImageIsAnErrorNamingIt) {
  CalibrationDir bad;
  bad.writeText("broken.png", "this is not a PNG");
  std::vector<std::string> files = views(1);
  files.push_back(bad.path("broken.png"));
  const auto found = detectBoards(files, board());
  ASSERT_FALSE(found);
  EXPECT_EQ(found.error(), bad.path("broken.png") +
                               ": not an image OpenCV can decode (or truncated, or unreadable)");
}

TEST_F(CalibrationTest, TheCornersPictureIsWritten) {
  const auto found = detectBoards(views(1), board());
  ASSERT_TRUE(found);
  ASSERT_TRUE(found.value().views[0].found);
  CalibrationDir out;
  const std::string png = out.path("corners.png");
  ASSERT_TRUE(writeCornersPicture(found.value().views[0], board(), png));
  const cv::Mat picture = cv::imread(png, cv::IMREAD_COLOR);
  ASSERT_FALSE(picture.empty());
  EXPECT_GE(picture.cols, 640);  // the 640-px view inside its labelled margins
  // Drawn in colour over a grey image: some pixel is no longer grey.
  bool coloured = false;
  for (int y = 0; y < picture.rows && !coloured; ++y) {
    for (int x = 0; x < picture.cols && !coloured; ++x) {
      const cv::Vec3b p = picture.at<cv::Vec3b>(y, x);
      coloured = p[0] != p[1] || p[1] != p[2];
    }
  }
  EXPECT_TRUE(coloured);
}

TEST(BoardSpecTest, ParsesInnerCornersAndRefusesTheRest) {
  const auto b = parseBoard("9x6", 25);
  ASSERT_TRUE(b);
  EXPECT_EQ(b.value().columns, 9);
  EXPECT_EQ(b.value().rows, 6);
  EXPECT_EQ(b.value().corners(), 54);
  EXPECT_TRUE(parseBoard("7X5", 30));
  for (const char* bad :
       {"", "9", "9x", "x6", "9x6x2", "9-6", "1x6", "9x65", "a9x6", "9x6 ", "-9x6", "9.5x6"}) {
    const auto r = parseBoard(bad, 25);
    ASSERT_FALSE(r) << bad;
    EXPECT_THAT(r.error(), HasSubstr("--board '" + std::string(bad) + "': not COLUMNSxROWS"));
  }
  EXPECT_THAT(parseBoard("9x6", 0).error(), HasSubstr("--square-mm"));
  EXPECT_THAT(parseBoard("9x6", -3).error(), HasSubstr("--square-mm"));
}

}  // namespace
}  // namespace autochroma::calibration
