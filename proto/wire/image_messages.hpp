// Pictures and grids as telemetry, compressed for a radio link: a label
// raster (one byte a pixel: a segmented frame) reduced to a thumbnail and
// run-length coded (LABEL_RLE8), and a free-space grid quantised to 8 bits and
// run-length coded (QUANT8_RLE). The encodings are documented in
// proto/telemetry.proto and docs/telemetry.md.
//
// Rasters are plain bytes here, so both ends share the codec without the
// firmware's image types; firmware/vision/wire adapts vision::LabelImage.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "telemetry.pb.h"

namespace autochroma::wire {

// One byte a pixel, row-major.
struct LabelRaster {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> labels;  // width * height
};

// Every `step`-th pixel of every `step`-th row of `labels` (width * height
// bytes; nearest neighbour: a label image must not be averaged), with step
// chosen so the width is at most `max_width`.
telemetry::ImageThumbnail segmentedThumbnail(int width, int height, std::span<const uint8_t> labels,
                                             int max_width);
// Fails naming the field that does not fit; sides are bounded (4096).
base::Expected<LabelRaster> rasterFromThumbnail(const telemetry::ImageThumbnail& thumbnail);

// A probability grid, row-major, width * height cells; NaN marks unknown.
struct ProbabilityGrid {
  uint32_t width = 0;
  uint32_t height = 0;
  float resolution_m = 0.0f;
  float origin_x_m = 0.0f;
  float origin_y_m = 0.0f;
  std::vector<float> free_probability;       // empty: not sent
  std::vector<float> occupancy_probability;  // empty: not sent
  telemetry::FreeSpaceMap::Frame frame = telemetry::FreeSpaceMap::VIEW;
  float robot_x_m = 0.0f;  // ODOMETRY: the robot in the grid's frame
  float robot_y_m = 0.0f;
  float robot_theta_rad = 0.0f;
  uint32_t views_fused = 0;
};

telemetry::FreeSpaceMap freeSpaceMapMessage(const ProbabilityGrid& grid);
// Values come back quantised (steps of 1/254).
base::Expected<ProbabilityGrid> gridFromMessage(const telemetry::FreeSpaceMap& message);

}  // namespace autochroma::wire
