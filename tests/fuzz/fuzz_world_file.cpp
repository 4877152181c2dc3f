// libFuzzer target for world files: any bytes must parse or be refused with a
// one-line error starting with the source name, never crash.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "world/world_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto world = autochroma::planning::parseWorld(text, "fuzz");
  if (world) {
    // Anything accepted converts without surprises.
    const auto model = autochroma::planning::toWorldModel(world.value());
    for (const auto& r : model.regions) {
      if (r.color < 0 || static_cast<size_t>(r.color) >= model.colors.size()) std::abort();
    }
  } else if (world.error().rfind("fuzz", 0) != 0) {
    std::abort();
  }
  return 0;
}
