#include "freespace/classifier/lookup_table.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "hal/ycbcr.hpp"

namespace autochroma::freespace {
namespace {

uint8_t clampRound(double v) {
  return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L));
}

double cellCentre(uint32_t q) {
  return 2.0 * q + 0.5;
}

// Calls f(index, rgb) for every cell. Neighbouring Cr cells often round to
// the same RGB; the callers are cheap enough that caching that is not worth it.
template <typename F>
void forEachCell(F&& f) {
  for (uint32_t index = 0; index < kLutCells; ++index)
    f(index, lutCellRgb(index));
}

}  // namespace

Rgb lutCellRgb(uint32_t index) {
  const auto rgb = hal::ycbcrToRgbExact(cellCentre(index >> 14), cellCentre((index >> 7) & 127U),
                                        cellCentre(index & 127U));
  return Rgb{clampRound(rgb[0]), clampRound(rgb[1]), clampRound(rgb[2])};
}

ProbabilityTable tabulateProbability(const std::function<double(Rgb)>& probability) {
  ProbabilityTable table;
  table.cells.resize(kLutCells);
  forEachCell([&](uint32_t i, Rgb rgb) { table.cells[i] = static_cast<float>(probability(rgb)); });
  return table;
}

ProbabilityTable compileProbabilityTable(const PixelClassifier& classifier) {
  return std::visit(
      [](const auto& c) {
        return tabulateProbability([&c](Rgb rgb) { return c.probability(rgb); });
      },
      classifier);
}

FreeSpaceTable compileFreeSpaceTable(const PixelClassifier& classifier, Threshold theta) {
  FreeSpaceTable table;
  table.cells.resize(kLutCells);
  std::visit(
      [&](const auto& c) {
        forEachCell([&](uint32_t i, Rgb rgb) {
          table.cells[i] = c.isFree(rgb, theta) ? kTableFree : kTableNotFree;
        });
      },
      classifier);
  return table;
}

FreeSpaceTable thresholdTable(const ProbabilityTable& table, Threshold theta) {
  FreeSpaceTable out;
  out.cells.resize(table.cells.size());
  for (size_t i = 0; i < table.cells.size(); ++i)
    out.cells[i] = table.cells[i] >= theta.value() ? kTableFree : kTableNotFree;
  return out;
}

base::Status lookupImage(std::span<const uint8_t> table, const uint8_t* ycbcr, int width,
                         int height, size_t stride_bytes, std::span<uint8_t> out) {
  if (table.size() != kLutCells) {
    return base::Error{"table: " + std::to_string(table.size()) + " cells, expected " +
                       std::to_string(kLutCells)};
  }
  if (width < 0 || height < 0) {
    return base::Error{"width, height: " + std::to_string(width) + "x" + std::to_string(height) +
                       " is negative"};
  }
  const auto w = static_cast<size_t>(width);
  const auto h = static_cast<size_t>(height);
  if (w * h == 0) return base::Ok{};
  if (ycbcr == nullptr) return base::Error{"ycbcr: null image"};
  if (stride_bytes < 3 * w) {
    return base::Error{"stride_bytes: " + std::to_string(stride_bytes) + " is below 3 * width (" +
                       std::to_string(3 * w) + ")"};
  }
  if (out.size() < w * h) {
    return base::Error{"mask: " + std::to_string(out.size()) + " bytes, need width * height (" +
                       std::to_string(w * h) + ")"};
  }
  const uint8_t* const cells = table.data();
  for (size_t y = 0; y < h; ++y) {
    const uint8_t* p = ycbcr + y * stride_bytes;
    uint8_t* o = out.data() + y * w;
    for (size_t x = 0; x < w; ++x, p += 3)
      o[x] = cells[lutIndex(p[0], p[1], p[2])];
  }
  return base::Ok{};
}

base::Status classifyImage(const FreeSpaceTable& table, const uint8_t* ycbcr, int width, int height,
                           size_t stride_bytes, std::span<uint8_t> mask) {
  return lookupImage(table.cells, ycbcr, width, height, stride_bytes, mask);
}

base::Status classifyImage(const FreeSpaceTable& table, const hal::FrameView& frame,
                           std::span<uint8_t> mask) {
  return lookupImage(table.cells, frame.data, frame.width_px, frame.height_px, frame.stride_bytes,
                     mask);
}

}  // namespace autochroma::freespace
