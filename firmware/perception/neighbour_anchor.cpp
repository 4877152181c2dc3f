#include "perception/neighbour_anchor.hpp"

#include <cmath>

namespace autochroma::perception {

std::optional<ImageOffset> neighbourOffset(const vision::RegionExtractor& regions,
                                           vision::Label color,
                                           const planning::ExpectedView& neighbour,
                                           const hal::CameraIntrinsics& camera,
                                           const AnchorParams& params) {
  if (!neighbour.visible) return std::nullopt;
  const double reach_x = params.reach_x_fraction * camera.width_px;
  const double reach_y = params.reach_y_fraction * camera.height_px;
  const double tol = params.size_tolerance;
  std::optional<ImageOffset> best;
  double best_d2 = 0.0;
  for (const vision::Region& r : regions.regions(color)) {
    if (r.area_px < params.min_area_px) continue;
    const bool cut_x = r.x_min <= 0 || r.x_max >= camera.width_px - 1;
    const bool cut_y = r.y_min <= 0 || r.y_max >= camera.height_px - 1;
    if (!cut_x && !planning::sizeFits(r.width(), neighbour.width_px, tol)) continue;
    if (!cut_y && !planning::sizeFits(r.height(), neighbour.height_px, tol)) continue;
    // The box's centre, not the centroid: a band cut by a robot's back keeps
    // its top edge, and a cut side its other edge.
    const double cx = cut_x ? r.centroid_x + 0.5 : 0.5 * (r.x_min + r.x_max + 1);
    const double cy = cut_y ? r.centroid_y + 0.5 : 0.5 * (r.y_min + r.y_max + 1);
    const double dx = cx - neighbour.center_x_px;
    const double dy = cy - neighbour.center_y_px;
    if (std::abs(dx) > reach_x || std::abs(dy) > reach_y) continue;
    const double d2 = dx * dx + dy * dy;
    if (!best || d2 < best_d2) {
      best = ImageOffset{dx, dy};
      best_d2 = d2;
    }
  }
  return best;
}

}  // namespace autochroma::perception
