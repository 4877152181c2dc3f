#include "perception/candidate_pixels.hpp"

#include <algorithm>
#include <cstdint>

#include "planning/floor_geometry.hpp"
#include "vision/color_map.hpp"

namespace autochroma::perception {
namespace {

bool inside(const planning::ImageBox& b, int x, int y) {
  return x >= b.x0 && x < b.x1 && y >= b.y0 && y < b.y1;
}

// Adds the pixels of the walls of the floor's colour in view.
void gatherSameColorWalls(const planning::CandidateRegion& floor, const SampledFrame& seen,
                          const FloorSampling& sampling, std::vector<vision::Color3>& out) {
  std::vector<planning::ImageBox> walls;
  std::vector<planning::ImageBox> others;
  for (const planning::CandidateRegion& r : sampling.world.regions) {
    if (r.on_floor) continue;
    const planning::ExpectedView v = planning::expectedView(r, seen.pose, seen.camera, seen.lens);
    if (!v.visible) continue;
    if (r.color == floor.color && r.face) {
      walls.push_back(planning::clippedBox(v, seen.camera));
    } else if (r.color != floor.color) {
      others.push_back(planning::clippedBox(v, seen.camera, sampling.wall_exclusion_grow));
    }
  }
  for (const planning::ImageBox& wall : walls) {
    for (int y = wall.y0; y < wall.y1; ++y) {
      // Floor pixels were taken already, where geometry allows. Whether a ray
      // meets the floor depends on its row alone.
      if (planning::floorPointAt(wall.x0, y, seen.pose, seen.camera, seen.lens)) continue;
      const uint8_t* px = seen.frame.pixel(wall.x0, y);
      for (int x = wall.x0; x < wall.x1; ++x, px += 3) {
        if (seen.labels.at(x, y) != vision::kUnlabeled) continue;
        if (std::any_of(others.begin(), others.end(),
                        [&](const planning::ImageBox& b) { return inside(b, x, y); })) {
          continue;
        }
        out.push_back({{px[0], px[1], px[2]}});
      }
    }
  }
}

}  // namespace

void gatherCandidatePixels(const planning::CandidateRegion& candidate,
                           const planning::ImageBox& box, const SampledFrame& seen,
                           const FloorSampling& floor, std::vector<vision::Color3>& out) {
  out.clear();
  for (int y = box.y0; y < box.y1; ++y) {
    const uint8_t* px = seen.frame.pixel(box.x0, y);
    for (int x = box.x0; x < box.x1; ++x, px += 3) {
      if (seen.search_labels.at(x, y) != vision::kUnlabeled) continue;
      if (candidate.on_floor &&
          !planning::showsFloorRegion(x, y, candidate, floor.floor_paint, floor.occluders,
                                      seen.pose, seen.camera, seen.lens, floor.margin_m)) {
        continue;
      }
      out.push_back({{px[0], px[1], px[2]}});
    }
  }
  if (candidate.on_floor) gatherSameColorWalls(candidate, seen, floor, out);
}

}  // namespace autochroma::perception
