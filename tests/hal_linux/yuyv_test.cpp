// YUYV to YCbCr 4:4:4, pinned by bytes computed by hand from BT.601's
// quantisation (Y = 16 + 219 E'Y, C = 128 + 224 E'C limited; Y = 255 E'Y,
// C = 128 + 255 E'C full), and the layouts a driver may hand over.
#include "linux/yuyv.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hal/ycbcr.hpp"

namespace autochroma::hal::linux_cameras {
namespace {

using ::testing::HasSubstr;

std::array<int, 3> px(const hal::Frame& f, int x, int y) {
  const uint8_t* p = f.pixel(x, y);
  return {p[0], p[1], p[2]};
}

// Two rows of two pairs, each row padded to 12 bytes with 0xEE.
std::vector<uint8_t> goldenBuffer() {
  return {
      16, 128, 235, 128, 100, 200, 126, 60,  0xEE, 0xEE, 0xEE, 0xEE,  // row 0
      0,  16,  255, 240, 50,  100, 200, 180, 0xEE, 0xEE, 0xEE, 0xEE,  // row 1
  };
}

TEST(Yuyv, LimitedRangeGoldenBytes) {
  const std::vector<uint8_t> buf = goldenBuffer();
  hal::Frame f;
  ASSERT_TRUE(yuyvToYcbcr({buf, 4, 2, 12}, YuvRange::kLimited, &f));
  ASSERT_EQ(f.width_px, 4);
  ASSERT_EQ(f.height_px, 2);
  // Y: (Y - 16) * 255 / 219; 100 -> 97.81, 126 -> 128.08, 50 -> 39.59, 200 -> 214.25.
  // C: 128 + (C - 128) * 255 / 224; 200 -> 209.96, 60 -> 50.59, 100 -> 96.13, 180 -> 187.20.
  EXPECT_EQ(px(f, 0, 0), (std::array<int, 3>{0, 128, 128}));    // limited black
  EXPECT_EQ(px(f, 1, 0), (std::array<int, 3>{255, 128, 128}));  // limited white
  EXPECT_EQ(px(f, 2, 0), (std::array<int, 3>{98, 210, 51}));
  EXPECT_EQ(px(f, 3, 0), (std::array<int, 3>{128, 210, 51}));  // the pair's chroma, replicated
  // Footroom and headroom saturate; C 16 and 240 (offsets -127.5, +127.5)
  // reach 0 and 255 alike.
  EXPECT_EQ(px(f, 0, 1), (std::array<int, 3>{0, 0, 255}));
  EXPECT_EQ(px(f, 1, 1), (std::array<int, 3>{255, 0, 255}));
  EXPECT_EQ(px(f, 2, 1), (std::array<int, 3>{40, 96, 187}));
  EXPECT_EQ(px(f, 3, 1), (std::array<int, 3>{214, 96, 187}));
}

TEST(Yuyv, LimitedRangeTablesAtTheirEnds) {
  const YuvRangeTables& t = yuvRangeTables(YuvRange::kLimited);
  EXPECT_EQ(t.luma[0], 0);
  EXPECT_EQ(t.luma[15], 0);
  EXPECT_EQ(t.luma[16], 0);
  EXPECT_EQ(t.luma[17], 1);     // 1.164
  EXPECT_EQ(t.luma[234], 254);  // 253.84
  EXPECT_EQ(t.luma[235], 255);
  EXPECT_EQ(t.luma[255], 255);
  EXPECT_EQ(t.chroma[0], 0);
  EXPECT_EQ(t.chroma[127], 127);  // -1.14
  EXPECT_EQ(t.chroma[128], 128);
  EXPECT_EQ(t.chroma[129], 129);  // +1.14
  EXPECT_EQ(t.chroma[255], 255);
  for (int c = 1; c < 256; ++c) {
    EXPECT_GE(t.luma[c], t.luma[c - 1]) << c;  // monotonic: no colour swaps order
    EXPECT_GE(t.chroma[c], t.chroma[c - 1]) << c;
  }
}

// The primaries and a few colours encoded by BT.601's limited-range formulas,
// converted, land within 1.1 codes of the same colours' exact full-range
// encoding: the limited code's own rounding (half a code, 0.58 full-range
// codes) plus the final rounding (half a code).
TEST(Yuyv, LimitedRangeColoursMatchTheFullRangeEncodingOfTheSameRgb) {
  const std::array<std::array<double, 3>, 8> rgb{{{255, 0, 0},
                                                  {0, 255, 0},
                                                  {0, 0, 255},
                                                  {255, 255, 0},
                                                  {0, 255, 255},
                                                  {255, 0, 255},
                                                  {128, 128, 128},
                                                  {250, 120, 20}}};
  for (const auto& c : rgb) {
    const double ey = (0.299 * c[0] + 0.587 * c[1] + 0.114 * c[2]) / 255.0;
    const double eb = (c[2] / 255.0 - ey) / 1.772;
    const double er = (c[0] / 255.0 - ey) / 1.402;
    const auto y = static_cast<uint8_t>(std::lround(16 + 219 * ey));
    const auto cb = static_cast<uint8_t>(std::lround(128 + 224 * eb));
    const auto cr = static_cast<uint8_t>(std::lround(128 + 224 * er));
    const std::vector<uint8_t> buf{y, cb, y, cr};
    hal::Frame f;
    ASSERT_TRUE(yuyvToYcbcr({buf, 2, 1, 4}, YuvRange::kLimited, &f));
    const auto full = hal::rgbToYcbcrExact(c[0], c[1], c[2]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(f.pixel(0, 0)[k], std::clamp(full[k], 0.0, 255.0), 1.1)
          << "rgb " << c[0] << "," << c[1] << "," << c[2] << " channel " << k;
    }
  }
}

TEST(Yuyv, FullRangeCopiesTheCodes) {
  const std::vector<uint8_t> buf = goldenBuffer();
  hal::Frame f;
  ASSERT_TRUE(yuyvToYcbcr({buf, 4, 2, 12}, YuvRange::kFull, &f));
  EXPECT_EQ(px(f, 0, 0), (std::array<int, 3>{16, 128, 128}));
  EXPECT_EQ(px(f, 1, 0), (std::array<int, 3>{235, 128, 128}));
  EXPECT_EQ(px(f, 2, 0), (std::array<int, 3>{100, 200, 60}));
  EXPECT_EQ(px(f, 3, 1), (std::array<int, 3>{200, 100, 180}));
}

TEST(Yuyv, PackedRowsAndAnUnpaddedLastRow) {
  std::vector<uint8_t> buf = goldenBuffer();
  // The last row may end right after its pixels: 12 + 8 bytes are enough.
  buf.resize(20);
  hal::Frame f;
  ASSERT_TRUE(yuyvToYcbcr({buf, 4, 2, 12}, YuvRange::kLimited, &f));
  EXPECT_EQ(px(f, 3, 1), (std::array<int, 3>{214, 96, 187}));
  // Packed (stride = 2 * width) gives the same pixels.
  const std::vector<uint8_t> packed{16, 128, 235, 128, 100, 200, 126, 60};
  hal::Frame g;
  ASSERT_TRUE(yuyvToYcbcr({packed, 4, 1, 8}, YuvRange::kLimited, &g));
  EXPECT_EQ(px(g, 2, 0), (std::array<int, 3>{98, 210, 51}));
}

TEST(Yuyv, ReusesTheFrameOfTheSameSize) {
  const std::vector<uint8_t> buf = goldenBuffer();
  hal::Frame f;
  ASSERT_TRUE(yuyvToYcbcr({buf, 4, 2, 12}, YuvRange::kLimited, &f));
  const uint8_t* before = f.pixels.data();
  ASSERT_TRUE(yuyvToYcbcr({buf, 4, 2, 12}, YuvRange::kLimited, &f));
  EXPECT_EQ(f.pixels.data(), before);
  ASSERT_TRUE(yuyvToYcbcr({buf, 2, 2, 12}, YuvRange::kLimited, &f));
  EXPECT_EQ(f.width_px, 2);
  EXPECT_EQ(f.pixels.size(), 2u * 2u * 3u);
}

TEST(Yuyv, BadLayoutsAreErrorsWithTheNumbers) {
  const std::vector<uint8_t> buf = goldenBuffer();
  hal::Frame f(1, 1);
  f.pixels[0] = 42;
  struct Case {
    YuyvImage image;
    const char* says;
  };
  const std::vector<Case> cases{
      {{buf, 3, 2, 12}, "the width must be even"},
      {{buf, 0, 2, 12}, "must be positive"},
      {{buf, 4, -1, 12}, "must be positive"},
      {{buf, 4, 2, 7}, "shorter than a row of 8 bytes"},
      {{std::span<const uint8_t>(buf).first(19), 4, 2, 12}, "holds 19 bytes, the rows need 20"},
      {{{}, 4, 2, 12}, "holds 0 bytes"},
      {{buf, 4, 1 << 30, size_t{1} << 62}, "too large"},
  };
  for (const Case& c : cases) {
    const base::Status s = yuyvToYcbcr(c.image, YuvRange::kLimited, &f);
    ASSERT_FALSE(s) << c.says;
    EXPECT_THAT(s.error(), HasSubstr(c.says));
    EXPECT_THAT(s.error(), HasSubstr("YUYV "));
  }
  // Untouched on error.
  EXPECT_EQ(f.width_px, 1);
  EXPECT_EQ(f.pixels[0], 42);
}

}  // namespace
}  // namespace autochroma::hal::linux_cameras
