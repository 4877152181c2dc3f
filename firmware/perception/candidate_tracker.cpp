#include "perception/candidate_tracker.hpp"

#include <algorithm>
#include <cmath>

#include "perception/candidate_pixels.hpp"
#include "perception/occluders.hpp"
#include "planning/occlusion.hpp"

namespace autochroma::perception {
namespace {

std::vector<planning::CandidateRegion> floorPaintOf(const planning::WorldModel& world) {
  std::vector<planning::CandidateRegion> paint = world.markings;
  for (const planning::CandidateRegion& r : world.regions) {
    if (r.on_floor) paint.push_back(r);
  }
  return paint;
}

// The view with its centre moved by (dx, dy) pixels: where visual feedback
// found the object rather than where the pose puts it.
planning::ExpectedView movedBy(planning::ExpectedView view, double dx_px, double dy_px) {
  view.center_x_px += dx_px;
  view.center_y_px += dy_px;
  return view;
}

bool knownColor(std::span<const bool> known, planning::ColorIndex c) {
  return c >= 0 && static_cast<size_t>(c) < known.size() && known[static_cast<size_t>(c)];
}

}  // namespace

CandidateTracker::CandidateTracker(const planning::WorldModel& world,
                                   const CandidateTrackerParams& params,
                                   const planning::ViewParams& view)
    : world_(world),
      params_(params),
      view_(view),
      occluders_(planning::occludersOf(world)),
      floor_paint_(floorPaintOf(world)) {}

void CandidateTracker::track(const TrackedFrame& seen, const CandidateTarget& target) {
  found_ = false;
  box_ = {};
  predicted_ = {};
  probe_.reset();
  valid_.reset();
  if (target.region < 0) return;
  const planning::CandidateRegion& candidate = world_.regions[static_cast<size_t>(target.region)];
  const hal::CameraIntrinsics& camera = seen.camera;
  const planning::ExpectedView view =
      planning::expectedView(candidate, seen.pose, camera, seen.lens);
  predicted_ = planning::innerBox(view, camera);
  // A known neighbour in view (the yellow band under a pink one) shows how
  // far the pose's error has moved the prediction.
  const ImageOffset anchor = neighbourShift(candidate, seen, target.known);
  box_ = planning::innerBox(view, camera, anchor.dx_px, anchor.dy_px);
  if (box_.area() < params_.min_region_px) return;
  // Near enough that the object looks about as large as from the target pose;
  // a floor the robot stands on is as near as it gets, however far its
  // centre (a corridor's 11 m floor).
  const bool near_target =
      (candidate.on_floor && planning::onFloorRegion(candidate, seen.pose)) ||
      view.distance_m <=
          params_.search_distance_factor * planning::viewingDistance(candidate, camera, view_) +
              params_.search_distance_margin_m;
  // Mostly in view, along each axis; or filling half the image along it: a
  // corridor's wall from 2 m is taller than the image and, above the
  // horizon, out of its top.
  if (!candidate.on_floor) {
    const auto in_view = [f = params_.min_in_view_fraction](int shown, double full, int image) {
      return shown >= f * std::min<double>(full, image) || 2 * shown >= image;
    };
    // A face's box is the part of it that shows whole from foot to top.
    const double full_height = view.has_inner ? view.inner_full_height_px : view.height_px;
    if (!in_view(box_.x1 - box_.x0, view.sampleWidthPx(), camera.width_px) ||
        !in_view(box_.y1 - box_.y0, full_height, camera.height_px)) {
      return;
    }
  }
  // Valid() is asked of this frame with the feedback of the frames before.
  probe_ = ValidProbe{target.color, candidate.on_floor, view,      feedback_dx_px_, feedback_dy_px_,
                      seen.pose,    seen.camera,        seen.lens, &seen.labels,    &seen.regions};
  if (!near_target || !target.at_station) return;
  search(candidate, view, seen, target);
}

bool CandidateTracker::search(const planning::CandidateRegion& candidate,
                              const planning::ExpectedView& view, const TrackedFrame& seen,
                              const CandidateTarget& target) {
  const hal::CameraIntrinsics& camera = seen.camera;
  // The most uniform mostly-unlabelled placement of the box near the
  // prediction (candidate_search.hpp).
  search_labels_ = seen.labels;
  hideObjectsBefore(world_, candidate, view, seen.pose, camera, seen.lens,
                    params_.occluder_margin_m, params_.occluder_grow, search_labels_);
  search_.prepare(seen.frame.view(), search_labels_);
  CandidateSearchParams search = params_.search;
  search.min_unlabeled_fraction = params_.min_unlabeled_fraction;
  search.open_ends = candidate.face;
  if (target.refine_reference) {
    search.use_reference = true;
    search.reference = *target.refine_reference;
    search.reference_distance = params_.refine_max_chroma_distance;
  }
  CandidateMatch match;
  if (candidate.on_floor) {
    // The floor does not move when the legs slip, and sliding toward the most
    // uniform placement would climb from a patterned carpet onto the plainer
    // wall: the prediction is sampled as it is, if still mostly unlabelled.
    match = search_.inPlace(box_, params_.min_unlabeled_fraction);
  } else {
    match = search_.refine(box_, search);
  }
  // A carpet's pattern is its colour, not a sign of straddling two things;
  // nor is the spread of a wall that fills the view under uneven light.
  const double full_area = view.width_px * view.height_px;
  const bool fills_view =
      full_area >= params_.search.fills_view_fraction * camera.width_px * camera.height_px;
  if (!match.found ||
      (!candidate.on_floor && !fills_view && match.sigma > params_.max_region_sigma)) {
    return false;
  }
  const auto center = [](int a, int b) { return 0.5 * (a + b); };
  const double dx = center(match.box.x0, match.box.x1) - center(predicted_.x0, predicted_.x1);
  const double dy = center(match.box.y0, match.box.y1) - center(predicted_.y0, predicted_.y1);
  // An object's box is shrunk to keep its edges (and what is behind them) out.
  // A floor's pixels are picked by geometry with a margin instead, and its
  // box is the whole of its image: shrunk, it left out the corners the lens
  // darkens, and a Gaussian of the middle missed 8 % of the lab's carpet. A
  // face's box lies inside it from end to end: only its foot and top, where
  // the pose's error shows, are kept out (across, a fifth of the lab's blue
  // goal and white border were missed).
  const double kept_down = candidate.on_floor ? 1.0 : params_.sample_shrink;
  const double kept_across = candidate.on_floor || candidate.face ? 1.0 : params_.sample_shrink;
  const int shrink_x = static_cast<int>((1.0 - kept_across) / 2 * (match.box.x1 - match.box.x0));
  const int shrink_y = static_cast<int>((1.0 - kept_down) / 2 * (match.box.y1 - match.box.y0));
  box_ = {match.box.x0 + shrink_x, match.box.y0 + shrink_y, match.box.x1 - shrink_x,
          match.box.y1 - shrink_y};
  if (box_.area() < params_.min_region_px) return false;
  // A region that needs another colour is told apart by it: that colour must
  // show around the box where it was found (a pink band next to the yellow one).
  // Refining a known colour, its chroma told the region apart instead.
  const planning::ImageBox around = planning::clippedBox(movedBy(view, dx, dy), camera, 3.0);
  const std::span<const planning::ColorIndex> needs =
      target.refine_reference ? std::span<const planning::ColorIndex>{} : candidate.needs;
  for (planning::ColorIndex need : needs) {
    if (countInBox(seen.labels, around, static_cast<vision::Label>(need)) <
        params_.min_neighbour_px)
      return false;
  }
  const SampledFrame sampled{seen.frame, seen.labels, search_labels_, seen.pose, camera, seen.lens};
  gatherCandidatePixels(
      candidate, box_, sampled,
      {world_, floor_paint_, occluders_, params_.floor_margin_m, params_.wall_sample_exclusion},
      pixels_);
  // A sliver of floor at the image's corner, glimpsed while turning, would
  // hold the robot in Collecting without ever filling Observed.
  if (candidate.on_floor && pixels_.size() < params_.min_floor_px) return false;
  found_ = true;
  feedback_dx_px_ = dx;
  feedback_dy_px_ = dy;
  return true;
}

ImageOffset CandidateTracker::neighbourShift(const planning::CandidateRegion& candidate,
                                             const TrackedFrame& seen,
                                             std::span<const bool> known) const {
  if (candidate.on_floor) return {};
  for (const planning::CandidateRegion& n : world_.regions) {
    if (&n == &candidate || !knownColor(known, n.color) ||
        std::find(candidate.needs.begin(), candidate.needs.end(), n.color) ==
            candidate.needs.end() ||
        !planning::stackedTogether(candidate, n)) {
      continue;
    }
    const planning::ExpectedView v = planning::expectedView(n, seen.pose, seen.camera, seen.lens);
    if (const auto shift = neighbourOffset(seen.regions, static_cast<vision::Label>(n.color), v,
                                           seen.camera, params_.anchor)) {
      return *shift;
    }
  }
  return {};
}

bool CandidateTracker::valid() const {
  if (!probe_) return false;
  if (!valid_) {
    const ValidProbe& p = *probe_;
    const auto label = static_cast<vision::Label>(p.color);
    valid_ = showsOnlyAt(*p.labels, *p.regions, label,
                         planning::innerBox(p.view, p.camera, p.dx_px, p.dy_px),
                         planning::clippedBox(movedBy(p.view, p.dx_px, p.dy_px), p.camera, 2.0),
                         p.view, p.on_floor, params_.region_check.size_tolerance, params_.valid) &&
             !paintsTheRoom(*p.labels, world_, p.color, p.pose, p.camera, p.lens, params_.valid,
                            room_top_);
  }
  return *valid_;
}

}  // namespace autochroma::perception
