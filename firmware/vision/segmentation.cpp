#include "vision/segmentation.hpp"

#include <bit>
#include <cstring>

#include "vision/color_map_scoring.hpp"

namespace autochroma::vision {
namespace {

// Index of the default 7-7-7 map from a packed little-endian pixel p = Y | Cb << 8
// | Cr << 16: (Y >> 1) << 14 | (Cb >> 1) << 7 | Cr >> 1, without unpacking.
inline uint32_t index777(uint64_t p) {
  return static_cast<uint32_t>(((p & 0xFEU) << 13) | ((p >> 2) & 0x3F80U) | ((p >> 17) & 0x7FU));
}

// The same for two pixels at once (SWAR): with pixel A in bits 0..23 and pixel B
// in bits 24..47 of `w`, index A lands in bits 0..20 and index B in 24..44 of
// the result, since every field moves by the same amount in both halves and
// none crosses into the other's bits.
inline uint64_t indexPair777(uint64_t w) {
  constexpr uint64_t kY = 0xFEULL | (0xFEULL << 24);
  constexpr uint64_t kCb = 0x3F80ULL | (0x3F80ULL << 24);
  constexpr uint64_t kCr = 0x7FULL | (0x7FULL << 24);
  return ((w & kY) << 13) | ((w >> 2) & kCb) | ((w >> 17) & kCr);
}

// The default map's path. Four pixels (12 bytes) come in as two 8-byte loads
// (at byte 0 and byte 6), and their indices are computed two at a time, which
// halves the arithmetic a pixel; the table load and the label store are then
// all that is left. The second load reads two bytes past the four pixels, so
// the loop stops while at least one more pixel follows in the row.
void segmentRow777(const uint8_t* px, int width, const Label* table, Label* dst) {
  constexpr uint64_t kIndex = 0x1FFFFF;
  int x = 0;
  if constexpr (std::endian::native == std::endian::little) {
    for (; x + 5 <= width; x += 4, px += 12) {
      uint64_t first = 0;
      uint64_t second = 0;
      std::memcpy(&first, px, 8);
      std::memcpy(&second, px + 6, 8);
      const uint64_t i01 = indexPair777(first);
      const uint64_t i23 = indexPair777(second);
      dst[x] = table[i01 & kIndex];
      dst[x + 1] = table[i01 >> 24];  // < 2^21: nothing lies above index B
      dst[x + 2] = table[i23 & kIndex];
      dst[x + 3] = table[i23 >> 24];
    }
  }
  for (; x < width; ++x, px += 3) {
    dst[x] = table[index777(px[0] | (static_cast<uint64_t>(px[1]) << 8) |
                            (static_cast<uint64_t>(px[2]) << 16))];
  }
}

void segmentRowGeneric(const uint8_t* px, int width, const ColorMap& map, Label* dst) {
  const Quantizer& q = map.quantizer();
  const Label* table = map.cells().data();
  for (int x = 0; x < width; ++x, px += 3)
    dst[x] = table[q.index(Color3{{px[0], px[1], px[2]}})];
}

// Chosen once a frame: comparing quantisers per row showed up in profiles.
using RowSegmenter = void (*)(const uint8_t* px, int width, const ColorMap& map, Label* dst);

void segmentRowDefault(const uint8_t* px, int width, const ColorMap& map, Label* dst) {
  segmentRow777(px, width, map.cells().data(), dst);
}

RowSegmenter rowSegmenterFor(const ColorMap& map) {
  const auto& bits = map.quantizer().bits;
  const bool is777 = bits[0] == 7 && bits[1] == 7 && bits[2] == 7;
  return is777 ? segmentRowDefault : segmentRowGeneric;
}

}  // namespace

void segment(const hal::FrameView& frame, const ColorMap& map, LabelImage& out) {
  out.resize(frame.width_px, frame.height_px);
  const RowSegmenter segmentRow = rowSegmenterFor(map);
  for (int y = 0; y < frame.height_px; ++y) {
    segmentRow(frame.row(y), frame.width_px, map, out.row(y));
  }
}

void segmentAndExtract(const hal::FrameView& frame, const ColorMap& map, LabelImage& labels,
                       RegionExtractor& regions, const RegionOptions& options) {
  labels.resize(frame.width_px, frame.height_px);
  regions.begin(frame.width_px, frame.height_px, options.include_unlabeled);
  const RowSegmenter segmentRow = rowSegmenterFor(map);
  for (int y = 0; y < frame.height_px && frame.width_px > 0; ++y) {
    segmentRow(frame.row(y), frame.width_px, map, labels.row(y));
    regions.addRow(labels.row(y));
  }
  regions.finish(options);
}

void segmentByModels(const hal::FrameView& frame, std::span<const ColorModel> models,
                     const Quantizer& quantizer, const ColorMapParams& params, LabelImage& out) {
  out.resize(frame.width_px, frame.height_px);
  const ReferenceClassifier classifier(models, quantizer, params);
  for (int y = 0; y < frame.height_px; ++y) {
    const uint8_t* px = frame.row(y);
    for (int x = 0; x < frame.width_px; ++x, px += 3) {
      out.at(x, y) =
          classifier.classify({quantizer.quantize(0, px[0]), quantizer.quantize(1, px[1]),
                               quantizer.quantize(2, px[2])});
    }
  }
}

}  // namespace autochroma::vision
