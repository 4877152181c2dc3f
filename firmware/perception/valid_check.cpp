#include "perception/valid_check.hpp"

#include <algorithm>
#include <cstddef>

namespace autochroma::perception {

int countInBox(const vision::LabelImage& labels, const planning::ImageBox& box,
               vision::Label label) {
  int n = 0;
  for (int y = box.y0; y < box.y1; ++y) {
    const vision::Label* row = labels.row(y);
    n += static_cast<int>(std::count(row + box.x0, row + box.x1, label));
  }
  return n;
}

bool showsOnlyAt(const vision::LabelImage& labels, const vision::RegionExtractor& regions,
                 vision::Label label, const planning::ImageBox& box,
                 const planning::ImageBox& grown, const planning::ExpectedView& view, bool on_floor,
                 double size_tolerance, const ValidParams& params) {
  const int inside = countInBox(labels, grown, label);
  int largest = 0;
  for (const vision::Region& r : regions.regions(label)) {
    if (r.centroid_x < grown.x0 || r.centroid_x >= grown.x1 || r.centroid_y < grown.y0 ||
        r.centroid_y >= grown.y1) {
      continue;
    }
    // Shaped like the object (Regions[][]'s size from this pose): a model of
    // the wall, or of a neighbour, makes a region of another size. A side cut
    // by the image border, and floor footprints, are not checked.
    if (!on_floor) {
      const bool cut_x = r.x_min <= 0 || r.x_max >= labels.width() - 1;
      const bool cut_y = r.y_min <= 0 || r.y_max >= labels.height() - 1;
      const double tol = size_tolerance;
      // An elongated box's samples came from one face, which its model labels.
      if (!cut_x && !planning::sizeFits(r.width(), view.sampleWidthPx(), tol)) continue;
      if (!cut_y && !planning::sizeFits(r.height(), view.height_px, tol)) continue;
      // However it is cut, it is no larger than the whole object could be.
      if (r.area_px > tol * tol * view.width_px * view.height_px) continue;
    }
    largest = std::max(largest, static_cast<int>(r.area_px));
  }
  if (largest < params.min_fraction * box.area()) return false;
  const int total = countInBox(labels, {0, 0, labels.width(), labels.height()}, label);
  const int outside_px = labels.width() * labels.height() - grown.area();
  return total - inside <= params.max_spill_ratio * inside + params.max_spill_fraction * outside_px;
}

bool paintsTheRoom(const vision::LabelImage& labels, const planning::WorldModel& world,
                   planning::ColorIndex color, const hal::Pose2D& pose,
                   const hal::CameraIntrinsics& camera, const hal::CameraPose& lens,
                   const ValidParams& params, std::vector<int>& top) {
  if (std::any_of(
          world.regions.begin(), world.regions.end(),
          [color](const planning::CandidateRegion& r) { return r.on_floor && r.color == color; })) {
    return false;
  }
  // Per column, the first row of any standing object in view, its box grown
  // for the pose's error: above it is the room.
  top.assign(static_cast<std::size_t>(labels.width()), labels.height());
  for (const planning::CandidateRegion& r : world.regions) {
    if (r.on_floor) continue;
    const planning::ExpectedView v = planning::expectedView(r, pose, camera, lens);
    if (!v.visible) continue;
    const planning::ImageBox b = planning::clippedBox(v, camera, params.room_object_grow);
    for (int x = b.x0; x < b.x1; ++x)
      top[static_cast<std::size_t>(x)] = std::min(top[static_cast<std::size_t>(x)], b.y0);
  }
  const auto label = static_cast<vision::Label>(color);
  int room = 0;
  int painted = 0;
  for (int x = 0; x < labels.width(); ++x) {
    for (int y = 0; y < top[static_cast<std::size_t>(x)]; ++y) {
      ++room;
      painted += labels.at(x, y) == label ? 1 : 0;
    }
  }
  return painted > params.max_room_fraction * room + params.room_slack_px;
}

}  // namespace autochroma::perception
