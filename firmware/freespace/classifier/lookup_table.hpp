// "Classifiers end as lookup tables" (docs/architecture.md): at run time a
// free-space classifier is a table indexed directly by the camera's YCbCr
// bytes, so a pixel costs one load and no colour conversion.
//
// The table has 7 bits a channel (128^3 = 2^21 cells, like vision::ColorMap):
//   index = (y >> 1) << 14 | (cb >> 1) << 7 | (cr >> 1).
// A cell takes the classifier's value at the RGB of its centre: YCbCr
// (2q + 0.5) per channel through hal/ycbcr.hpp's BT.601 full-range equations,
// rounded to bytes and clamped. Clamping matters only for YCbCr cells outside
// the RGB gamut, which a camera produces only through noise and which then
// take the nearest RGB colour's value.
//
// Dropping one bit of each YCbCr channel changes the RGB by at most about 2
// levels, so the table and the direct classifier disagree only for colours
// that close to a histogram bin edge or the Θ contour (under 1 % of random
// pixels, tests/freespace_classifier/lookup_table_test.cpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/feature_space.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/classifier/threshold.hpp"
#include "hal/frame.hpp"

namespace autochroma::freespace {

inline constexpr int kLutBitsPerChannel = 7;
inline constexpr uint32_t kLutCells = 1U << (3 * kLutBitsPerChannel);

constexpr uint32_t lutIndex(uint8_t y, uint8_t cb, uint8_t cr) {
  return (static_cast<uint32_t>(y >> 1) << 14) | (static_cast<uint32_t>(cb >> 1) << 7) |
         static_cast<uint32_t>(cr >> 1);
}

// The RGB of the centre of table cell `index` (< kLutCells).
Rgb lutCellRgb(uint32_t index);

// Probabilities (eq. 4 or the GMM's cell mass), for Θ sweeps and pictures.
struct ProbabilityTable {
  std::vector<float> cells;  // kLutCells
  float at(uint8_t y, uint8_t cb, uint8_t cr) const { return cells[lutIndex(y, cb, cr)]; }
};

// The binary decision at one Θ: kTableFree or kTableNotFree.
inline constexpr uint8_t kTableNotFree = 0;
inline constexpr uint8_t kTableFree = 1;
struct FreeSpaceTable {
  std::vector<uint8_t> cells;  // kLutCells
  bool isFree(uint8_t y, uint8_t cb, uint8_t cr) const {
    return cells[lutIndex(y, cb, cr)] == kTableFree;
  }
};

// Any classifier given as a function of RGB.
ProbabilityTable tabulateProbability(const std::function<double(Rgb)>& probability);
ProbabilityTable compileProbabilityTable(const PixelClassifier& classifier);
// Decides in double precision: the cell is free iff probability >= Θ.
FreeSpaceTable compileFreeSpaceTable(const PixelClassifier& classifier, Threshold theta);
// The same from a probability table (compares the stored floats).
FreeSpaceTable thresholdTable(const ProbabilityTable& table, Threshold theta);

// Writes table[index(pixel)] for every pixel of an interleaved YCbCr image
// (row-major, `stride_bytes` from row to row) into `out`, packed
// width x height. Errors: a table of the wrong size, a null image, a size below
// 0, a stride below 3 * width, `out` smaller than width * height.
base::Status lookupImage(std::span<const uint8_t> table, const uint8_t* ycbcr, int width,
                         int height, size_t stride_bytes, std::span<uint8_t> out);

// The free-space mask (kTableFree / kTableNotFree per pixel) of an image.
base::Status classifyImage(const FreeSpaceTable& table, const uint8_t* ycbcr, int width, int height,
                           size_t stride_bytes, std::span<uint8_t> mask);
base::Status classifyImage(const FreeSpaceTable& table, const hal::FrameView& frame,
                           std::span<uint8_t> mask);

}  // namespace autochroma::freespace
