// Image files through OpenCV: a PNG written by writePng reads back as the same
// picture in YCbCr, other formats decode too, and every bad file is an error
// that names it.
#include "vision/image_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "base/random.hpp"
#include "vision/color_space.hpp"

namespace autochroma::vision {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

std::string readBytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

void writeBytes(const fs::path& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  ASSERT_TRUE(out.good()) << path;
}

// Random colours, plus the corners of the RGB cube where clamping matters.
RgbImage testImage(int w, int h, uint64_t seed) {
  RgbImage image(w, h);
  base::Random rng(seed);
  for (uint8_t& v : image.rgb)
    v = static_cast<uint8_t>(rng.below(256));
  const Color3 corners[] = {{{0, 0, 0}},   {{255, 255, 255}}, {{255, 0, 0}},   {{0, 255, 0}},
                            {{0, 0, 255}}, {{255, 255, 0}},   {{0, 255, 255}}, {{255, 0, 255}}};
  for (int i = 0; i < 8 && i < w * h; ++i) {
    uint8_t* p = image.at(i % w, i / w);
    for (int ch = 0; ch < 3; ++ch)
      p[ch] = corners[i][ch];
  }
  return image;
}

class ImageIo : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string pattern = ::testing::TempDir();
    if (pattern.empty() || pattern.back() != '/') pattern += '/';
    pattern += "image_io_test.XXXXXX";
    ASSERT_NE(::mkdtemp(pattern.data()), nullptr) << pattern;
    dir_ = pattern;
  }
  void TearDown() override {
    std::error_code ec;
    if (!dir_.empty()) fs::remove_all(dir_, ec);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  fs::path dir_;
};

TEST_F(ImageIo, PngRoundTripGivesTheSameColoursInYcbcr) {
  const RgbImage image = testImage(7, 5, 3);
  const std::string file = path("round.png");
  const auto written = writePng(image, file);
  ASSERT_TRUE(written) << written.error();
  EXPECT_EQ(readBytes(file).substr(1, 3), "PNG");

  const auto frame = readImageAsFrame(file);
  ASSERT_TRUE(frame) << frame.error();
  ASSERT_EQ(frame.value().width_px, 7);
  ASSERT_EQ(frame.value().height_px, 5);
  ASSERT_EQ(frame.value().pixels.size(), 7U * 5U * 3U);
  for (int y = 0; y < 5; ++y) {
    for (int x = 0; x < 7; ++x) {
      const uint8_t* f = frame.value().pixel(x, y);
      const uint8_t* o = image.at(x, y);
      const Color3 original{{o[0], o[1], o[2]}};
      const Color3 ycbcr{{f[0], f[1], f[2]}};
      // PNG is lossless, so the frame holds exactly the camera's conversion...
      EXPECT_EQ(ycbcr, rgbToYcbcr(original)) << "x " << x << " y " << y;
      // ...and converting back is within the 8-bit round-trip limit.
      const Color3 back = ycbcrToRgb(ycbcr);
      for (int ch = 0; ch < 3; ++ch) {
        EXPECT_LE(std::abs(back[ch] - original[ch]), 2)
            << "x " << x << " y " << y << " channel " << ch;
      }
    }
  }
}

TEST_F(ImageIo, WritePngReplacesAnExistingFile) {
  const std::string file = path("twice.png");
  ASSERT_TRUE(writePng(testImage(4, 4, 1), file));
  ASSERT_TRUE(writePng(testImage(2, 3, 2), file));
  const auto frame = readImageAsFrame(file);
  ASSERT_TRUE(frame) << frame.error();
  EXPECT_EQ(frame.value().width_px, 2);
  EXPECT_EQ(frame.value().height_px, 3);
}

TEST_F(ImageIo, WritePngIntoAMissingDirectoryNamesThePath) {
  const std::string file = path("no/such/dir/out.png");
  const auto written = writePng(testImage(2, 2, 1), file);
  ASSERT_FALSE(written);
  EXPECT_THAT(written.error(), HasSubstr(file));
}

TEST_F(ImageIo, ReadsOtherFormatsToo) {
  // A binary PPM (P6), 2 x 1: red then blue.
  const std::string file = path("tiny.ppm");
  writeBytes(file, std::string("P6\n2 1\n255\n\xff\x00\x00\x00\x00\xff", 17));
  const auto frame = readImageAsFrame(file);
  ASSERT_TRUE(frame) << frame.error();
  ASSERT_EQ(frame.value().width_px, 2);
  ASSERT_EQ(frame.value().height_px, 1);
  const uint8_t* red = frame.value().pixel(0, 0);
  const uint8_t* blue = frame.value().pixel(1, 0);
  EXPECT_EQ((Color3{{red[0], red[1], red[2]}}), rgbToYcbcr(Color3{{255, 0, 0}}));
  EXPECT_EQ((Color3{{blue[0], blue[1], blue[2]}}), rgbToYcbcr(Color3{{0, 0, 255}}));
}

TEST_F(ImageIo, MissingFileIsAnErrorNamingIt) {
  const std::string file = path("missing.png");
  const auto frame = readImageAsFrame(file);
  ASSERT_FALSE(frame);
  EXPECT_THAT(frame.error(), HasSubstr(file));
}

TEST_F(ImageIo, EmptyFileIsAnErrorNamingIt) {
  const std::string file = path("empty.png");
  writeBytes(file, "");
  const auto frame = readImageAsFrame(file);
  ASSERT_FALSE(frame);
  EXPECT_THAT(frame.error(), HasSubstr(file));
}

TEST_F(ImageIo, GarbageIsAnErrorNamingIt) {
  const std::string file = path("garbage.png");
  writeBytes(file, "this is not an image, whatever its name says\n\x01\x02\x03\xfe\xff");
  const auto frame = readImageAsFrame(file);
  ASSERT_FALSE(frame);
  EXPECT_THAT(frame.error(), HasSubstr(file));
}

TEST_F(ImageIo, TruncatedPngIsAnErrorNamingIt) {
  // Noise does not compress, so half the file cuts deep into the pixel data.
  const std::string whole = path("whole.png");
  ASSERT_TRUE(writePng(testImage(64, 48, 9), whole));
  const std::string bytes = readBytes(whole);
  ASSERT_GT(bytes.size(), 64U * 48U * 3U / 2U);
  const std::string file = path("half.png");
  writeBytes(file, bytes.substr(0, bytes.size() / 2));
  const auto frame = readImageAsFrame(file);
  ASSERT_FALSE(frame) << "decoded " << frame.value().width_px << " x " << frame.value().height_px;
  EXPECT_THAT(frame.error(), HasSubstr(file));
}

TEST_F(ImageIo, DirectoryIsAnErrorNamingIt) {
  const auto frame = readImageAsFrame(dir_.string());
  ASSERT_FALSE(frame);
  EXPECT_THAT(frame.error(), HasSubstr(dir_.string()));
}

}  // namespace
}  // namespace autochroma::vision
