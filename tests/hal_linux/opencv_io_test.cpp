// The OpenCV I/O plugin through its loader: it loads once, with this build's
// API version, decodes what imgcodecs decodes, and reports bad data and a
// missing video as one-line errors rather than crashing.
#include "opencv_io/opencv_io.hpp"

#include <gtest/gtest.h>

#include <string>

#include "vision/png_encoder.hpp"

namespace autochroma::opencv_io {
namespace {

TEST(OpenCvIoPlugin, LoadsOnceWithThisBuildsVersion) {
  const auto a = api();
  ASSERT_TRUE(a) << a.error();
  EXPECT_EQ(a.value()->version, kApiVersion);
  EXPECT_EQ(api().value(), a.value());  // the same, not loaded again
}

TEST(OpenCvIoPlugin, DecodesOurPngsBackInEveryMode) {
  const std::vector<uint8_t> rgb = {255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30};
  const auto png = vision::encodePng(2, 2, vision::PngColor::kRgb, rgb);
  ASSERT_TRUE(png);
  const auto color = decode(png.value(), ReadMode::kColor);
  ASSERT_TRUE(color) << color.error();
  EXPECT_EQ(color.value().width, 2);
  EXPECT_EQ(color.value().channels, 3);
  // B G R: the first pixel is pure red.
  EXPECT_EQ(color.value().pixels[0], 0);
  EXPECT_EQ(color.value().pixels[2], 255);
  const auto gray = decode(png.value(), ReadMode::kGray);
  ASSERT_TRUE(gray) << gray.error();
  EXPECT_EQ(gray.value().channels, 1);
  EXPECT_EQ(gray.value().pixels.size(), 4U);
}

TEST(OpenCvIoPlugin, GarbageAndMissingFilesAreErrors) {
  const auto garbage = decode(std::string("not a picture at all"), ReadMode::kColor);
  ASSERT_FALSE(garbage);
  EXPECT_NE(garbage.error().find("not an image"), std::string::npos) << garbage.error();
  const auto missing = read("/nonexistent/x.png", ReadMode::kColor);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().find("/nonexistent/x.png"), std::string::npos) << missing.error();
  std::string error;
  EXPECT_EQ(api().value()->open_video("/nonexistent/x.avi", &error), nullptr);
  EXPECT_NE(error.find("/nonexistent/x.avi"), std::string::npos) << error;
}

}  // namespace
}  // namespace autochroma::opencv_io
