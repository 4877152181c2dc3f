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

// The default map's path. Four pixels (12 bytes) come in as one 8-byte and one
// 4-byte load instead of twelve byte loads, which is what keeps segmentation
// under a nanosecond a pixel: the table load is the only other memory access.
void segment777(const hal::FrameView& frame, const Label* table, LabelImage& out) {
  for (int y = 0; y < frame.height_px; ++y) {
    const uint8_t* px = frame.row(y);
    Label* dst = out.row(y);
    int x = 0;
    if constexpr (std::endian::native == std::endian::little) {
      for (; x + 4 <= frame.width_px; x += 4, px += 12) {
        uint64_t lo = 0;
        uint32_t hi = 0;
        std::memcpy(&lo, px, 8);
        std::memcpy(&hi, px + 8, 4);
        dst[x] = table[index777(lo)];
        dst[x + 1] = table[index777(lo >> 24)];
        dst[x + 2] = table[index777((lo >> 48) | (static_cast<uint64_t>(hi) << 16))];
        dst[x + 3] = table[index777(hi >> 8)];
      }
    }
    for (; x < frame.width_px; ++x, px += 3) {
      dst[x] = table[index777(px[0] | (static_cast<uint64_t>(px[1]) << 8) |
                              (static_cast<uint64_t>(px[2]) << 16))];
    }
  }
}

void segmentGeneric(const hal::FrameView& frame, const ColorMap& map, LabelImage& out) {
  const Quantizer& q = map.quantizer();
  const Label* table = map.cells().data();
  for (int y = 0; y < frame.height_px; ++y) {
    const uint8_t* px = frame.row(y);
    Label* dst = out.row(y);
    for (int x = 0; x < frame.width_px; ++x, px += 3) {
      dst[x] = table[q.index(Color3{{px[0], px[1], px[2]}})];
    }
  }
}

}  // namespace

void segment(const hal::FrameView& frame, const ColorMap& map, LabelImage& out) {
  out.resize(frame.width_px, frame.height_px);
  if (map.quantizer() == Quantizer{{7, 7, 7}}) {
    segment777(frame, map.cells().data(), out);
  } else {
    segmentGeneric(frame, map, out);
  }
}

void segmentByModels(const hal::FrameView& frame, std::span<const ColorModel> models,
                     const Quantizer& quantizer, const ColorMapParams& params, LabelImage& out) {
  out.resize(frame.width_px, frame.height_px);
  const ReferenceClassifier classifier(models, quantizer, params);
  for (int y = 0; y < frame.height_px; ++y) {
    const uint8_t* px = frame.row(y);
    for (int x = 0; x < frame.width_px; ++x, px += 3) {
      out.at(x, y) = classifier.classify(
          {quantizer.quantize(0, px[0]), quantizer.quantize(1, px[1]), quantizer.quantize(2, px[2])});
    }
  }
}

}  // namespace autochroma::vision
