#include "groundstation/pictures.hpp"

#include <algorithm>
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

namespace {

// A cell's colour: green as free, red as obstacle, dark blue where nothing is
// known. A fused map sends both layers, so a cell both uncertain ways reads
// as the mix; one view sends only P(free).
void paintCell(float free, float occupied, uint8_t* px) {
  if (std::isnan(free) && std::isnan(occupied)) {
    px[0] = 20;
    px[1] = 30;
    px[2] = 70;
    return;
  }
  if (std::isnan(occupied)) occupied = 1.0f - free;
  if (std::isnan(free)) free = 1.0f - occupied;
  free = std::clamp(free, 0.0f, 1.0f);
  occupied = std::clamp(occupied, 0.0f, 1.0f);
  const float known = std::max(free, occupied);
  px[0] = static_cast<uint8_t>(std::lround(30 + 200 * occupied));
  px[1] = static_cast<uint8_t>(std::lround(30 + 200 * free));
  px[2] = static_cast<uint8_t>(std::lround(70 * (1.0f - known) + 30 * known));
}

// The robot as a yellow dot with a line along its heading.
void drawRobot(vision::RgbImage& image, double col, double row, double heading_rad) {
  const auto dot = [&](double c, double r) {
    const auto x = static_cast<int>(std::lround(c));
    const auto y = static_cast<int>(std::lround(r));
    if (x < 0 || y < 0 || x >= image.width || y >= image.height) return;
    uint8_t* px = image.at(x, y);
    px[0] = 255;
    px[1] = 220;
    px[2] = 0;
  };
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      dot(col + dx, row + dy);
  // Up the image is +y of the map, so the heading's row component flips.
  for (int k = 2; k <= 5; ++k)
    dot(col + k * std::cos(heading_rad), row - k * std::sin(heading_rad));
}

}  // namespace

std::optional<vision::RgbImage> freeSpaceImage(const VehicleState& state) {
  if (!state.free_space) return std::nullopt;
  auto grid = wire::gridFromMessage(*state.free_space);
  if (!grid) return std::nullopt;
  const wire::ProbabilityGrid& g = grid.value();
  if (g.width == 0 || g.height == 0) return std::nullopt;
  vision::RgbImage image(static_cast<int>(g.width), static_cast<int>(g.height));
  const float none = std::nanf("");
  for (uint32_t y = 0; y < g.height; ++y) {
    for (uint32_t x = 0; x < g.width; ++x) {
      const size_t i = static_cast<size_t>(y) * g.width + x;
      const float free = g.free_probability.empty() ? none : g.free_probability[i];
      const float occupied = g.occupancy_probability.empty() ? none : g.occupancy_probability[i];
      // Row 0 is the map's lowest y: draw it at the bottom, as a map is read.
      paintCell(free, occupied, image.at(static_cast<int>(x), static_cast<int>(g.height - 1 - y)));
    }
  }
  if (g.frame == telemetry::FreeSpaceMap::ODOMETRY) {
    const double col = (g.robot_x_m - g.origin_x_m) / g.resolution_m - 0.5;
    const double row = g.height - 1 - ((g.robot_y_m - g.origin_y_m) / g.resolution_m - 0.5);
    drawRobot(image, col, row, g.robot_theta_rad);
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
