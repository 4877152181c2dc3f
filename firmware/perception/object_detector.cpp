#include "perception/object_detector.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace autochroma::perception {
namespace {

using vision::Region;

// Elevations this close to straight up or down have no usable tangent.
constexpr double kMaxElevationRad = std::numbers::pi / 2 - 1e-3;
// An object whose foot is this low stands on the floor.
constexpr double kOnFloorM = 0.01;

double fill(const Region& r) {
  return static_cast<double>(r.area_px) / (static_cast<double>(r.width()) * r.height());
}

// Continuous edges of a region's box: pixel i spans [i, i + 1).
double left(const Region& r) {
  return r.x_min;
}
double right(const Region& r) {
  return r.x_max + 1.0;
}
double top(const Region& r) {
  return r.y_min;
}
double bottom(const Region& r) {
  return r.y_max + 1.0;
}

bool within(double seen, double expected, double tolerance) {
  return seen <= expected * tolerance && seen * tolerance >= expected;
}

vision::Label label(planning::ColorIndex c) {
  return static_cast<vision::Label>(c);
}

void require(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(what);
}

}  // namespace

CameraGeometry::CameraGeometry(const hal::CameraIntrinsics& camera)
    : width_px_(camera.width_px), height_px_(camera.height_px) {
  require(camera.width_px > 0 && camera.height_px > 0,
          "camera: width_px and height_px must be > 0");
  require(camera.fov_horizontal_rad > 0 && camera.fov_horizontal_rad < std::numbers::pi &&
              camera.fov_vertical_rad > 0 && camera.fov_vertical_rad < std::numbers::pi,
          "camera: fields of view must be in (0, pi)");
  focal_h_px_ = (width_px_ / 2.0) / std::tan(camera.fov_horizontal_rad / 2);
  focal_v_px_ = (height_px_ / 2.0) / std::tan(camera.fov_vertical_rad / 2);
}

double CameraGeometry::bearingOfColumn(double x_px) const {
  return std::atan((width_px_ / 2.0 - x_px) / focal_h_px_);
}

double CameraGeometry::columnOfBearing(double camera_bearing_rad) const {
  return width_px_ / 2.0 - focal_h_px_ * std::tan(camera_bearing_rad);
}

double CameraGeometry::elevationOfRow(double y_px, double tilt_rad) const {
  return tilt_rad + std::atan((height_px_ / 2.0 - y_px) / focal_v_px_);
}

double CameraGeometry::rowOfElevation(double elevation_rad, double tilt_rad) const {
  return height_px_ / 2.0 - focal_v_px_ * std::tan(elevation_rad - tilt_rad);
}

double CameraGeometry::distanceFromRows(double y_top_px, double y_bottom_px, double z_top_m,
                                        double z_bottom_m, double tilt_rad) const {
  const double e_top = elevationOfRow(y_top_px, tilt_rad);
  const double e_bottom = elevationOfRow(y_bottom_px, tilt_rad);
  if (std::abs(e_top) > kMaxElevationRad || std::abs(e_bottom) > kMaxElevationRad) return -1.0;
  const double spread = std::tan(e_top) - std::tan(e_bottom);
  if (!(spread > 1e-9) || !(z_top_m > z_bottom_m)) return -1.0;
  return (z_top_m - z_bottom_m) / spread;
}

double CameraGeometry::distanceFromRow(double y_px, double z_m, double lens_height_m,
                                       double tilt_rad) const {
  const double tan_e = std::tan(elevationOfRow(y_px, tilt_rad));
  if (std::abs(tan_e) < 1e-6) return -1.0;
  const double d = (z_m - lens_height_m) / tan_e;
  return d > 0 ? d : -1.0;
}

double CameraGeometry::widthInImagePx(double width_m, double distance_m,
                                      double camera_bearing_rad) const {
  const double half = std::atan(width_m / 2 / distance_m);
  if (std::abs(camera_bearing_rad) + half > kMaxElevationRad) return -1.0;
  return columnOfBearing(camera_bearing_rad - half) - columnOfBearing(camera_bearing_rad + half);
}

