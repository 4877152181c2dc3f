// Colour spaces and quantisation (seed 000 eq. 1; seed 001 eq. 8).
//
// The camera delivers YCbCr; the colour map is indexed by YCbCr directly, so the
// per-pixel path never converts. RGB and intensity-normalised RGB exist for
// pictures, for the free-space classifiers, and for world files written in RGB.
#pragma once

#include <array>
#include <cstdint>
#include <string_view>

namespace autochroma::vision {

// Three 8-bit channels; which channels they are depends on the ColorSpace.
struct Color3 {
  std::array<uint8_t, 3> c{};

  constexpr uint8_t operator[](int i) const { return c[static_cast<size_t>(i)]; }
  constexpr uint8_t& operator[](int i) { return c[static_cast<size_t>(i)]; }
  friend constexpr bool operator==(const Color3&, const Color3&) = default;
};

// How a Color3's three bytes are encoded. The free-space classifiers' feature
// spaces are another thing, freespace::FeatureSpace.
enum class ColorSpace : uint8_t {
  kYCbCr = 0,          // BT.601 full range (JFIF): Y, Cb, Cr all in 0..255, chroma zero at 128
  kRgb = 1,            // gamma-encoded sRGB-like R, G, B in 0..255
  kNormalizedRgb = 2,  // seed 001 eq. 8: {r,g,b} * 255 / (r+g+b)
};

std::string_view toString(ColorSpace space);

// BT.601 full-range conversions, rounded to nearest and clamped to 0..255.
// These are the JFIF equations; a round trip RGB -> YCbCr -> RGB is within 2 of
// the start on every channel, which is the 8-bit quantisation limit.
Color3 rgbToYcbcr(Color3 rgb);
Color3 ycbcrToRgb(Color3 ycbcr);

// Seed 001 eq. 8: col_norm = {r, g, b} * 255 / (r + g + b), rounded to nearest.
// The equation is undefined for black (r + g + b = 0). Black has no chromaticity,
// so we map it to the achromatic point {85, 85, 85} = 255/3 each, the same place
// every grey goes: the normalisation discards intensity, and black is the
// limit of greys.
Color3 rgbToNormalizedRgb(Color3 rgb);

// Converts between any two spaces. Normalised RGB loses intensity, so it can be
// a target but not a source (converting from it returns it unchanged as RGB).
Color3 convert(Color3 color, ColorSpace from, ColorSpace to);

// Maps 8-bit channel values to cells of a quantised colour space by dropping low
// bits: with the default 7 bits a channel the space is the paper's 128^3.
struct Quantizer {
  std::array<uint8_t, 3> bits{7, 7, 7};  // 1..8 bits per channel

  constexpr uint32_t levels(int channel) const { return 1U << bits[static_cast<size_t>(channel)]; }
  constexpr uint32_t cellCount() const { return levels(0) * levels(1) * levels(2); }
  constexpr uint8_t shift(int channel) const {
    return static_cast<uint8_t>(8 - bits[static_cast<size_t>(channel)]);
  }
  // Width of one cell in channel units (2 at 7 bits).
  constexpr uint32_t cellWidth(int channel) const { return 1U << shift(channel); }
  // Channel value at the centre of cell q: the point whose density a cell takes.
  constexpr double cellCenter(int channel, uint32_t q) const {
    return (static_cast<double>(q) + 0.5) * cellWidth(channel) - 0.5;
  }
  constexpr uint32_t quantize(int channel, uint8_t value) const {
    return static_cast<uint32_t>(value) >> shift(channel);
  }
  // Flat index: channel 0 is the slowest axis, channel 2 the fastest.
  constexpr uint32_t index(uint32_t q0, uint32_t q1, uint32_t q2) const {
    return (q0 << (bits[1] + bits[2])) | (q1 << bits[2]) | q2;
  }
  constexpr uint32_t index(Color3 color) const {
    return index(quantize(0, color[0]), quantize(1, color[1]), quantize(2, color[2]));
  }
  constexpr bool valid() const {
    for (uint8_t b : bits) {
      if (b < 1 || b > 8) return false;
    }
    return true;
  }
  friend constexpr bool operator==(const Quantizer&, const Quantizer&) = default;
};

}  // namespace autochroma::vision
