#include "groundstation/pictures.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <filesystem>

#include "groundstation/param_client.hpp"
#include "vision/color_map_picture.hpp"
#include "vision/image_io.hpp"
#include "vision/picture_labels.hpp"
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

namespace {

std::string vehicleName(const VehicleState& state) {
  return state.sysid ? "vehicle " + std::to_string(*state.sysid) : std::string("vehicle ?");
}

std::string stateName(const VehicleState& state) {
  if (!state.state_path.empty()) return state.state_path;
  return "state " + std::to_string(state.state_id);
}

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// The factor that makes `width` at least `target` wide, in whole pixels.
int enlargement(int width, int target) {
  return width <= 0 ? 1 : std::max(1, (target + width - 1) / width);
}

// Evenly spaced round values (1, 2 or 5 times a power of ten) over [lo, hi].
std::vector<double> roundTicks(double lo, double hi, int* decimals) {
  const double span = hi - lo;
  *decimals = 0;
  if (!(span > 0.0)) return {lo};
  const double raw = span / 5.0;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = power;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * power;
    if (step >= raw) break;
  }
  *decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  std::vector<double> ticks;
  for (double v = std::ceil(lo / step - 1e-9) * step; v <= hi + 1e-9 * span; v += step)
    ticks.push_back(std::abs(v) < step * 1e-9 ? 0.0 : v);
  return ticks;
}

}  // namespace

std::string utcStamp(std::chrono::system_clock::time_point t) {
  const std::time_t s = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  gmtime_r(&s, &tm);
  char buf[40];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::optional<vision::RgbImage> thumbnailPicture(const VehicleState& state,
                                                 const std::string& exported_at) {
  const std::optional<vision::RgbImage> raw = thumbnailImage(state);
  if (!raw) return std::nullopt;
  const int factor = enlargement(raw->width, kThumbnailExportWidth);
  vision::PictureLabels labels;
  labels.title = vehicleName(state) + ": " + stateName(state);
  labels.legend = vision::colorLegend(colorNames(state));
  labels.notes.push_back("segmented frame " + std::to_string(raw->width) + " x " +
                         std::to_string(raw->height) + ", shown x" + std::to_string(factor));
  if (state.thumbnail_time_us)
    labels.notes.push_back("robot time " + fixed(*state.thumbnail_time_us / 1e6, 1) + " s");
  labels.notes.push_back("exported " + exported_at);
  return vision::labelPicture(vision::scaleUp(*raw, factor), labels).image;
}

std::optional<vision::RgbImage> freeSpacePicture(const VehicleState& state,
                                                 const std::string& exported_at) {
  const std::optional<vision::RgbImage> raw = freeSpaceImage(state);
  if (!raw) return std::nullopt;
  const telemetry::FreeSpaceMap& m = *state.free_space;
  const int factor = enlargement(raw->width, kFreeSpaceExportWidth);
  const bool odometry = m.frame() == telemetry::FreeSpaceMap::ODOMETRY;
  vision::PictureLabels labels;
  labels.title = vehicleName(state) + " free space: " +
                 (odometry ? "fused map, " + std::to_string(m.views_fused()) + " views"
                           : std::string("one classified view"));
  const double x0 = m.origin_x_m();
  const double y0 = m.origin_y_m();
  const double x1 = x0 + m.width() * static_cast<double>(m.resolution_m());
  const double y1 = y0 + m.height() * static_cast<double>(m.resolution_m());
  int dx = 0;
  int dy = 0;
  const std::vector<double> xt = roundTicks(x0, x1, &dx);
  const std::vector<double> yt = roundTicks(y0, y1, &dy);
  const std::string frame = odometry ? " (m, odometry)" : " (m, about the robot)";
  labels.x_axis = vision::PictureAxis{"x" + frame, x0, x1, xt, dx};
  labels.y_axis = vision::PictureAxis{"y" + frame, y0, y1, yt, dy};
  uint8_t px[3];
  const auto swatch = [&](float free, float occupied) {
    paintCell(free, occupied, px);
    return vision::Color3{{px[0], px[1], px[2]}};
  };
  const float none = std::nanf("");
  labels.legend = {{swatch(1.0f, 0.0f), "free"},
                   {swatch(0.0f, 1.0f), "obstacle"},
                   {swatch(0.5f, 0.5f), "uncertain"},
                   {swatch(none, none), "unknown"}};
  if (odometry) labels.legend.push_back({vision::Color3{{255, 220, 0}}, "robot"});
  labels.notes.push_back("cell " + fixed(m.resolution_m(), 2) + " m, " + std::to_string(m.width()) +
                         " x " + std::to_string(m.height()) + " cells");
  labels.notes.push_back("exported " + exported_at);
  return vision::labelPicture(vision::scaleUp(*raw, factor), labels).image;
}

std::optional<vision::RgbImage> colorMapPicture(const VehicleState& state,
                                                const std::string& exported_at) {
  const std::optional<vision::ColorMap> map = rebuildColorMap(state);
  if (!map) return std::nullopt;
  vision::ColorMapPictureOptions options;
  options.title = vehicleName(state) + " colour map";
  const std::optional<bool> same = mapMatchesRobot(state, *map);
  options.notes.push_back(std::string("rebuilt from the streamed models; ") +
                          (!same   ? "no digest from the robot yet"
                           : *same ? "its digest equals the robot's"
                                   : "its digest DIFFERS from the robot's"));
  options.notes.push_back("state " + stateName(state) + "; exported " + exported_at);
  return vision::colorMapPicture(*map, options);
}

base::Expected<std::vector<std::string>> exportPictures(const VehicleState& state,
                                                        const std::string& dir) {
  return exportPictures(state, dir, utcStamp(std::chrono::system_clock::now()));
}

base::Expected<std::vector<std::string>> exportPictures(const VehicleState& state,
                                                        const std::string& dir,
                                                        const std::string& exported_at) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return base::Error{"--export: " + dir + ": " + ec.message()};
  std::vector<std::string> written;
  auto write = [&](const std::optional<vision::RgbImage>& image,
                   const std::string& name) -> base::Status {
    if (!image) return base::Ok{};
    const std::string path = dir + "/" + name;
    if (auto ok = vision::writePng(*image, path); !ok) return ok;
    written.push_back(path);
    return base::Ok{};
  };
  if (auto ok = write(thumbnailPicture(state, exported_at), "thumbnail.png"); !ok)
    return base::Error{ok.error()};
  if (auto ok = write(colorMapPicture(state, exported_at), "colormap-slices.png"); !ok)
    return base::Error{ok.error()};
  if (auto ok = write(freeSpacePicture(state, exported_at), "freespace.png"); !ok)
    return base::Error{ok.error()};
  return written;
}

}  // namespace autochroma::groundstation
