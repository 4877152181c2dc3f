// Rendered calibration photographs written as PNGs into a temporary
// directory (removed at the end), for the calibration tests.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <system_error>
#include <vector>

#include "support/checkerboard_renderer.hpp"

namespace autochroma::test_support {

// The lens the calibration must find: off-centre, not quite square pixels,
// a barrel distortion of a few pixels at the corners.
inline TrueLens trueLens() {
  TrueLens l;
  l.fx = 610;
  l.fy = 604;
  l.cx = 326.5;
  l.cy = 235.0;
  l.k1 = -0.23;
  l.k2 = 0.06;
  return l;
}

class CalibrationDir {
 public:
  CalibrationDir() {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "calibration_test.XXXXXX";
    if (::mkdtemp(pattern.data()) != nullptr) root_ = pattern;
  }
  ~CalibrationDir() {
    std::error_code ec;
    if (!root_.empty()) std::filesystem::remove_all(root_, ec);
  }
  CalibrationDir(const CalibrationDir&) = delete;
  CalibrationDir& operator=(const CalibrationDir&) = delete;

  std::string path(const std::string& name) const { return (root_ / name).string(); }
  std::string dir(const std::string& name) const {
    std::filesystem::create_directories(root_ / name);
    return path(name);
  }
  // view_00.png ... in `sub`, one per pose.
  void renderViews(const std::string& sub, const TrueLens& lens, const Board& board,
                   const std::vector<BoardPose>& poses) const {
    dir(sub);
    for (size_t i = 0; i < poses.size(); ++i) {
      char name[32];
      std::snprintf(name, sizeof name, "/view_%02zu.png", i);
      writeGrey(sub + name, lens.width_px, lens.height_px, renderBoard(lens, board, poses[i]));
    }
  }
  void writeGrey(const std::string& name, int width, int height,
                 std::vector<uint8_t> pixels) const {
    const cv::Mat image(height, width, CV_8UC1, pixels.data());
    ASSERT_TRUE(cv::imwrite(path(name), image)) << name;
  }
  void writeText(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

 private:
  std::filesystem::path root_;
};

}  // namespace autochroma::test_support
