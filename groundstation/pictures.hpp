// The vehicle's pictures as RGB images: the segmented thumbnail in the colours
// its labels name, the colour map rebuilt from the streamed models (with the
// firmware's own ColorMap, so the slices are the robot's), and the free-space
// map. The dashboard draws these with half blocks; --export writes them as PNGs.
#pragma once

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

// Writes DIR/thumbnail.png, DIR/colormap-slices.png and DIR/freespace.png for
// what exists; returns the paths written.
base::Expected<std::vector<std::string>> exportPictures(const VehicleState& state,
                                                        const std::string& dir);

}  // namespace autochroma::groundstation
