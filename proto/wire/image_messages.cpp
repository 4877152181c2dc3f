#include "wire/image_messages.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "wire/rle_codec.hpp"

namespace autochroma::wire {
namespace {

using telemetry::FreeSpaceMap;
using telemetry::ImageThumbnail;

constexpr uint32_t kMaxSide = 4096;

std::span<const uint8_t> bytesOf(const std::string& s) {
  return {reinterpret_cast<const uint8_t*>(s.data()), s.size()};
}

std::string encodeLayer(const std::vector<float>& layer) {
  std::vector<uint8_t> q(layer.size());
  std::transform(layer.begin(), layer.end(), q.begin(), quantizeProbability);
  return encodeRle8(q);
}

base::Expected<std::vector<float>> decodeLayer(const std::string& coded, size_t cells,
                                               const char* field) {
  if (coded.empty()) return std::vector<float>{};
  auto q = decodeRle8(bytesOf(coded), cells);
  if (!q) return base::Error{std::string("FreeSpaceMap.") + field + ": " + q.error()};
  std::vector<float> out(cells);
  std::transform(q.value().begin(), q.value().end(), out.begin(), dequantizeProbability);
  return out;
}

}  // namespace

ImageThumbnail segmentedThumbnail(int width, int height, std::span<const uint8_t> labels,
                                  int max_width) {
  ImageThumbnail t;
  t.set_kind(ImageThumbnail::SEGMENTED);
  t.set_encoding(ImageThumbnail::LABEL_RLE8);
  t.set_source_width(static_cast<uint32_t>(width));
  t.set_source_height(static_cast<uint32_t>(height));
  if (width <= 0 || height <= 0 || max_width <= 0) return t;
  const int step = (width + max_width - 1) / max_width;
  const int w = (width + step - 1) / step;
  const int h = (height + step - 1) / step;
  std::vector<uint8_t> raster;
  raster.reserve(static_cast<size_t>(w) * static_cast<size_t>(h));
  for (int y = 0; y < height; y += step) {
    const size_t row = static_cast<size_t>(y) * static_cast<size_t>(width);
    for (int x = 0; x < width; x += step)
      raster.push_back(labels[row + static_cast<size_t>(x)]);
  }
  t.set_width(static_cast<uint32_t>(w));
  t.set_height(static_cast<uint32_t>(h));
  t.set_data(encodeRle8(raster));
  return t;
}

base::Expected<LabelRaster> rasterFromThumbnail(const ImageThumbnail& thumbnail) {
  if (thumbnail.encoding() != ImageThumbnail::LABEL_RLE8)
    return base::Error{"ImageThumbnail.encoding: not LABEL_RLE8"};
  if (thumbnail.width() > kMaxSide || thumbnail.height() > kMaxSide)
    return base::Error{"ImageThumbnail.width/height: larger than 4096"};
  const size_t cells = static_cast<size_t>(thumbnail.width()) * thumbnail.height();
  auto raster = decodeRle8(bytesOf(thumbnail.data()), cells);
  if (!raster) return base::Error{"ImageThumbnail.data: " + raster.error()};
  return LabelRaster{thumbnail.width(), thumbnail.height(), std::move(raster).value()};
}

FreeSpaceMap freeSpaceMapMessage(const ProbabilityGrid& grid) {
  FreeSpaceMap m;
  m.set_width(grid.width);
  m.set_height(grid.height);
  m.set_resolution_m(grid.resolution_m);
  m.set_origin_x_m(grid.origin_x_m);
  m.set_origin_y_m(grid.origin_y_m);
  m.set_encoding(FreeSpaceMap::QUANT8_RLE);
  m.set_free_probability(encodeLayer(grid.free_probability));
  m.set_occupancy_probability(encodeLayer(grid.occupancy_probability));
  m.set_frame(grid.frame);
  m.set_robot_x_m(grid.robot_x_m);
  m.set_robot_y_m(grid.robot_y_m);
  m.set_robot_theta_rad(grid.robot_theta_rad);
  m.set_views_fused(grid.views_fused);
  return m;
}

base::Expected<ProbabilityGrid> gridFromMessage(const FreeSpaceMap& message) {
  if (message.encoding() != FreeSpaceMap::QUANT8_RLE)
    return base::Error{"FreeSpaceMap.encoding: not QUANT8_RLE"};
  if (message.width() > kMaxSide || message.height() > kMaxSide)
    return base::Error{"FreeSpaceMap.width/height: larger than 4096"};
  ProbabilityGrid g;
  g.width = message.width();
  g.height = message.height();
  g.resolution_m = message.resolution_m();
  g.origin_x_m = message.origin_x_m();
  g.origin_y_m = message.origin_y_m();
  if (message.frame() != FreeSpaceMap::FRAME_UNSPECIFIED && message.frame() != FreeSpaceMap::VIEW &&
      message.frame() != FreeSpaceMap::ODOMETRY)
    return base::Error{"FreeSpaceMap.frame: unknown frame " + std::to_string(message.frame())};
  // An old robot sends no frame: what it sent was one view.
  g.frame = message.frame() == FreeSpaceMap::ODOMETRY ? FreeSpaceMap::ODOMETRY : FreeSpaceMap::VIEW;
  if (!(message.resolution_m() > 0.0f) || !std::isfinite(message.resolution_m()))
    return base::Error{"FreeSpaceMap.resolution_m: " + std::to_string(message.resolution_m()) +
                       " is not a positive cell size"};
  g.robot_x_m = message.robot_x_m();
  g.robot_y_m = message.robot_y_m();
  g.robot_theta_rad = message.robot_theta_rad();
  g.views_fused = message.views_fused();
  const size_t cells = static_cast<size_t>(g.width) * g.height;
  auto free_layer = decodeLayer(message.free_probability(), cells, "free_probability");
  if (!free_layer) return base::Error{free_layer.error()};
  auto occupied = decodeLayer(message.occupancy_probability(), cells, "occupancy_probability");
  if (!occupied) return base::Error{occupied.error()};
  g.free_probability = std::move(free_layer).value();
  g.occupancy_probability = std::move(occupied).value();
  return g;
}

}  // namespace autochroma::wire
