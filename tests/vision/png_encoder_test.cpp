// Our PNG encoder against the specification's layout and against OpenCV's
// decoder as an oracle: every pixel back as written, grey and colour, at
// sizes that end rows oddly, and bad sizes refused.
#include "vision/png_encoder.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgcodecs.hpp>

#include "base/random.hpp"

namespace autochroma::vision {
namespace {

uint32_t be32(const std::vector<uint8_t>& b, size_t at) {
  return (uint32_t{b[at]} << 24) | (uint32_t{b[at + 1]} << 16) | (uint32_t{b[at + 2]} << 8) |
         b[at + 3];
}

TEST(PngEncoder, SignatureAndHeaderAreThoseOfTheSpecification) {
  const std::vector<uint8_t> px = {10, 20, 30, 40, 50, 60};
  const auto png = encodePng(2, 1, PngColor::kRgb, px);
  ASSERT_TRUE(png) << png.error();
  const std::vector<uint8_t>& b = png.value();
  const std::vector<uint8_t> signature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
  EXPECT_TRUE(std::equal(signature.begin(), signature.end(), b.begin()));
  EXPECT_EQ(be32(b, 8), 13U);  // IHDR's length
  EXPECT_EQ(std::string(b.begin() + 12, b.begin() + 16), "IHDR");
  EXPECT_EQ(be32(b, 16), 2U);
  EXPECT_EQ(be32(b, 20), 1U);
  EXPECT_EQ(b[24], 8);  // bit depth
  EXPECT_EQ(b[25], 2);  // truecolour
  EXPECT_EQ(std::string(b.end() - 8, b.end() - 4), "IEND");
  EXPECT_EQ(be32(b, b.size() - 4), 0xAE426082U);  // IEND's CRC, fixed by the spec
}

void roundTrip(int w, int h, PngColor color, uint64_t seed) {
  const int channels = color == PngColor::kRgb ? 3 : 1;
  base::Random rng(seed);
  std::vector<uint8_t> px(static_cast<size_t>(w * h * channels));
  for (size_t i = 0; i < px.size(); ++i)
    px[i] = static_cast<uint8_t>(i % 7 == 0 ? rng.below(256) : (i * 13) & 0xFF);
  const auto png = encodePng(w, h, color, px);
  ASSERT_TRUE(png) << png.error();
  const cv::Mat decoded = cv::imdecode(png.value(), cv::IMREAD_UNCHANGED);
  ASSERT_FALSE(decoded.empty());
  ASSERT_EQ(decoded.cols, w);
  ASSERT_EQ(decoded.rows, h);
  ASSERT_EQ(decoded.channels(), channels);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      for (int c = 0; c < channels; ++c) {
        // OpenCV gives BGR; ours is RGB.
        const int oc = channels == 3 ? 2 - c : 0;
        ASSERT_EQ(decoded.ptr<uint8_t>(y)[x * channels + oc],
                  px[static_cast<size_t>((y * w + x) * channels + c)])
            << x << "," << y << " channel " << c;
      }
    }
  }
}

TEST(PngEncoder, OpenCvDecodesEveryPixelBack) {
  roundTrip(1, 1, PngColor::kRgb, 1);
  roundTrip(208, 160, PngColor::kRgb, 2);
  roundTrip(13, 7, PngColor::kRgb, 3);
  roundTrip(1, 1, PngColor::kGray, 4);
  roundTrip(31, 9, PngColor::kGray, 5);
}

TEST(PngEncoder, RefusesSizesItCannotWrite) {
  const std::vector<uint8_t> px(12);
  EXPECT_FALSE(encodePng(0, 1, PngColor::kRgb, px));
  EXPECT_FALSE(encodePng(2, -1, PngColor::kRgb, px));
  EXPECT_FALSE(encodePng(1 << 16, 1, PngColor::kGray, px));
  const auto wrong = encodePng(3, 2, PngColor::kRgb, px);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().find("12 bytes for a 3x2 image of 3 channel(s)"), std::string::npos)
      << wrong.error();
  EXPECT_TRUE(encodePng(2, 2, PngColor::kRgb, std::vector<uint8_t>(12)));
}

}  // namespace
}  // namespace autochroma::vision
