// Goals: one region of their colour standing on the floor (object_detector.hpp).
#include <algorithm>
#include <cmath>

#include "perception/object_detector.hpp"
#include "perception/region_edges.hpp"

namespace autochroma::perception {

using detail::bottom;
using detail::fill;
using detail::kOnFloorM;
using detail::label;
using detail::left;
using detail::right;
using detail::top;
using detail::within;
using vision::Region;

double ObjectDetector::floorShareUnder(const vision::RegionExtractor& regions, const Region& r,
                                       int rows) const {
  const bool floor_seen =
      std::any_of(table_.floor_colors.begin(), table_.floor_colors.end(),
                  [&](planning::ColorIndex c) { return !regions.regions(label(c)).empty(); });
  if (!floor_seen) return -1.0;
  const int y0 = r.y_max + 1;
  const int y1 = std::min(geometry_.height(), y0 + rows);
  if (y1 <= y0) return 1.0;  // the foot is on the image's bottom row
  // Runs are in raster order: from the first of row y0 to the last of y1 - 1.
  const std::span<const vision::Run> runs = regions.runs();
  auto run = std::lower_bound(runs.begin(), runs.end(), y0,
                              [](const vision::Run& a, int y) { return a.y < y; });
  int floor_px = 0;
  for (; run != runs.end() && run->y < y1; ++run) {
    if (!floor_color_[run->color]) continue;
    floor_px +=
        std::max(0, std::min<int>(run->x_end, r.x_max + 1) - std::max<int>(run->x_begin, r.x_min));
  }
  return static_cast<double>(floor_px) / ((y1 - y0) * r.width());
}

bool ObjectDetector::detectGoal(const Region& r, int goal, const vision::RegionExtractor& regions,
                                const hal::CameraPose& camera, Detection& out) const {
  const GoalSpec& spec = table_.goals[static_cast<std::size_t>(goal)];
  if (r.area_px < params_.min_goal_area_px || fill(r) < params_.min_fill) return false;
  if (!horizonAllows(r, spec.bottomZ(), spec.topZ(), camera)) return false;
  const bool cut_left = r.x_min <= 0;
  const bool cut_right = r.x_max >= geometry_.width() - 1;
  const bool cut_vertically = r.y_min <= 0 || r.y_max >= geometry_.height() - 1;
  const double tol = params_.size_tolerance;
  const double aspect = spec.width_m / spec.height_m;

  out = Detection{};
  out.kind = DetectionKind::kGoal;
  out.landmark = spec.landmark;
  out.spec = goal;
  out.box = {r.x_min, r.y_min, r.x_max + 1, r.y_max + 1};
  out.clipped = touchesBorder(r);
  setBearing(left(r), right(r), cut_left || cut_right, camera, out);
  out.confidence = std::min(1.0, r.area_px / (4.0 * params_.min_goal_area_px));
  if (out.clipped) out.confidence *= 0.5;

  const bool on_floor = spec.bottomZ() <= kOnFloorM;
  const bool top_covered = !cut_vertically && edgeCovered(regions, r, true, on_floor);
  const bool foot_covered =
      !cut_vertically && !top_covered && edgeCovered(regions, r, false, on_floor);
  out.occluded = top_covered || foot_covered;
  if (out.occluded) out.confidence *= 0.7;
  if (!cut_vertically && !out.occluded) {
    const double floor_share = floorShareUnder(regions, r, 2);
    if (floor_share >= 0 && floor_share < params_.min_floor_under_goal) return false;
  }
  if (cut_vertically || out.occluded) {
    // Only a lower bound on the aspect is left: the visible height is too small.
    const double seen_aspect = static_cast<double>(r.width()) / r.height();
    // Cut at a side with its top or foot hidden, nothing of its size is left
    // to check: a beacon's band at the image border, its foot meeting the
    // white border wall behind, was the yellow goal to the filter.
    if (cut_left || cut_right) return !out.occluded;
    if (seen_aspect * tol < aspect) return false;
    if (!out.occluded) return true;
    // The edge left in view still gives the distance, and with it the width
    // the goal must show. Something in front may hide its foot and part of
    // its width, but not most of it: a beacon's band over a robot's back is
    // as wide as a goal 14 m off while its top says 1.7 m.
    const double d_edge = geometry_.distanceFromRow(top_covered ? bottom(r) : top(r),
                                                    top_covered ? spec.bottomZ() : spec.topZ(),
                                                    camera.height_m, camera.tilt_rad);
    if (d_edge < 0) return false;
    const double expected_width =
        geometry_.widthInImagePx(spec.width_m, d_edge, out.bearing_rad - camera.pan_rad);
    if (expected_width < 0) return true;  // cannot be checked
    return r.width() * params_.max_goal_hidden_width_factor >= expected_width;
  }
  const double d =
      geometry_.distanceFromRows(top(r), bottom(r), spec.topZ(), spec.bottomZ(), camera.tilt_rad);
  if (!(d >= params_.min_distance_m && d <= params_.max_distance_m)) return false;
  // Its foot stands on the floor at that distance: a beacon's band, cut at
  // the image's side where its width says nothing, spans rows a goal would
  // 3 times as far off, but its lower edge is above the lens, where no
  // goal's foot can show. Corridor 1 put its yellow goal 2.5 m from where it
  // stood once the band's yellow was learnt.
  const double d_foot =
      geometry_.distanceFromRow(bottom(r), spec.bottomZ(), camera.height_m, camera.tilt_rad);
  if (!(d_foot > 0) || !within(d_foot, d, tol)) return false;
  const double half = std::atan(spec.width_m / 2 / d);
  const double expected_width =
      geometry_.widthInImagePx(spec.width_m, d, out.bearing_rad - camera.pan_rad);
  if (expected_width < 0) return false;
  if (cut_left || cut_right) {
    if (r.width() > expected_width * tol) return false;
    if (cut_left != cut_right) {
      // One true edge and the width the height implies place the centre better
      // than the visible middle does.
      const double edge = cut_right ? geometry_.bearingOfColumn(left(r)) - half
                                    : geometry_.bearingOfColumn(right(r)) + half;
      out.bearing_rad = hal::wrapAngle(edge + camera.pan_rad);
      out.bearing_sigma_rad = std::hypot(params_.bearing_sigma_rad, 0.3 * half);
    }
    return true;
  }
  if (!within(r.width(), expected_width, tol)) return false;
  setDistance(d, r.height(), out);
  // The side walls reach toward the field, so the edges the distance comes
  // from are nearer than the back wall the landmark is: a goal's distance is
  // short by up to its depth (26 % seen from the side, close up), and its
  // middle column leans toward the nearer side wall. A bias the filter would
  // average into the pose, so by default a goal gives a looser bearing only.
  out.bearing_sigma_rad = std::max(out.bearing_sigma_rad, params_.goal_bearing_sigma_rad);
  out.has_distance = params_.goal_distances;
  return true;
}

}  // namespace autochroma::perception