ObjectDetector::ObjectDetector(LandmarkTable table, const hal::CameraIntrinsics& camera,
                               const DetectorParams& params)
    : table_(std::move(table)), geometry_(camera), params_(params) {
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
    return l >= 0 && l < static_cast<int>(table_.landmarks.size());
  };
  for (const BeaconSpec& b : table_.beacons) {
    require(color_ok(b.top_color) && color_ok(b.bottom_color) && landmark_ok(b.landmark) &&
                b.width_m > 0 && b.topZ() > b.boundaryZ() && b.boundaryZ() > b.bottomZ(),
            "table: a beacon has a bad colour, landmark or size");
  }
  for (const GoalSpec& g : table_.goals) {
    require(color_ok(g.color) && landmark_ok(g.landmark) && g.width_m > 0 && g.height_m > 0,
            "table: a goal has a bad colour, landmark or size");
  }
  for (const BallSpec& b : table_.balls)
    require(color_ok(b.color) && b.diameter_m > 0, "table: a ball has a bad colour or size");
  for (const planning::ColorIndex c : table_.floor_colors) {
    require(color_ok(c), "table: a floor colour is not a label");
    floor_color_[static_cast<std::size_t>(c)] = true;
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

bool ObjectDetector::isUsed(const Region* r) const {
  return std::find(used_.begin(), used_.end(), r) != used_.end();
}

bool ObjectDetector::plausibleBand(const Region& band, double width_m, double height_m) const {
  if (band.area_px < params_.min_band_area_px || fill(band) < params_.min_fill) return false;
  if (touchesBorder(band)) return true;  // a cut band has no reliable shape
  const double aspect = static_cast<double>(band.width()) / band.height();
  return within(aspect, width_m / height_m, params_.size_tolerance);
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

bool ObjectDetector::detectBall(const Region& r, int ball, const hal::CameraPose& camera,
                                Detection& out) const {
  const BallSpec& spec = table_.balls[static_cast<std::size_t>(ball)];
  if (r.area_px < params_.min_ball_area_px || fill(r) < params_.min_fill) return false;
  const double radius = spec.diameter_m / 2;
  if (!horizonAllows(r, spec.center_z_m - radius, spec.center_z_m + radius, camera)) return false;
  out = Detection{};
  out.kind = DetectionKind::kBall;
  out.landmark = -1;
  out.spec = ball;
  out.box = {r.x_min, r.y_min, r.x_max + 1, r.y_max + 1};
  out.clipped = touchesBorder(r);
  setBearing(left(r), right(r), r.x_min <= 0 || r.x_max >= geometry_.width() - 1, camera, out);
  out.confidence = std::min(1.0, r.area_px / (4.0 * params_.min_ball_area_px));
  if (out.clipped) {
    out.confidence *= 0.5;
    return true;
  }
  const double aspect = static_cast<double>(r.width()) / r.height();
  if (!within(aspect, 1.0, params_.ball_aspect_tolerance)) return false;
  // The angular diameter: the larger of the two, as a partly hidden ball loses one.
  const double across = geometry_.bearingOfColumn(left(r)) - geometry_.bearingOfColumn(right(r));
  const double up = geometry_.elevationOfRow(top(r), camera.tilt_rad) -
                    geometry_.elevationOfRow(bottom(r), camera.tilt_rad);
  const double angle = std::max(across, up);
  if (!(angle > 0 && angle < std::numbers::pi)) return false;
  const double range = radius / std::sin(angle / 2);  // lens to the ball's centre
  const double dz = spec.center_z_m - camera.height_m;
  if (range <= std::abs(dz)) return false;
  const double d = std::sqrt(range * range - dz * dz);
  if (!(d >= params_.min_distance_m && d <= params_.max_distance_m)) return false;
  setDistance(d, std::max(r.width(), r.height()), out);
  return true;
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
