#include "groundstation/pictures.hpp"

#include <cmath>
#include <filesystem>

#include "groundstation/param_client.hpp"
#include "vision/image_io.hpp"
#include "vision/wire/model_messages.hpp"
#include "wire/image_messages.hpp"

namespace autochroma::groundstation {

std::optional<vision::RgbImage> thumbnailImage(const VehicleState& state) {
  if (!state.thumbnail) return std::nullopt;
  const vision::LabelImage& labels = *state.thumbnail;
  const std::vector<std::string> names = colorNames(state);
  vision::RgbImage image(labels.width(), labels.height());
  for (int y = 0; y < labels.height(); ++y) {
    for (int x = 0; x < labels.width(); ++x) {
      const vision::Label l = labels.at(x, y);
      vision::Color3 c = vision::kUnlabeledDisplay;
      if (l != vision::kUnlabeled)
        c = vision::displayColor(l < names.size() ? names[l] : std::string(), l);
      std::copy(c.c.begin(), c.c.end(), image.at(x, y));
    }
  }
  return image;
}

std::optional<vision::RgbImage> freeSpaceImage(const VehicleState& state) {
  if (!state.free_space) return std::nullopt;
  auto grid = wire::gridFromMessage(*state.free_space);
  if (!grid) return std::nullopt;
  const wire::ProbabilityGrid& g = grid.value();
  vision::RgbImage image(static_cast<int>(g.width), static_cast<int>(g.height));
  for (uint32_t y = 0; y < g.height; ++y) {
    for (uint32_t x = 0; x < g.width; ++x) {
      const size_t i = static_cast<size_t>(y) * g.width + x;
      float p = std::nanf("");
      if (!g.free_probability.empty()) {
        p = g.free_probability[i];
      } else if (!g.occupancy_probability.empty()) {
        p = 1.0f - g.occupancy_probability[i];
      }
      // Row 0 is the map's lowest y: draw it at the bottom, as a map is read.
      uint8_t* px = image.at(static_cast<int>(x), static_cast<int>(g.height - 1 - y));
      if (std::isnan(p)) {
        px[0] = 20;
        px[1] = 30;
        px[2] = 70;
      } else {
        const auto v = static_cast<uint8_t>(std::lround(40 + 215 * std::clamp(p, 0.0f, 1.0f)));
        px[0] = static_cast<uint8_t>(v * 3 / 4);
        px[1] = v;
        px[2] = static_cast<uint8_t>(v * 3 / 4);
      }
    }
  }
  return image;
}

std::optional<vision::ColorMap> rebuildColorMap(const VehicleState& state) {
  const std::vector<std::string> names = colorNames(state);
  if (names.empty()) return std::nullopt;
  std::vector<vision::ColorModel> models(names.size());
  bool any = false;
  for (const ColorRow& row : state.colors) {
    if (row.index < 0 || static_cast<size_t>(row.index) >= models.size()) continue;
    // The robot's map holds only valid colours (Valid() removes the others).
    if (!row.model.valid()) continue;
    if (auto m = vision::colorModelFromMessage(row.model)) {
      models[static_cast<size_t>(row.index)] = std::move(m).value();
      any = true;
    }
  }
  if (!any) return std::nullopt;
  vision::ColorMapParams params;
  if (const auto p = state.params.find("MAP_K_SIGMA"); p != state.params.end()) {
    params.sigma_gate = static_cast<int>(p->second.value);
  } else if (const auto* spec = findParamSpec("MAP_K_SIGMA")) {
    params.sigma_gate = static_cast<int>(spec->default_value);
  }
  vision::ColorMap map(vision::Quantizer{}, names);
  map.update(models, params);
  return map;
}

std::optional<bool> mapMatchesRobot(const VehicleState& state, const vision::ColorMap& map) {
  if (!state.digest) return std::nullopt;
  return vision::colorMapDigest(map, 0).crc32() == state.digest->crc32();
}

base::Expected<std::vector<std::string>> exportPictures(const VehicleState& state,
                                                        const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return base::Error{"--export: " + dir + ": " + ec.message()};
  std::vector<std::string> written;
  auto write = [&](const vision::RgbImage& image, const std::string& name) -> base::Status {
    const std::string path = dir + "/" + name;
    if (auto ok = vision::writePng(image, path); !ok) return ok;
    written.push_back(path);
    return base::Ok{};
  };
  if (auto image = thumbnailImage(state)) {
    if (auto ok = write(*image, "thumbnail.png"); !ok) return base::Error{ok.error()};
  }
  if (auto map = rebuildColorMap(state)) {
    if (auto ok = write(vision::colorMapSlices(*map), "colormap-slices.png"); !ok)
      return base::Error{ok.error()};
  }
  if (auto image = freeSpaceImage(state)) {
    if (auto ok = write(*image, "freespace.png"); !ok) return base::Error{ok.error()};
  }
  return written;
}

}  // namespace autochroma::groundstation
