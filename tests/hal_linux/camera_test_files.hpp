// Image and video files for the video camera's tests, in a fresh temporary
// directory removed at the end: solid-colour frames whose YCbCr values the
// tests know.
#pragma once

#include <gtest/gtest.h>
#include <stdlib.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <string>
#include <system_error>

#include "hal/ycbcr.hpp"

namespace autochroma::hal::linux_cameras::test_support {

// Frame n's colour, as RGB: distinct for n = 0..20.
inline std::array<int, 3> frameRgb(int n) {
  return {20 + 10 * n, 200 - 5 * n, (60 + 37 * n) % 256};
}

// The YCbCr bytes a frame of that colour should hold.
inline std::array<int, 3> frameYcbcr(int n) {
  const auto rgb = frameRgb(n);
  const auto ycc = hal::rgbToYcbcrExact(rgb[0], rgb[1], rgb[2]);
  return {static_cast<int>(std::lround(ycc[0])), static_cast<int>(std::lround(ycc[1])),
          static_cast<int>(std::lround(ycc[2]))};
}

inline cv::Mat solidBgr(int width, int height, const std::array<int, 3>& rgb) {
  return cv::Mat(height, width, CV_8UC3, cv::Scalar(rgb[2], rgb[1], rgb[0]));
}

class TempDir {
 public:
  TempDir() {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "camera_test.XXXXXX";
    if (::mkdtemp(pattern.data()) != nullptr) path_ = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    if (!path_.empty()) std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  std::string path(const std::string& name) const { return (path_ / name).string(); }
  std::string dir(const std::string& name) const {
    std::filesystem::create_directories(path_ / name);
    return path(name);
  }
  // A PNG of frame n's colour.
  void writePng(const std::string& name, int n, int width = 32, int height = 24) const {
    ASSERT_TRUE(cv::imwrite(path(name), solidBgr(width, height, frameRgb(n)))) << name;
  }
  void writeText(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
  }

 private:
  std::filesystem::path path_;
};

}  // namespace autochroma::hal::linux_cameras::test_support
