#include "perception/occluders.hpp"

#include <algorithm>

#include "planning/occlusion.hpp"

namespace autochroma::perception {

void hideObjectsBefore(const planning::WorldModel& world,
                       const planning::CandidateRegion& candidate,
                       const planning::ExpectedView& view, const hal::Pose2D& pose,
                       const hal::CameraIntrinsics& camera, const hal::CameraPose& lens,
                       double margin_m, double grow, vision::LabelImage& labels) {
  if (candidate.on_floor) return;
  for (const planning::CandidateRegion& r : world.regions) {
    if (&r == &candidate || r.on_floor || r.face || r.color == candidate.color ||
        planning::stackedTogether(r, candidate)) {
      continue;
    }
    const planning::ExpectedView v = planning::expectedView(r, pose, camera, lens);
    if (!v.visible ||
        v.distance_m + 0.5 * (r.depth_m + candidate.depth_m) + margin_m >= view.distance_m) {
      continue;
    }
    const planning::ImageBox b = planning::clippedBox(v, camera, grow);
    for (int y = b.y0; y < b.y1; ++y)
      std::fill(labels.row(y) + b.x0, labels.row(y) + b.x1, kHidden);
  }
}

}  // namespace autochroma::perception
