// The ground station's decoders of the pictures a robot sends: a
// FreeSpaceMap (QUANT8_RLE layers, its frame and pose) and an ImageThumbnail
// (LABEL_RLE8). The first byte picks which; the rest is the protobuf. Whatever
// arrives, a decode either fails with a message or gives layers of exactly
// width x height cells, probabilities in [0, 1] or NaN, and a raster of
// exactly width x height labels.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

#include "telemetry.pb.h"
#include "wire/image_messages.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size);

namespace {

[[noreturn]] void fail(const char* what) {
  std::fprintf(stderr, "invariant broken: %s\n", what);
  std::abort();
}

void checkLayer(const std::vector<float>& layer, size_t cells) {
  if (layer.empty()) return;
  if (layer.size() != cells) fail("a layer's size is not width x height");
  for (float p : layer)
    if (!std::isnan(p) && (p < 0.0f || p > 1.0f)) fail("a probability outside [0, 1]");
}

void freeSpaceMap(const uint8_t* data, size_t size) {
  autochroma::telemetry::FreeSpaceMap m;
  if (!m.ParseFromArray(data, static_cast<int>(size))) return;
  const auto grid = autochroma::wire::gridFromMessage(m);
  if (!grid) {
    if (grid.error().empty()) fail("an error without a message");
    return;
  }
  const auto& g = grid.value();
  const size_t cells = static_cast<size_t>(g.width) * g.height;
  checkLayer(g.free_probability, cells);
  checkLayer(g.occupancy_probability, cells);
  if (!(g.resolution_m > 0.0f)) fail("a map with no cell size");
}

void thumbnail(const uint8_t* data, size_t size) {
  autochroma::telemetry::ImageThumbnail t;
  if (!t.ParseFromArray(data, static_cast<int>(size))) return;
  const auto raster = autochroma::wire::rasterFromThumbnail(t);
  if (!raster) {
    if (raster.error().empty()) fail("an error without a message");
    return;
  }
  const auto& r = raster.value();
  if (r.labels.size() != static_cast<size_t>(r.width) * r.height)
    fail("a raster's size is not width x height");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1 || size > 1 << 16) return 0;
  if (data[0] & 1)
    thumbnail(data + 1, size - 1);
  else
    freeSpaceMap(data + 1, size - 1);
  return 0;
}
