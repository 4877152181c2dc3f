// The vehicle's pictures as RGB images: the segmented thumbnail in the colours
// its labels name, the colour map rebuilt from the streamed models (with the
// firmware's own ColorMap, so the slices are the robot's), and the free-space
// map. The dashboard draws these with half blocks; --export writes them as
// PNGs an operator can read: enlarged, titled (the vehicle, its state, robot
// and export time), with axes where the picture has them and a legend of what
// each colour means (docs/groundstation.md).
#pragma once

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "groundstation/vehicle_state.hpp"
#include "vision/color_map.hpp"
#include "vision/visualize.hpp"

namespace autochroma::groundstation {

std::optional<vision::RgbImage> thumbnailImage(const VehicleState& state);
// Free cells green-white by P(free), obstacles dark, unknown dark blue.
std::optional<vision::RgbImage> freeSpaceImage(const VehicleState& state);
// nullopt until at least one colour has a model. `sigma_gate` is MAP_K_SIGMA
// (the robot's parameter when received, else the firmware default).
std::optional<vision::ColorMap> rebuildColorMap(const VehicleState& state);

// Whether the rebuilt map's digest equals the robot's (nullopt: no digest yet).
std::optional<bool> mapMatchesRobot(const VehicleState& state, const vision::ColorMap& map);

// The pictures --export writes. `exported_at` is printed as it is (see
// utcStamp). The thumbnail is enlarged by whole pixels to at least
// kThumbnailExportWidth px wide, the free-space map to kFreeSpaceExportWidth.
inline constexpr int kThumbnailExportWidth = 350;
inline constexpr int kFreeSpaceExportWidth = 400;
std::optional<vision::RgbImage> thumbnailPicture(const VehicleState& state,
                                                 const std::string& exported_at);
std::optional<vision::RgbImage> freeSpacePicture(const VehicleState& state,
                                                 const std::string& exported_at);
std::optional<vision::RgbImage> colorMapPicture(const VehicleState& state,
                                                const std::string& exported_at);
// ISO 8601 in UTC, "2026-12-24T23:10:05Z": short enough for the thumbnail's line.
std::string utcStamp(std::chrono::system_clock::time_point t);

// Writes DIR/thumbnail.png, DIR/colormap-slices.png and DIR/freespace.png for
// what exists; returns the paths written. `exported_at` defaults to now.
base::Expected<std::vector<std::string>> exportPictures(const VehicleState& state,
                                                        const std::string& dir);
base::Expected<std::vector<std::string>> exportPictures(const VehicleState& state,
                                                        const std::string& dir,
                                                        const std::string& exported_at);

}  // namespace autochroma::groundstation
