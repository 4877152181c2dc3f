// Pictures and grids as telemetry, compressed for a radio link: a segmented
// frame reduced to a thumbnail and run-length coded (LABEL_RLE8), and a
// free-space grid quantised to 8 bits and run-length coded (QUANT8_RLE). The
// encodings are documented in proto/telemetry.proto and docs/telemetry.md.
#pragma once

#include <cstdint>
#include <vector>

#include "base/expected.hpp"
#include "telemetry.pb.h"
#include "vision/label_image.hpp"

namespace autochroma::telemetry {

// Every `step`-th pixel of every `step`-th row (nearest neighbour: a label
// image must not be averaged), with step chosen so the width is at most
// `max_width`.
ImageThumbnail segmentedThumbnail(const vision::LabelImage& labels, int max_width);
base::Expected<vision::LabelImage> labelsFromThumbnail(const ImageThumbnail& thumbnail);

// A probability grid, row-major, width * height cells; NaN marks unknown.
struct ProbabilityGrid {
  uint32_t width = 0;
  uint32_t height = 0;
  float resolution_m = 0.0f;
  float origin_x_m = 0.0f;
  float origin_y_m = 0.0f;
  std::vector<float> free_probability;       // empty: not sent
  std::vector<float> occupancy_probability;  // empty: not sent
};

FreeSpaceMap freeSpaceMapMessage(const ProbabilityGrid& grid);
// Values come back quantised (steps of 1/254).
base::Expected<ProbabilityGrid> gridFromMessage(const FreeSpaceMap& message);

}  // namespace autochroma::telemetry
