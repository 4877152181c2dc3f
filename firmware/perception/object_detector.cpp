#include "perception/object_detector.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstddef>
#include <string>

#include "perception/region_edges.hpp"

namespace autochroma::perception {

using detail::bottom;
using detail::label;
using detail::top;
using vision::Region;

base::Status checkDetector(const LandmarkTable& table, const hal::CameraIntrinsics& camera,
                           const DetectorParams& params) {
  if (base::Status lens = planning::checkIntrinsics(camera); !lens) return lens;
  std::string error;  // the first check that fails
  const auto require = [&error](bool ok, const char* what) {
    if (!ok && error.empty()) error = what;
  };
  require(params.size_tolerance >= 1.0, "size_tolerance must be >= 1");
  require(params.ball_aspect_tolerance >= 1.0, "ball_aspect_tolerance must be >= 1");
  require(params.bearing_sigma_rad > 0 && params.distance_sigma_fraction > 0 &&
              params.distance_rounding_px >= 0 && params.distance_sigma_floor_m >= 0,
          "sigmas must be > 0");
  require(params.max_candidates_per_color > 0, "max_candidates_per_color must be > 0");
  require(params.max_goal_hidden_width_factor >= 1.0, "max_goal_hidden_width_factor must be >= 1");
  require(params.min_floor_under_goal >= 0 && params.min_floor_under_goal <= 1,
          "min_floor_under_goal must be in [0, 1]");
  require(params.min_distance_m > 0 && params.min_distance_m < params.max_distance_m,
          "0 < min_distance_m < max_distance_m is required");
  const auto color_ok = [](planning::ColorIndex c) { return c >= 0 && c < vision::kMaxColors; };
  const auto landmark_ok = [&](int l) {
    return l >= 0 && l < static_cast<int>(table.landmarks.size());
  };
  for (const BeaconSpec& b : table.beacons) {
    require(color_ok(b.top_color) && color_ok(b.bottom_color) && landmark_ok(b.landmark) &&
                b.width_m > 0 && b.topZ() > b.boundaryZ() && b.boundaryZ() > b.bottomZ(),
            "table: a beacon has a bad colour, landmark or size");
  }
  for (const GoalSpec& g : table.goals) {
    require(color_ok(g.color) && landmark_ok(g.landmark) && g.width_m > 0 && g.height_m > 0,
            "table: a goal has a bad colour, landmark or size");
  }
  for (const BallSpec& b : table.balls)
    require(color_ok(b.color) && b.diameter_m > 0, "table: a ball has a bad colour or size");
  for (const planning::ColorIndex c : table.floor_colors)
    require(color_ok(c), "table: a floor colour is not a label");
  if (!error.empty()) return base::Error{error};
  return base::Ok{};
}

base::Expected<ObjectDetector> ObjectDetector::create(LandmarkTable table,
                                                      const hal::CameraIntrinsics& camera,
                                                      const DetectorParams& params) {
  if (base::Status ok = checkDetector(table, camera, params); !ok) return base::Error{ok.error()};
  return ObjectDetector(std::move(table), camera, params);
}

ObjectDetector::ObjectDetector(LandmarkTable table, const hal::CameraIntrinsics& camera,
                               const DetectorParams& params)
    : table_(std::move(table)), geometry_(camera), params_(params) {
  assert(checkDetector(table_, camera, params_).ok());
  for (const planning::ColorIndex c : table_.floor_colors) {
    if (c >= 0 && c < vision::kMaxColors) floor_color_[static_cast<std::size_t>(c)] = true;
  }
  // The most a frame can need: every pair of candidates for every beacon, and
  // one or two regions per object.
  const auto limit = static_cast<std::size_t>(params.max_candidates_per_color);
  pairs_.reserve(table_.beacons.size() * limit * limit);
  used_.reserve(2 * table_.beacons.size() + table_.goals.size() + table_.balls.size());
}

bool ObjectDetector::touchesBorder(const Region& r) const {
  return r.x_min <= 0 || r.y_min <= 0 || r.x_max >= geometry_.width() - 1 ||
         r.y_max >= geometry_.height() - 1;
}

bool ObjectDetector::edgeCovered(const vision::RegionExtractor& regions, const Region& r,
                                 bool top_edge, bool stands_on_floor, int base_color) const {
  for (const Region& o : regions.all()) {
    // Unlabelled pixels (the room, when regions of them are found) hide nothing.
    if (o.color == r.color || o.color == vision::kUnlabeled) continue;
    // Nor does the object's own base under it.
    if (!top_edge && o.color == base_color) continue;
    // The carpet and the lines meet the foot of whatever stands on them.
    if (!top_edge && stands_on_floor && floor_color_[o.color]) continue;
    const int gap = top_edge ? r.y_min - (o.y_max + 1) : o.y_min - (r.y_max + 1);
    const bool spans = o.x_min <= r.x_min && o.x_max >= r.x_max;
    const bool wider = o.x_min < r.x_min - 1 || o.x_max > r.x_max + 1;
    if (std::abs(gap) <= 1 && spans && wider) return true;
  }
  return false;
}

bool ObjectDetector::isUsed(const Region* r) const {
  return std::find(used_.begin(), used_.end(), r) != used_.end();
}

bool ObjectDetector::horizonAllows(const Region& r, double z_bottom_m, double z_top_m,
                                   const hal::CameraPose& camera) const {
  const double horizon = geometry_.horizonRow(camera.tilt_rad);
  const double tol = params_.horizon_tolerance_px;
  // A cut edge could be anywhere beyond the border.
  const double y_top = r.y_min <= 0 ? -1e9 : top(r);
  const double y_bottom = r.y_max >= geometry_.height() - 1 ? 1e9 : bottom(r);
  if (z_bottom_m >= camera.height_m) return y_bottom <= horizon + tol;  // wholly above the lens
  if (z_top_m <= camera.height_m) return y_top >= horizon - tol;        // wholly below
  return y_top <= horizon + tol && y_bottom >= horizon - tol;
}

void ObjectDetector::setBearing(double x0_px, double x1_px, bool clipped,
                                const hal::CameraPose& camera, Detection& out) const {
  const double b0 = geometry_.bearingOfColumn(x0_px);
  const double b1 = geometry_.bearingOfColumn(x1_px);
  out.bearing_rad = hal::wrapAngle(0.5 * (b0 + b1) + camera.pan_rad);
  // A cut object's centre is somewhere beyond its visible middle.
  out.bearing_sigma_rad =
      clipped ? std::hypot(params_.bearing_sigma_rad, b0 - b1) : params_.bearing_sigma_rad;
}

void ObjectDetector::setDistance(double distance_m, double extent_px, Detection& out) const {
  out.distance_m = distance_m;
  const double fraction =
      std::hypot(params_.distance_sigma_fraction, params_.distance_rounding_px / extent_px);
  out.distance_sigma_m = std::max(params_.distance_sigma_floor_m, fraction * distance_m);
  out.has_distance = true;
}

void ObjectDetector::detect(const vision::RegionExtractor& regions, const hal::CameraPose& camera,
                            std::vector<Detection>& out) {
  out.clear();
  used_.clear();
  // Beacons first: their bands share colours with goals, and a band pair is the
  // stronger evidence.
  findBandPairs(regions, camera);
  for (const BandPair& pair : pairs_) {
    const bool seen = std::any_of(out.begin(), out.end(), [&](const Detection& d) {
      return d.kind == DetectionKind::kBeacon && d.spec == pair.beacon;
    });
    if (seen || isUsed(pair.top) || isUsed(pair.bottom)) continue;
    Detection d;
    if (!detectBeacon(pair, regions, camera, d)) continue;
    out.push_back(d);
    used_.push_back(pair.top);
    used_.push_back(pair.bottom);
  }

  const auto limit = static_cast<std::size_t>(params_.max_candidates_per_color);
  const auto first = [&](const Region& r, auto&& test) {
    if (isUsed(&r)) return false;
    Detection d;
    if (!test(r, d)) return false;
    out.push_back(d);
    used_.push_back(&r);
    return true;
  };
  for (std::size_t g = 0; g < table_.goals.size(); ++g) {
    const auto candidates = regions.regions(label(table_.goals[g].color));
    for (const Region& r : candidates.first(std::min(limit, candidates.size()))) {
      const auto test = [&](const Region& region, Detection& d) {
        return detectGoal(region, static_cast<int>(g), regions, camera, d);
      };
      if (first(r, test)) break;
    }
  }
  for (std::size_t b = 0; b < table_.balls.size(); ++b) {
    const auto candidates = regions.regions(label(table_.balls[b].color));
    for (const Region& r : candidates.first(std::min(limit, candidates.size()))) {
      const auto test = [&](const Region& region, Detection& d) {
        return detectBall(region, static_cast<int>(b), camera, d);
      };
      if (first(r, test)) break;
    }
  }
}

void appendObservations(std::span<const Detection> detections,
                        std::vector<localization::LandmarkObservation>& out) {
  for (const Detection& d : detections) {
    if (d.landmark < 0) continue;
    localization::LandmarkObservation o;
    o.landmark = d.landmark;
    o.bearing_rad = d.bearing_rad;
    o.bearing_sigma_rad = d.bearing_sigma_rad;
    o.has_distance = d.has_distance;
    o.distance_m = d.has_distance ? d.distance_m : 0.0;
    if (d.has_distance) o.distance_sigma_m = d.distance_sigma_m;
    out.push_back(o);
  }
}

std::vector<localization::LandmarkObservation> toObservations(
    std::span<const Detection> detections) {
  std::vector<localization::LandmarkObservation> out;
  out.reserve(detections.size());
  appendObservations(detections, out);
  return out;
}

}  // namespace autochroma::perception
