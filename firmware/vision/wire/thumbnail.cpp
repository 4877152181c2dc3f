#include "vision/wire/thumbnail.hpp"

#include <algorithm>

#include "wire/image_messages.hpp"

namespace autochroma::vision {

telemetry::ImageThumbnail segmentedThumbnail(const LabelImage& labels, int max_width) {
  return wire::segmentedThumbnail(labels.width(), labels.height(), labels.data(), max_width);
}

base::Expected<LabelImage> labelsFromThumbnail(const telemetry::ImageThumbnail& thumbnail) {
  auto raster = wire::rasterFromThumbnail(thumbnail);
  if (!raster) return base::Error{raster.error()};
  const wire::LabelRaster& r = raster.value();
  LabelImage out(static_cast<int>(r.width), static_cast<int>(r.height));
  std::copy(r.labels.begin(), r.labels.end(), out.data().begin());
  return out;
}

}  // namespace autochroma::vision
