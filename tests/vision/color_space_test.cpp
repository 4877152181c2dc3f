#include "vision/color_space.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

namespace autochroma::vision {
namespace {

Color3 rgb(int r, int g, int b) {
  return Color3{{static_cast<uint8_t>(r), static_cast<uint8_t>(g), static_cast<uint8_t>(b)}};
}

std::string show(Color3 c) {
  std::ostringstream out;
  out << '{' << int{c[0]} << ',' << int{c[1]} << ',' << int{c[2]} << '}';
  return out.str();
}

// ---------------------------------------------------------------------------
// BT.601 full range (JFIF):
//   Y  =       0.299    R + 0.587    G + 0.114    B
//   Cb = 128 - 0.168736 R - 0.331264 G + 0.5      B
//   Cr = 128 + 0.5      R - 0.418688 G - 0.081312 B

TEST(ColorSpace, YcbcrOfWhiteAndBlack) {
  // White: Y = 255 (0.299 + 0.587 + 0.114) = 255; both chroma rows sum to 0 -> 128.
  EXPECT_EQ(rgbToYcbcr(rgb(255, 255, 255)), rgb(255, 128, 128));
  // Black: every term is zero, chroma sits at its offset 128.
  EXPECT_EQ(rgbToYcbcr(rgb(0, 0, 0)), rgb(0, 128, 128));
}

TEST(ColorSpace, YcbcrOfPrimaries) {
  // Red {255,0,0}: Y  = 0.299 * 255 = 76.245 -> 76
  //                Cb = 128 - 0.168736 * 255 = 128 - 43.02768 = 84.97 -> 85
  //                Cr = 128 + 0.5 * 255 = 255.5 -> 256, clamped to 255
  EXPECT_EQ(rgbToYcbcr(rgb(255, 0, 0)), rgb(76, 85, 255));
  // Green {0,255,0}: Y  = 0.587 * 255 = 149.685 -> 150
  //                  Cb = 128 - 0.331264 * 255 = 128 - 84.47232 = 43.53 -> 44
  //                  Cr = 128 - 0.418688 * 255 = 128 - 106.76544 = 21.23 -> 21
  EXPECT_EQ(rgbToYcbcr(rgb(0, 255, 0)), rgb(150, 44, 21));
  // Blue {0,0,255}: Y  = 0.114 * 255 = 29.07 -> 29
  //                 Cb = 128 + 0.5 * 255 = 255.5 -> 256, clamped to 255
  //                 Cr = 128 - 0.081312 * 255 = 128 - 20.73456 = 107.27 -> 107
  EXPECT_EQ(rgbToYcbcr(rgb(0, 0, 255)), rgb(29, 255, 107));
}

TEST(ColorSpace, YcbcrOfGreysIsAchromatic) {
  // Mid grey {128,128,128}: Y = 128 * 1.0 = 128, chroma 128 + 128 * 0 = 128.
  EXPECT_EQ(rgbToYcbcr(rgb(128, 128, 128)), rgb(128, 128, 128));
  for (int v = 0; v <= 255; ++v) {
    EXPECT_EQ(rgbToYcbcr(rgb(v, v, v)), rgb(v, 128, 128)) << "grey " << v;
    EXPECT_EQ(ycbcrToRgb(rgb(v, 128, 128)), rgb(v, v, v)) << "Y " << v;
  }
}

TEST(ColorSpace, RgbOfYcbcrHandCases) {
  // Inverse JFIF: R = Y + 1.402 Cr', G = Y - 0.344136 Cb' - 0.714136 Cr', B = Y + 1.772 Cb',
  // with Cb' = Cb - 128 and Cr' = Cr - 128.
  // {76,85,255}: Cb' = -43, Cr' = 127
  //   R = 76 + 178.054 = 254.05 -> 254
  //   G = 76 + 14.798 - 90.695 = 0.10 -> 0
  //   B = 76 - 76.196 = -0.20 -> 0
  EXPECT_EQ(ycbcrToRgb(rgb(76, 85, 255)), rgb(254, 0, 0));
  // {0,0,0}: Cb' = Cr' = -128: R = -179.5 -> 0, G = 44.05 + 91.41 = 135.46 -> 135,
  //   B = -226.8 -> 0 (clamping at 0).
  EXPECT_EQ(ycbcrToRgb(rgb(0, 0, 0)), rgb(0, 135, 0));
  // {255,255,255}: Cb' = Cr' = 127: R = 255 + 178.05 -> 255, G = 255 - 43.70 - 90.70 = 120.6
  //   -> 121, B = 255 + 225.0 -> 255 (clamping at 255).
  EXPECT_EQ(ycbcrToRgb(rgb(255, 255, 255)), rgb(255, 121, 255));
}

TEST(ColorSpace, RoundTripRgbYcbcrRgbWithinTwo) {
  int worst = 0;
  for (int r = 0; r <= 255; r += 5) {
    for (int g = 0; g <= 255; g += 5) {
      for (int b = 0; b <= 255; b += 5) {
        const Color3 start = rgb(r, g, b);
        const Color3 back = ycbcrToRgb(rgbToYcbcr(start));
        for (int ch = 0; ch < 3; ++ch) {
          const int err = std::abs(static_cast<int>(back[ch]) - static_cast<int>(start[ch]));
          worst = std::max(worst, err);
          ASSERT_LE(err, 2) << show(start) << " -> " << show(back) << " channel " << ch;
        }
      }
    }
  }
  // The conversion is not the identity by accident either: rounding loses something.
  EXPECT_GE(worst, 1);
}

// ---------------------------------------------------------------------------
// Seed 001 eq. 8: {r,g,b} * 255 / (r+g+b), rounded with std::lround (half away from zero).

TEST(ColorSpace, NormalizedRgbHandCases) {
  // {10,20,30}: scale = 255 / 60 = 4.25 (exact in binary)
  //   10 * 4.25 = 42.5 -> 43, 20 * 4.25 = 85, 30 * 4.25 = 127.5 -> 128
  EXPECT_EQ(rgbToNormalizedRgb(rgb(10, 20, 30)), rgb(43, 85, 128));
  // {1,1,2}: scale = 255 / 4 = 63.75: 63.75 -> 64, 63.75 -> 64, 127.5 -> 128
  EXPECT_EQ(rgbToNormalizedRgb(rgb(1, 1, 2)), rgb(64, 64, 128));
  // A pure primary keeps all 255 in its channel, whatever its intensity.
  EXPECT_EQ(rgbToNormalizedRgb(rgb(1, 0, 0)), rgb(255, 0, 0));
  EXPECT_EQ(rgbToNormalizedRgb(rgb(0, 200, 0)), rgb(0, 255, 0));
  EXPECT_EQ(rgbToNormalizedRgb(rgb(0, 0, 255)), rgb(0, 0, 255));
  // Intensity is discarded: {20,40,60} = 2 * {10,20,30} normalises identically.
  EXPECT_EQ(rgbToNormalizedRgb(rgb(20, 40, 60)), rgbToNormalizedRgb(rgb(10, 20, 30)));
}

TEST(ColorSpace, NormalizedRgbOfBlackIsAchromaticPoint) {
  // r + g + b = 0 is undefined in eq. 8; documented to map to 255/3 = 85 each.
  EXPECT_EQ(rgbToNormalizedRgb(rgb(0, 0, 0)), rgb(85, 85, 85));
}

TEST(ColorSpace, NormalizedRgbOfEveryGreyIsAchromaticPoint) {
  // {v,v,v}: v * 255 / (3 v) = 85 exactly.
  for (int v = 0; v <= 255; ++v) {
    EXPECT_EQ(rgbToNormalizedRgb(rgb(v, v, v)), rgb(85, 85, 85)) << "grey " << v;
  }
}

TEST(ColorSpace, NormalizedRgbChannelsSumTo255) {
  // The unrounded channels sum to exactly 255; each rounding moves a channel by <= 0.5,
  // so the rounded sum is within 1.5 (we allow 2).
  for (int r = 0; r <= 255; r += 5) {
    for (int g = 0; g <= 255; g += 5) {
      for (int b = 0; b <= 255; b += 5) {
        if (r + g + b == 0) continue;
        const Color3 n = rgbToNormalizedRgb(rgb(r, g, b));
        const int sum = n[0] + n[1] + n[2];
        ASSERT_NEAR(sum, 255, 2) << show(rgb(r, g, b)) << " -> " << show(n);
      }
    }
  }
}

TEST(ColorSpace, ConvertBetweenSpaces) {
  const Color3 colors[] = {rgb(10, 20, 30), rgb(255, 0, 0), rgb(0, 0, 0), rgb(200, 150, 90),
                           rgb(76, 85, 255)};
  for (const Color3& c : colors) {
    SCOPED_TRACE(show(c));
    // Identity when from == to, for every space.
    EXPECT_EQ(convert(c, ColorSpace::kRgb, ColorSpace::kRgb), c);
    EXPECT_EQ(convert(c, ColorSpace::kYCbCr, ColorSpace::kYCbCr), c);
    EXPECT_EQ(convert(c, ColorSpace::kNormalizedRgb, ColorSpace::kNormalizedRgb), c);
    // From RGB.
    EXPECT_EQ(convert(c, ColorSpace::kRgb, ColorSpace::kYCbCr), rgbToYcbcr(c));
    EXPECT_EQ(convert(c, ColorSpace::kRgb, ColorSpace::kNormalizedRgb), rgbToNormalizedRgb(c));
    // From YCbCr: through RGB.
    EXPECT_EQ(convert(c, ColorSpace::kYCbCr, ColorSpace::kRgb), ycbcrToRgb(c));
    EXPECT_EQ(convert(c, ColorSpace::kYCbCr, ColorSpace::kNormalizedRgb),
              rgbToNormalizedRgb(ycbcrToRgb(c)));
    // From normalised RGB: treated as RGB on the way in.
    EXPECT_EQ(convert(c, ColorSpace::kNormalizedRgb, ColorSpace::kRgb), c);
    EXPECT_EQ(convert(c, ColorSpace::kNormalizedRgb, ColorSpace::kYCbCr), rgbToYcbcr(c));
  }
  // Hand case: YCbCr {255,128,128} is white, whose normalised RGB is {85,85,85}.
  EXPECT_EQ(convert(rgb(255, 128, 128), ColorSpace::kYCbCr, ColorSpace::kNormalizedRgb),
            rgb(85, 85, 85));
}

TEST(ColorSpace, ToStringNamesEachSpace) {
  EXPECT_EQ(toString(ColorSpace::kYCbCr), "ycbcr");
  EXPECT_EQ(toString(ColorSpace::kRgb), "rgb");
  EXPECT_EQ(toString(ColorSpace::kNormalizedRgb), "nrgb");
  EXPECT_EQ(toString(static_cast<ColorSpace>(9)), "unknown");
}

// ---------------------------------------------------------------------------
// Quantizer

TEST(Quantizer, DefaultIsPaper128Cubed) {
  constexpr Quantizer q;
  static_assert(q.valid());
  for (int ch = 0; ch < 3; ++ch) {
    EXPECT_EQ(q.levels(ch), 128U);
    EXPECT_EQ(q.shift(ch), 1);
    EXPECT_EQ(q.cellWidth(ch), 2U);
  }
  // 128^3 = 2^21 = 2097152 cells.
  EXPECT_EQ(q.cellCount(), 2097152U);
}

TEST(Quantizer, QuantizeDropsLowBits) {
  const Quantizer q;
  EXPECT_EQ(q.quantize(0, 0), 0U);
  EXPECT_EQ(q.quantize(0, 1), 0U);      // 1 >> 1 = 0
  EXPECT_EQ(q.quantize(1, 2), 1U);      // 2 >> 1 = 1
  EXPECT_EQ(q.quantize(2, 129), 64U);   // 129 >> 1 = 64
  EXPECT_EQ(q.quantize(0, 255), 127U);  // 255 >> 1 = 127
  EXPECT_EQ(q.quantize(2, 255), 127U);
}

TEST(Quantizer, IndexLayoutChannelZeroSlowest) {
  const Quantizer q;
  // index = q0 * 128^2 + q1 * 128 + q2
  EXPECT_EQ(q.index(0, 0, 0), 0U);
  EXPECT_EQ(q.index(0, 0, 1), 1U);
  EXPECT_EQ(q.index(0, 1, 0), 128U);
  EXPECT_EQ(q.index(1, 0, 0), 16384U);
  EXPECT_EQ(q.index(3, 5, 7), 3U * 16384U + 5U * 128U + 7U);  // 49799
  EXPECT_EQ(q.index(127, 127, 127), q.cellCount() - 1);
  // Colour form: {255,255,255} -> cells {127,127,127} -> the last cell.
  EXPECT_EQ(q.index(rgb(255, 255, 255)), 2097151U);
  // {7,11,200} -> cells {3,5,100} -> 3 * 16384 + 5 * 128 + 100 = 49892
  EXPECT_EQ(q.index(rgb(7, 11, 200)), 49892U);
}

TEST(Quantizer, CellCenter) {
  const Quantizer q;
  // Cell 0 holds values {0,1}: centre 0.5 = (0 + 0.5) * 2 - 0.5.
  EXPECT_DOUBLE_EQ(q.cellCenter(0, 0), 0.5);
  // Cell 127 holds {254,255}: centre (127.5) * 2 - 0.5 = 254.5.
  EXPECT_DOUBLE_EQ(q.cellCenter(1, 127), 254.5);
  // Cell 64 holds {128,129}: 64.5 * 2 - 0.5 = 128.5.
  EXPECT_DOUBLE_EQ(q.cellCenter(2, 64), 128.5);
}

TEST(Quantizer, NonDefaultBits) {
  const Quantizer q{{5, 6, 8}};
  EXPECT_TRUE(q.valid());
  EXPECT_EQ(q.levels(0), 32U);
  EXPECT_EQ(q.levels(1), 64U);
  EXPECT_EQ(q.levels(2), 256U);
  EXPECT_EQ(q.cellCount(), 32U * 64U * 256U);  // 2^19 = 524288
  EXPECT_EQ(q.cellWidth(0), 8U);
  EXPECT_EQ(q.cellWidth(1), 4U);
  EXPECT_EQ(q.cellWidth(2), 1U);
  EXPECT_EQ(q.quantize(0, 255), 31U);  // 255 >> 3
  EXPECT_EQ(q.quantize(1, 255), 63U);  // 255 >> 2
  EXPECT_EQ(q.quantize(2, 255), 255U);
  // index = q0 * (64 * 256) + q1 * 256 + q2
  EXPECT_EQ(q.index(1, 0, 0), 16384U);
  EXPECT_EQ(q.index(0, 1, 0), 256U);
  EXPECT_EQ(q.index(0, 0, 1), 1U);
  EXPECT_EQ(q.index(rgb(255, 255, 255)), q.cellCount() - 1);
  // Cell 0 of a 5-bit channel holds 0..7: centre 3.5 = 0.5 * 8 - 0.5.
  EXPECT_DOUBLE_EQ(q.cellCenter(0, 0), 3.5);
  // 8 bits: cell q is the single value q.
  EXPECT_DOUBLE_EQ(q.cellCenter(2, 200), 200.0);
}

TEST(Quantizer, IndexIsABijectionOntoCells) {
  const Quantizer q{{5, 6, 8}};
  std::vector<bool> seen(q.cellCount(), false);
  for (uint32_t a = 0; a < q.levels(0); ++a) {
    for (uint32_t b = 0; b < q.levels(1); ++b) {
      for (uint32_t c = 0; c < q.levels(2); ++c) {
        const uint32_t i = q.index(a, b, c);
        ASSERT_LT(i, q.cellCount());
        ASSERT_FALSE(seen[i]) << a << "," << b << "," << c;
        seen[i] = true;
      }
    }
  }
}

TEST(Quantizer, EveryValueLiesInsideItsCell) {
  for (uint8_t bits = 1; bits <= 8; ++bits) {
    const Quantizer q{{bits, bits, bits}};
    ASSERT_TRUE(q.valid());
    EXPECT_EQ(q.levels(0), 1U << bits);
    for (int v = 0; v <= 255; ++v) {
      const uint32_t cell = q.quantize(0, static_cast<uint8_t>(v));
      ASSERT_LT(cell, q.levels(0));
      // A cell of width w spans values centre - (w-1)/2 .. centre + (w-1)/2.
      const double half = (static_cast<double>(q.cellWidth(0)) - 1.0) / 2.0;
      EXPECT_LE(std::abs(v - q.cellCenter(0, cell)), half) << "bits " << int{bits} << " v " << v;
    }
  }
}

TEST(Quantizer, Valid) {
  EXPECT_TRUE((Quantizer{{1, 1, 1}}.valid()));
  EXPECT_TRUE((Quantizer{{8, 8, 8}}.valid()));
  EXPECT_FALSE((Quantizer{{0, 7, 7}}.valid()));
  EXPECT_FALSE((Quantizer{{7, 0, 7}}.valid()));
  EXPECT_FALSE((Quantizer{{7, 7, 9}}.valid()));
}

}  // namespace
}  // namespace autochroma::vision
