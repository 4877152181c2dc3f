#include "vision/segmentation.hpp"

#include "vision/color_map_scoring.hpp"

namespace autochroma::vision {
namespace {

// Shifts known at compile time let the compiler fold the index arithmetic; the
// default 7-7-7 map takes this path.
template <int kS0, int kS1, int kS2>
void segmentFixed(const hal::FrameView& frame, const Label* table, LabelImage& out) {
  constexpr int kB1 = 8 - kS1;
  constexpr int kB2 = 8 - kS2;
  for (int y = 0; y < frame.height_px; ++y) {
    const uint8_t* px = frame.row(y);
    Label* dst = out.row(y);
    for (int x = 0; x < frame.width_px; ++x, px += 3) {
      const uint32_t i = (static_cast<uint32_t>(px[0] >> kS0) << (kB1 + kB2)) |
                         (static_cast<uint32_t>(px[1] >> kS1) << kB2) |
                         static_cast<uint32_t>(px[2] >> kS2);
      dst[x] = table[i];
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
    segmentFixed<1, 1, 1>(frame, map.cells().data(), out);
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
