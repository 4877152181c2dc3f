// Beacons: two bands of their colours, one on the other (object_detector.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "perception/object_detector.hpp"
#include "perception/region_edges.hpp"

namespace autochroma::perception {

using detail::bottom;
using detail::fill;
using detail::label;
using detail::left;
using detail::right;
using detail::top;
using detail::within;
using vision::Region;

bool ObjectDetector::plausibleBand(const Region& band, double width_m, double height_m) const {
  if (band.area_px < params_.min_band_area_px || fill(band) < params_.min_fill) return false;
  if (touchesBorder(band)) return true;  // a cut band has no reliable shape
  const double aspect = static_cast<double>(band.width()) / band.height();
  return within(aspect, width_m / height_m, params_.size_tolerance);
}

void ObjectDetector::findBandPairs(const vision::RegionExtractor& regions,
                                   const hal::CameraPose& camera) {
  pairs_.clear();
  const auto limit = static_cast<std::size_t>(params_.max_candidates_per_color);
  for (std::size_t i = 0; i < table_.beacons.size(); ++i) {
    const BeaconSpec& spec = table_.beacons[i];
    const auto tops = regions.regions(label(spec.top_color));
    const auto bottoms = regions.regions(label(spec.bottom_color));
    for (const Region& t : tops.first(std::min(limit, tops.size()))) {
      if (!plausibleBand(t, spec.width_m, spec.top_height_m) ||
          !horizonAllows(t, spec.boundaryZ(), spec.topZ(), camera)) {
        continue;
      }
      for (const Region& b : bottoms.first(std::min(limit, bottoms.size()))) {
        if (!plausibleBand(b, spec.width_m, spec.bottom_height_m) ||
            !horizonAllows(b, spec.bottomZ(), spec.boundaryZ(), camera)) {
          continue;
        }
        // In order and adjacent: the top band's foot meets the bottom band's top.
        if (!(t.centroid_y < b.centroid_y)) continue;
        const double gap = top(b) - bottom(t);
        const double allowed = params_.max_band_gap * 0.5 * (t.height() + b.height()) + 1.0;
        if (std::abs(gap) > allowed) continue;
        const int narrower = std::min(t.width(), b.width());
        const int overlap = std::min(t.x_max, b.x_max) - std::max(t.x_min, b.x_min) + 1;
        if (overlap < params_.min_band_overlap * narrower) continue;
        const double ratio = static_cast<double>(narrower) / std::max(t.width(), b.width());
        const bool cut_sideways = t.x_min <= 0 || b.x_min <= 0 ||
                                  t.x_max >= geometry_.width() - 1 ||
                                  b.x_max >= geometry_.width() - 1;
        if (!cut_sideways && ratio < params_.min_band_width_ratio) continue;
        pairs_.push_back(BandPair{&t, &b, static_cast<int>(i), (t.area_px + b.area_px) * ratio});
      }
    }
  }
  std::sort(pairs_.begin(), pairs_.end(),
            [](const BandPair& a, const BandPair& b) { return a.score > b.score; });
}

bool ObjectDetector::detectBeacon(const BandPair& pair, const vision::RegionExtractor& regions,
                                  const hal::CameraPose& camera, Detection& out) const {
  const BeaconSpec& spec = table_.beacons[static_cast<std::size_t>(pair.beacon)];
  const Region& t = *pair.top;
  const Region& b = *pair.bottom;
  out = Detection{};
  out.kind = DetectionKind::kBeacon;
  out.landmark = spec.landmark;
  out.spec = pair.beacon;
  out.box = {std::min(t.x_min, b.x_min), t.y_min, std::max(t.x_max, b.x_max) + 1, b.y_max + 1};
  out.clipped = touchesBorder(t) || touchesBorder(b);
  const bool cut_sideways = out.box.x0 <= 0 || out.box.x1 >= geometry_.width();
  // The bands' mean edges: one stray column in one band moves the bearing half as far.
  setBearing(0.5 * (left(t) + left(b)), 0.5 * (right(t) + right(b)), cut_sideways, camera, out);

  const double min_area = std::min(t.area_px, b.area_px);
  const double ratio =
      static_cast<double>(std::min(t.width(), b.width())) / std::max(t.width(), b.width());
  out.confidence = std::min(1.0, min_area / (4.0 * params_.min_band_area_px)) * ratio;
  if (out.clipped) {
    out.confidence *= 0.5;
    return true;
  }
  // Below the bottom band stands the pole, and behind its foot the field
  // lines, which the pole's colour joins into one region wider than the band:
  // floor colours there hide nothing.
  out.occluded =
      edgeCovered(regions, t, true, false) || edgeCovered(regions, b, false, true, spec.base_color);
  if (out.occluded) {
    out.confidence *= 0.7;
    return true;
  }

  // Top of the top band to the foot of the bottom band: the longest known height.
  const double d =
      geometry_.distanceFromRows(top(t), bottom(b), spec.topZ(), spec.bottomZ(), camera.tilt_rad);
  if (!(d >= params_.min_distance_m && d <= params_.max_distance_m)) return false;
  // The shape must fit that distance: the bands' width, and where they meet.
  const double expected_width =
      geometry_.widthInImagePx(spec.width_m, d, out.bearing_rad - camera.pan_rad);
  if (expected_width < 0) return false;
  if (!within(0.5 * (t.width() + b.width()), expected_width, params_.size_tolerance)) {
    return false;
  }
  // Where the bands should meet, from the measured top and foot alone (the
  // heights split the tangents of the elevations in proportion), so that an
  // error in the head's tilt or height does not move it.
  const double tan_top = std::tan(geometry_.elevationOfRow(top(t), camera.tilt_rad));
  const double tan_bottom = std::tan(geometry_.elevationOfRow(bottom(b), camera.tilt_rad));
  const double share = (spec.topZ() - spec.boundaryZ()) / (spec.topZ() - spec.bottomZ());
  const double boundary = geometry_.rowOfElevation(
      std::atan(tan_top - share * (tan_top - tan_bottom)), camera.tilt_rad);
  if (!within(t.height(), boundary - top(t), params_.size_tolerance) ||
      !within(b.height(), bottom(b) - boundary, params_.size_tolerance)) {
    return false;
  }
  setDistance(d, bottom(b) - top(t), out);
  return true;
}

}  // namespace autochroma::perception
