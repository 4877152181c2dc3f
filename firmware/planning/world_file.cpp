#include "planning/world_file.hpp"

#include <google/protobuf/io/tokenizer.h>
#include <google/protobuf/text_format.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>

#include "base/atomic_file.hpp"

namespace autochroma::planning {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kEps = 1e-9;
// An ERS-7 is about 30 cm tall: it cannot stand under anything lower, so a
// pose inside the footprint of such an object is inside the object.
constexpr double kRobotHeight_m = 0.3;
constexpr double kDefaultRoomHeight_m = 2.5;
constexpr double kDefaultHorizon_m = 0.6;
// A box at least this many times as wide as it is deep is a face (a wall),
// seen foreshortened from the side; a chunkier one looks alike from all sides.
constexpr double kFaceAspect = 3.0;
constexpr double kElongatedAspect = 1.5;
constexpr int kMaxPaletteColours = 16;  // sim::kMaxPalette
// The wheeled robot's defaults (proto/world.proto, WheeledRobot).
constexpr double kDefaultBodyRadius_m = 0.25;
constexpr double kDefaultBodyHeight_m = 0.25;

// Keeps the first error protobuf's parser reports, with 1-based positions.
class FirstError : public google::protobuf::io::ErrorCollector {
 public:
  explicit FirstError(const std::string& source) : source_(source) {}
  void AddError(int line, google::protobuf::io::ColumnNumber column,
                const std::string& message) override {
    if (!message_.empty()) return;
    message_ = source_ + ":" + std::to_string(line + 1) + ":" + std::to_string(column + 1) + ": " +
               message;
  }
  const std::string& message() const { return message_; }

 private:
  std::string source_;
  std::string message_;
};

// Parses text format into `out`; the first syntax error, or "".
std::string parseText(std::string_view text, const std::string& source,
                      google::protobuf::Message* out) {
  FirstError errors(source);
  google::protobuf::TextFormat::Parser parser;
  parser.RecordErrorsTo(&errors);
  const std::string owned(text);
  if (parser.ParseFromString(owned, out)) return "";
  if (!errors.message().empty()) return errors.message();
  return source + ": not a " + out->GetDescriptor()->name() + " in text format";
}

std::string fmt(double v) {
  std::array<char, 32> buf{};
  const auto [end, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return ec == std::errc{} ? std::string(buf.data(), end) : std::string("?");
}

std::string at(const std::string& field, int i) {
  return field + "[" + std::to_string(i) + "]";
}

bool validName(const std::string& s) {
  if (s.empty() || s.size() > 63) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
    if (!ok) return false;
  }
  return true;
}

std::string objectName(int i, const world::Object& o) {
  return at("objects", i) + " \"" + o.label() + "\"";
}

// Collects the first problem; later checks are skipped once one is found.
class Check {
 public:
  bool failed() const { return !message_.empty(); }
  const std::string& message() const { return message_; }
  void fail(const std::string& message) {
    if (message_.empty()) message_ = message;
  }
  void finite(const std::string& field, double v) {
    if (!failed() && !std::isfinite(v)) fail(field + ": must be a finite number");
  }
  void atLeast(const std::string& field, double v, double lo) {
    finite(field, v);
    if (!failed() && v < lo) fail(field + ": must be >= " + fmt(lo));
  }
  void inRange(const std::string& field, double v, double lo, double hi) {
    finite(field, v);
    if (!failed() && (v < lo || v > hi)) {
      fail(field + ": must be in [" + fmt(lo) + ", " + fmt(hi) + "]");
    }
  }
  void vec(const std::string& field, const world::Vec3& p) {
    finite(field + ".x_m", p.x_m());
    finite(field + ".y_m", p.y_m());
    finite(field + ".z_m", p.z_m());
  }

 private:
  std::string message_;
};

struct Bounds {
  double x_min, x_max, y_min, y_max;
  bool contains(double x, double y) const {
    return x >= x_min - kEps && x <= x_max + kEps && y >= y_min - kEps && y <= y_max + kEps;
  }
};

Bounds fieldBounds(const world::World& w) {
  const world::Field& f = w.field();
  return {f.x_min_m(), f.x_max_m(), f.y_min_m(), f.y_max_m()};
}

Bounds roomBounds(const world::World& w) {
  if (w.sim().has_room_bounds()) {
    const world::Field& r = w.sim().room_bounds();
    return {r.x_min_m(), r.x_max_m(), r.y_min_m(), r.y_max_m()};
  }
  const Bounds f = fieldBounds(w);
  return {f.x_min - 1.0, f.x_max + 1.0, f.y_min - 1.0, f.y_max + 1.0};
}

double roomHeight(const world::World& w) {
  return w.sim().room_height_m() > 0 ? w.sim().room_height_m() : kDefaultRoomHeight_m;
}

// Half sizes of an object's footprint along its local x and y, or its radius
// (round footprints) in both.
struct Footprint {
  bool round = false;
  double half_x = 0.0;
  double half_y = 0.0;
};

Footprint footprint(const world::Object& o) {
  switch (o.geometry()) {
    case world::BOX:
      return {false, o.depth_m() / 2, o.width_m() / 2};
    case world::PLANE:
      return {false, o.width_m() / 2, o.height_m() / 2};
    default:  // CYLINDER, SPHERE: a disc of diameter width_m
      return {true, o.width_m() / 2, o.width_m() / 2};
  }
}

double bottom(const world::Object& o) {
  switch (o.geometry()) {
    case world::PLANE:
      return 0.0;
    case world::SPHERE:
      return o.position().z_m() - o.width_m() / 2;
    default:
      return o.position().z_m() - o.height_m() / 2;
  }
}

double top(const world::Object& o) {
  switch (o.geometry()) {
    case world::PLANE:
      return 0.0;
    case world::SPHERE:
      return o.position().z_m() + o.width_m() / 2;
    default:
      return bottom(o) + o.height_m();
  }
}

// The footprint's axis-aligned extent in the world.
Bounds extent(const world::Object& o) {
  const Footprint f = footprint(o);
  const double c = std::abs(std::cos(o.yaw_deg() * kDegToRad));
  const double s = std::abs(std::sin(o.yaw_deg() * kDegToRad));
  const double hx = f.round ? f.half_x : c * f.half_x + s * f.half_y;
  const double hy = f.round ? f.half_y : s * f.half_x + c * f.half_y;
  const double x = o.position().x_m();
  const double y = o.position().y_m();
  return {x - hx, x + hx, y - hy, y + hy};
}

bool inside(const world::Object& o, double x, double y) {
  const Footprint f = footprint(o);
  const double dx = x - o.position().x_m();
  const double dy = y - o.position().y_m();
  if (f.round) return std::hypot(dx, dy) < f.half_x;
  const double c = std::cos(o.yaw_deg() * kDegToRad);
  const double s = std::sin(o.yaw_deg() * kDegToRad);
  const double lx = c * dx + s * dy;
  const double ly = -s * dx + c * dy;
  return std::abs(lx) < f.half_x && std::abs(ly) < f.half_y;
}

// The room first: objects and lamps are checked against it.
void checkRoom(const world::World& w, Check& check) {
  check.atLeast("sim.room_height_m", w.sim().room_height_m(), 0);
  if (check.failed() || !w.sim().has_room_bounds()) return;
  const Bounds r = roomBounds(w);
  const Bounds f = fieldBounds(w);
  if (!std::isfinite(r.x_min + r.x_max + r.y_min + r.y_max) || !(r.x_min < r.x_max) ||
      !(r.y_min < r.y_max)) {
    return check.fail(
        "sim.room_bounds: finite x_min_m < x_max_m and y_min_m < y_max_m are required");
  }
  if (!r.contains(f.x_min, f.y_min) || !r.contains(f.x_max, f.y_max)) {
    check.fail("sim.room_bounds: must contain the field");
  }
}

void checkObjects(const world::World& w, const std::set<std::string>& colors, Check& check) {
  std::map<std::string, int> labels;
  for (int i = 0; i < w.objects_size(); ++i) {
    const world::Object& o = w.objects(i);
    if (o.label().empty()) return check.fail(at("objects", i) + ": label is missing");
    if (!labels.emplace(o.label(), i).second) {
      return check.fail(objectName(i, o) + ": label repeated");
    }
  }
  const Bounds room = roomBounds(w);
  const double ceiling = roomHeight(w);
  for (int i = 0; i < w.objects_size() && !check.failed(); ++i) {
    const world::Object& o = w.objects(i);
    const std::string name = objectName(i, o);
    if (!colors.count(o.color())) {
      return check.fail(name + ": color \"" + o.color() + "\" is not one of colors");
    }
    if (o.geometry() == world::GEOMETRY_UNSPECIFIED) {
      return check.fail(name + ": geometry is missing");
    }
    if (!world::Geometry_IsValid(o.geometry())) {
      return check.fail(name + ": geometry " + std::to_string(o.geometry()) + " is unknown");
    }
    if (!(o.width_m() > 0) || !(o.height_m() > 0) || !(o.depth_m() >= 0) ||
        !std::isfinite(o.width_m() + o.height_m() + o.depth_m())) {
      return check.fail(name + ": width_m and height_m must be > 0, depth_m >= 0");
    }
    check.vec(name + ": position", o.position());
    check.finite(name + ": yaw_deg", o.yaw_deg());
    if (check.failed()) return;
    for (const std::string& need : o.needs()) {
      if (!colors.count(need)) {
        return check.fail(name + ": needs \"" + need + "\", which is not one of colors");
      }
      if (need == o.color()) return check.fail(name + ": needs its own colour");
    }
    if (!o.part_of().empty()) {
      const auto whole = labels.find(o.part_of());
      if (whole == labels.end()) {
        return check.fail(name + ": part_of \"" + o.part_of() + "\" is not an object");
      }
      if (whole->second == i) return check.fail(name + ": part_of itself");
      const world::Object& parent = w.objects(whole->second);
      if (!parent.part_of().empty()) {
        return check.fail(name + ": part_of \"" + o.part_of() + "\", which is itself part of \"" +
                          parent.part_of() + "\"");
      }
    }
    if (o.geometry() == world::PLANE && o.position().z_m() != 0.0) {
      return check.fail(name + ": a PLANE lies on the floor, position.z_m must be 0");
    }
    if (bottom(o) < -kEps) return check.fail(name + ": reaches below the floor (z = 0)");
    const Bounds e = extent(o);
    if (!room.contains(e.x_min, e.y_min) || !room.contains(e.x_max, e.y_max)) {
      return check.fail(name +
                        ": outside the room (sim.room_bounds; default the field grown by 1 m)");
    }
    if (top(o) > ceiling + kEps) {
      return check.fail(name + ": above the room's ceiling (sim.room_height_m, " + fmt(ceiling) +
                        " m)");
    }
  }
}

// A pose the robot stands at: in the field and not inside an object.
void checkPose(const world::World& w, const std::string& field, const world::Pose2& p,
               Check& check) {
  check.finite(field + ".x_m", p.x_m());
  check.finite(field + ".y_m", p.y_m());
  check.finite(field + ".theta_deg", p.theta_deg());
  if (check.failed()) return;
  const std::string where = " at (" + fmt(p.x_m()) + ", " + fmt(p.y_m()) + ")";
  if (!fieldBounds(w).contains(p.x_m(), p.y_m())) {
    return check.fail(field + ": outside the field" + where);
  }
  for (int i = 0; i < w.objects_size(); ++i) {
    const world::Object& o = w.objects(i);
    if (o.geometry() == world::PLANE || bottom(o) >= kRobotHeight_m) continue;
    if (inside(o, p.x_m(), p.y_m())) {
      return check.fail(field + ": inside " + objectName(i, o) + where);
    }
  }
}

void checkRgb(const std::string& field, const world::Rgb& c, Check& check) {
  check.inRange(field + ".r", c.r(), 0, 255);
  check.inRange(field + ".g", c.g(), 0, 255);
  check.inRange(field + ".b", c.b(), 0, 255);
}

void checkAppearance(const std::string& field, const world::Appearance& a, Check& check) {
  checkRgb(field + ".albedo", a.albedo(), check);
  check.inRange(field + ".specular", a.specular(), 0, 1);
  check.inRange(field + ".shininess", a.shininess(), 0, 10000);
  if (!check.failed() && !world::Texture_IsValid(a.texture())) {
    check.fail(field + ".texture: " + std::to_string(a.texture()) + " is unknown");
  }
  check.inRange(field + ".texture_scale_m", a.texture_scale_m(), 0, 100);
  checkRgb(field + ".texture_albedo", a.texture_albedo(), check);
  check.inRange(field + ".shades", a.shades(), 0, 64);
  check.inRange(field + ".contrast", a.contrast(), 0, 1);
  check.inRange(field + ".brightness", a.brightness(), 0, 10);
  if (check.failed()) return;
  if (a.texture() == world::PALETTE &&
      (a.palette_size() < 1 || a.palette_size() > kMaxPaletteColours)) {
    return check.fail(field + ".palette: a PALETTE texture needs 1 to " +
                      std::to_string(kMaxPaletteColours) + " colours, not " +
                      std::to_string(a.palette_size()));
  }
  for (int i = 0; i < a.palette_size(); ++i)
    checkRgb(at(field + ".palette", i), a.palette(i), check);
}

void checkSim(const world::World& w, const std::set<std::string>& labels, Check& check) {
  const world::Sim& s = w.sim();
  std::map<std::string, int> seen;
  for (int i = 0; i < s.appearance_size() && !check.failed(); ++i) {
    const world::Appearance& a = s.appearance(i);
    const std::string field = at("sim.appearance", i);
    if (!labels.count(a.object())) {
      return check.fail(field + ": object \"" + a.object() + "\" is unknown");
    }
    if (const auto [it, fresh] = seen.emplace(a.object(), i); !fresh) {
      return check.fail(field + ": object \"" + a.object() + "\" already has " +
                        at("sim.appearance", it->second));
    }
    checkAppearance(field, a, check);
  }
  if (!s.floor().object().empty()) check.fail("sim.floor.object: must be empty");
  checkAppearance("sim.floor", s.floor(), check);
  if (!s.room().object().empty()) check.fail("sim.room.object: must be empty");
  checkAppearance("sim.room", s.room(), check);
  check.atLeast("sim.ambient", s.ambient(), 0);
  check.atLeast("sim.exposure", s.exposure(), 0);
  check.atLeast("sim.noise_sigma", s.noise_sigma(), 0);
  check.inRange("sim.slippage", s.slippage(), 0, 1);
  check.inRange("sim.vignetting", s.vignetting(), 0, 1);
  check.atLeast("sim.odometry_noise", s.odometry_noise(), 0);
  check.atLeast("sim.head_jitter_deg", s.head_jitter_deg(), 0);
  if (check.failed()) return;
  const Bounds room = roomBounds(w);
  for (int i = 0; i < s.lights_size() && !check.failed(); ++i) {
    const world::Light& l = s.lights(i);
    const std::string field = at("sim.lights", i);
    check.vec(field + ".position", l.position());
    check.atLeast(field + ".intensity", l.intensity(), 0);
    check.atLeast(field + ".length_m", l.length_m(), 0);
    check.atLeast(field + ".falloff_m", l.falloff_m(), 0);
    if (check.failed()) return;
    if (!world::LightKind_IsValid(l.kind())) {
      return check.fail(field + ".kind: " + std::to_string(l.kind()) + " is unknown");
    }
    if (l.kind() == world::TUBE && !(l.length_m() > 0)) {
      return check.fail(field + ".length_m: a TUBE needs a length > 0");
    }
    const world::Vec3& p = l.position();
    if (!room.contains(p.x_m(), p.y_m()) || p.z_m() < 0 || p.z_m() > roomHeight(w) + kEps) {
      return check.fail(field + ".position: outside the room");
    }
  }
}

// Distance from (x, y) to an object's footprint (0 inside).
double footprintDistance(const world::Object& o, double x, double y) {
  const Footprint f = footprint(o);
  const double dx = x - o.position().x_m();
  const double dy = y - o.position().y_m();
  if (f.round) return std::max(0.0, std::hypot(dx, dy) - f.half_x);
  const double c = std::cos(o.yaw_deg() * kDegToRad);
  const double s = std::sin(o.yaw_deg() * kDegToRad);
  const double qx = std::max(0.0, std::abs(c * dx + s * dy) - f.half_x);
  const double qy = std::max(0.0, std::abs(-s * dx + c * dy) - f.half_y);
  return std::hypot(qx, qy);
}

// The first object (not a PLANE, reaching below `height`) within `radius` of
// any point of the segment a-b, or -1.
int obstacleNear(const world::World& w, double ax, double ay, double bx, double by, double radius,
                 double height) {
  const double length = std::hypot(bx - ax, by - ay);
  const int steps = std::max(1, static_cast<int>(std::ceil(length / 0.02)));
  for (int i = 0; i < w.objects_size(); ++i) {
    const world::Object& o = w.objects(i);
    if (o.geometry() == world::PLANE || bottom(o) >= height || top(o) <= 0.02) continue;
    for (int k = 0; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      if (footprintDistance(o, ax + t * (bx - ax), ay + t * (by - ay)) < radius - kEps) return i;
    }
  }
  return -1;
}

void checkOmniRig(const world::World& w, double body_radius, double body_height, Check& check) {
  const world::OmniRig& o = w.wheeled().omni();
  const std::string f = "wheeled.omni.";
  check.inRange(f + "width_px", o.width_px(), 0, 4096);
  check.inRange(f + "height_px", o.height_px(), 0, 4096);
  if (check.failed()) return;
  const hal::OmniIntrinsics in = omniIntrinsics(w);
  check.inRange(f + "center_x_px", o.center_x_px(), 0, in.width_px);
  check.inRange(f + "center_y_px", o.center_y_px(), 0, in.height_px);
  check.atLeast(f + "horizon_radius_px", o.horizon_radius_px(), 0);
  check.atLeast(f + "rim_radius_px", o.rim_radius_px(), 0);
  check.atLeast(f + "body_mask_radius_px", o.body_mask_radius_px(), 0);
  check.inRange(f + "viewpoint_height_m", o.viewpoint_height_m(), 0, roomHeight(w));
  check.inRange(f + "frame_rate_hz", o.frame_rate_hz(), 0, 1000);
  if (check.failed()) return;
  if (!(in.body_mask_radius_px < in.rim_radius_px)) {
    return check.fail(f + "body_mask_radius_px: must be less than rim_radius_px (" +
                      fmt(in.rim_radius_px) + ")");
  }
  if (!(body_height < in.viewpoint_height_m)) {
    return check.fail("wheeled.body_height_m: " + fmt(body_height) +
                      " m must be below the camera's viewpoint (wheeled.omni.viewpoint_height_m, " +
                      fmt(in.viewpoint_height_m) + " m)");
  }
  // The robot's top must lie inside the mask, or free-space learning would
  // take the robot for floor (seed 001: "the top of the robot is always visible").
  const double theta = std::atan2(body_radius, in.viewpoint_height_m - body_height);
  const double edge_px = in.horizon_radius_px * std::tan(theta / 2);
  if (in.body_mask_radius_px < edge_px) {
    check.fail(f + "body_mask_radius_px: " + fmt(in.body_mask_radius_px) +
               " px does not cover the robot's top, which reaches " + fmt(std::ceil(edge_px)) +
               " px");
  }
}

void checkWheeled(const world::World& w, Check& check) {
  if (!w.has_wheeled() || check.failed()) return;
  const world::WheeledRobot& r = w.wheeled();
  check.inRange("wheeled.body_radius_m", r.body_radius_m(), 0, 2);
  check.inRange("wheeled.body_height_m", r.body_height_m(), 0, 2);
  check.atLeast("wheeled.route_speed_mps", r.route_speed_mps(), 0);
  if (check.failed()) return;
  const double radius = r.body_radius_m() > 0 ? r.body_radius_m() : kDefaultBodyRadius_m;
  const double height = r.body_height_m() > 0 ? r.body_height_m() : kDefaultBodyHeight_m;
  checkOmniRig(w, radius, height, check);

  const world::Laser& l = r.laser();
  check.inRange("wheeled.laser.mount_x_m", l.mount_x_m(), -radius, radius);
  check.inRange("wheeled.laser.mount_height_m", l.mount_height_m(), 0, roomHeight(w));
  check.inRange("wheeled.laser.fov_deg", l.fov_deg(), 0, 360);
  check.inRange("wheeled.laser.step_deg", l.step_deg(), 0, 10);
  check.atLeast("wheeled.laser.max_range_m", l.max_range_m(), 0);
  check.atLeast("wheeled.laser.range_sigma_m", l.range_sigma_m(), 0);
  check.inRange("wheeled.laser.scan_rate_hz", l.scan_rate_hz(), 0, 1000);
  if (!check.failed() && l.step_deg() > 0 && l.step_deg() > (l.fov_deg() > 0 ? l.fov_deg() : 180)) {
    check.fail("wheeled.laser.step_deg: must not exceed fov_deg");
  }
  const world::WheeledMotion& m = r.motion();
  check.atLeast("wheeled.motion.max_speed_mps", m.max_speed_mps(), 0);
  check.atLeast("wheeled.motion.max_turn_degps", m.max_turn_degps(), 0);
  check.atLeast("wheeled.motion.odometry_noise", m.odometry_noise(), 0);
  check.inRange("wheeled.motion.slippage", m.slippage(), 0, 1);
  if (check.failed()) return;

  // The operator drives straight from the start through every waypoint: each
  // leg must leave room for the body.
  double x = w.start().x_m();
  double y = w.start().y_m();
  std::string from = "start";
  for (int i = 0; i < r.route_size() && !check.failed(); ++i) {
    const world::Pose2& p = r.route(i);
    const std::string field = at("wheeled.route", i);
    checkPose(w, field, p, check);
    if (check.failed()) return;
    const int hit = obstacleNear(w, x, y, p.x_m(), p.y_m(), radius, height);
    if (hit >= 0) {
      return check.fail(field + ": the way from " + from + " passes within " + fmt(radius) +
                        " m (wheeled.body_radius_m) of " + objectName(hit, w.objects(hit)));
    }
    x = p.x_m();
    y = p.y_m();
    from = field;
  }
}

// The first semantic problem, or "".
std::string validate(const world::World& w) {
  if (w.colors().empty()) return "colors: at least one colour is needed";
  std::set<std::string> colors;
  for (int i = 0; i < w.colors_size(); ++i) {
    const std::string& c = w.colors(i);
    if (!validName(c)) return at("colors", i) + " \"" + c + "\": not a name of [a-z0-9_-]";
    if (!colors.insert(c).second) return at("colors", i) + " \"" + c + "\": repeated";
  }
  const world::Field& f = w.field();
  if (!(f.x_min_m() < f.x_max_m()) || !(f.y_min_m() < f.y_max_m())) {
    return "field: x_min_m < x_max_m and y_min_m < y_max_m are required";
  }
  if (!std::isfinite(f.x_min_m() + f.x_max_m() + f.y_min_m() + f.y_max_m())) {
    return "field: the bounds must be finite";
  }
  Check check;
  checkRoom(w, check);
  checkObjects(w, colors, check);
  checkPose(w, "start", w.start(), check);
  if (check.failed()) return check.message();
  const world::Camera& c = w.camera();
  if (!(c.width_px() >= 0) || !(c.height_px() >= 0) || !(c.fov_horizontal_deg() >= 0) ||
      !(c.fov_horizontal_deg() < 180) || !(c.fov_vertical_deg() >= 0) ||
      !(c.fov_vertical_deg() < 180) || !(c.frame_rate_hz() >= 0) ||
      !std::isfinite(c.frame_rate_hz()) || !(c.height_m() >= 0) || !std::isfinite(c.height_m())) {
    return "camera: sizes, rates and heights must be >= 0 and FOVs below 180 degrees";
  }
  std::set<std::string> localization;
  for (int i = 0; i < w.localization_colors_size(); ++i) {
    const std::string& lc = w.localization_colors(i);
    const std::string field = at("localization_colors", i) + " \"" + lc + "\"";
    if (!colors.count(lc)) return field + ": not one of colors";
    if (!localization.insert(lc).second) return field + ": repeated";
  }
  for (int i = 0; i < w.test_views_size(); ++i)
    checkPose(w, at("test_views", i), w.test_views(i), check);
  for (int i = 0; i < w.test_points_size(); ++i) {
    checkPose(w, at("test_points", i), w.test_points(i), check);
  }
  check.atLeast("horizon_m", w.horizon_m(), 0);
  std::set<std::string> labels;
  for (const world::Object& o : w.objects())
    labels.insert(o.label());
  checkSim(w, labels, check);
  checkWheeled(w, check);
  return check.message();
}

// Moves object `i` and, if it is a whole, its parts with it.
void place(world::World& w, int i, const world::Placement& p) {
  world::Object& o = *w.mutable_objects(i);
  const world::Vec3 from = o.position();
  const world::Vec3 to = p.has_position() ? p.position() : from;
  const double turn_rad = (p.yaw_deg() - o.yaw_deg()) * kDegToRad;
  const double c = std::cos(turn_rad);
  const double s = std::sin(turn_rad);
  const std::string label = o.label();
  for (world::Object& part : *w.mutable_objects()) {
    if (part.part_of() != label || part.label() == label) continue;
    const double dx = part.position().x_m() - from.x_m();
    const double dy = part.position().y_m() - from.y_m();
    world::Vec3& q = *part.mutable_position();
    q.set_x_m(to.x_m() + c * dx - s * dy);
    q.set_y_m(to.y_m() + s * dx + c * dy);
    q.set_z_m(part.position().z_m() + (to.z_m() - from.z_m()));
    part.set_yaw_deg(part.yaw_deg() + (p.yaw_deg() - o.yaw_deg()));
  }
  *o.mutable_position() = to;
  o.set_yaw_deg(p.yaw_deg());
}

}  // namespace

base::Expected<world::World> parseWorld(std::string_view text, const std::string& source) {
  world::World w;
  if (std::string error = parseText(text, source, &w); !error.empty()) {
    return base::Error{std::move(error)};
  }
  if (const std::string problem = validate(w); !problem.empty()) {
    return base::Error{source + ": " + problem};
  }
  return w;
}

base::Expected<world::World> loadWorld(const std::string& path) {
  const auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  return parseWorld(text.value(), path);
}

base::Expected<world::Config> parseConfig(std::string_view text, const std::string& source) {
  world::Config c;
  if (std::string error = parseText(text, source, &c); !error.empty()) {
    return base::Error{std::move(error)};
  }
  if (!validName(c.name())) {
    return base::Error{source + ": name \"" + c.name() + "\": not a name of [a-z0-9_-]"};
  }
  if (c.base().empty()) return base::Error{source + ": base: the world file is missing"};
  for (int i = 0; i < c.placements_size(); ++i) {
    if (c.placements(i).object().empty()) {
      return base::Error{source + ": " + at("placements", i) + ": object is missing"};
    }
  }
  return c;
}

base::Expected<world::World> applyConfig(world::World base, const world::Config& config,
                                         const std::string& source) {
  std::map<std::string, int> index;
  for (int i = 0; i < base.objects_size(); ++i)
    index.emplace(base.objects(i).label(), i);
  std::map<std::string, int> placed;
  for (int i = 0; i < config.placements_size(); ++i) {
    const world::Placement& p = config.placements(i);
    const std::string field = source + ": " + at("placements", i);
    const auto object = index.find(p.object());
    if (object == index.end()) {
      return base::Error{field + ": object \"" + p.object() + "\" is not in the base world"};
    }
    if (const auto [it, fresh] = placed.emplace(p.object(), i); !fresh) {
      return base::Error{field + ": object \"" + p.object() + "\" is placed already by " +
                         at("placements", it->second)};
    }
    Check check;
    check.vec(field + ".position", p.position());
    check.finite(field + ".yaw_deg", p.yaw_deg());
    if (check.failed()) return base::Error{check.message()};
    place(base, object->second, p);
  }
  if (config.has_start()) *base.mutable_start() = config.start();
  base.set_name(config.name());
  if (const std::string problem = validate(base); !problem.empty()) {
    return base::Error{source + ": with its placements, " + problem};
  }
  return base;
}

namespace {

// loadConfig() of text already read from `path`.
base::Expected<world::World> configFromText(std::string_view text, const std::string& path) {
  const auto config = parseConfig(text, path);
  if (!config) return base::Error{config.error()};
  const std::filesystem::path base =
      (std::filesystem::path(path).parent_path() / config.value().base()).lexically_normal();
  auto world = loadWorld(base.string());
  if (!world) {
    return base::Error{path + ": base \"" + config.value().base() + "\": " + world.error()};
  }
  return applyConfig(std::move(world).value(), config.value(), path);
}

}  // namespace

base::Expected<world::World> loadConfig(const std::string& path) {
  const auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  return configFromText(text.value(), path);
}

base::Expected<world::World> loadWorldOrConfig(const std::string& path) {
  const auto text = base::readFile(path);
  if (!text) return base::Error{text.error()};
  // A config names its base at the top level; a world has no such field.
  std::string_view rest = text.value();
  while (!rest.empty()) {
    const size_t end = rest.find('\n');
    const std::string_view line = rest.substr(0, end);
    if (line.starts_with("base:") || line.starts_with("base :")) {
      return configFromText(text.value(), path);
    }
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return parseWorld(text.value(), path);
}

WorldModel toWorldModel(const world::World& w) {
  WorldModel model;
  model.colors.assign(w.colors().begin(), w.colors().end());
  model.bounds = {w.field().x_min_m(), w.field().x_max_m(), w.field().y_min_m(),
                  w.field().y_max_m()};
  const auto index = [&](const std::string& color) {
    for (size_t i = 0; i < model.colors.size(); ++i) {
      if (model.colors[i] == color) return static_cast<ColorIndex>(i);
    }
    return ColorIndex{-1};
  };
  for (const world::Object& o : w.objects()) {
    if (o.not_a_candidate() && o.geometry() != world::PLANE) continue;
    CandidateRegion r;
    r.object = o.label();
    r.color = index(o.color());
    r.x_m = o.position().x_m();
    r.y_m = o.position().y_m();
    r.z_m = o.position().z_m();
    r.width_m = o.width_m();
    r.height_m = o.height_m();
    r.on_floor = o.geometry() == world::PLANE;
    r.depth_m = o.geometry() == world::BOX ? o.depth_m() : r.on_floor ? 0.0 : o.width_m();
    r.yaw_rad = o.yaw_deg() * kDegToRad;
    r.face = o.geometry() == world::BOX && o.width_m() >= kFaceAspect * o.depth_m();
    r.elongated_box =
        o.geometry() == world::BOX && !r.face &&
        std::max(o.width_m(), o.depth_m()) >= kElongatedAspect * std::min(o.width_m(), o.depth_m());
    for (const std::string& need : o.needs())
      r.needs.push_back(index(need));
    (o.not_a_candidate() ? model.markings : model.regions).push_back(std::move(r));
  }
  return model;
}

hal::Pose2D startPose(const world::World& w) {
  return {w.start().x_m(), w.start().y_m(), w.start().theta_deg() * kDegToRad};
}

hal::CameraIntrinsics cameraIntrinsics(const world::World& w) {
  hal::CameraIntrinsics c;  // ERS-7 defaults
  const world::Camera& f = w.camera();
  if (f.width_px() > 0) c.width_px = f.width_px();
  if (f.height_px() > 0) c.height_px = f.height_px();
  if (f.fov_horizontal_deg() > 0) c.fov_horizontal_rad = f.fov_horizontal_deg() * kDegToRad;
  if (f.fov_vertical_deg() > 0) c.fov_vertical_rad = f.fov_vertical_deg() * kDegToRad;
  if (f.frame_rate_hz() > 0) c.frame_rate_hz = f.frame_rate_hz();
  return c;
}

double cameraHeight(const world::World& w) {
  return w.camera().height_m() > 0 ? w.camera().height_m() : 0.18;
}

double horizonHeight(const world::World& w) {
  return w.horizon_m() > 0 ? w.horizon_m() : kDefaultHorizon_m;
}

hal::OmniIntrinsics omniIntrinsics(const world::World& w) {
  hal::OmniIntrinsics c;
  const world::OmniRig& f = w.wheeled().omni();
  if (f.width_px() > 0) c.width_px = f.width_px();
  if (f.height_px() > 0) c.height_px = f.height_px();
  c.center_x_px = f.center_x_px() > 0 ? f.center_x_px() : c.width_px / 2.0;
  c.center_y_px = f.center_y_px() > 0 ? f.center_y_px() : c.height_px / 2.0;
  if (f.horizon_radius_px() > 0) c.horizon_radius_px = f.horizon_radius_px();
  if (f.rim_radius_px() > 0) c.rim_radius_px = f.rim_radius_px();
  if (f.body_mask_radius_px() > 0) c.body_mask_radius_px = f.body_mask_radius_px();
  if (f.viewpoint_height_m() > 0) c.viewpoint_height_m = f.viewpoint_height_m();
  if (f.frame_rate_hz() > 0) c.frame_rate_hz = f.frame_rate_hz();
  return c;
}

hal::Pose2D laserMount(const world::World& w) {
  return {w.wheeled().laser().mount_x_m(), 0.0, 0.0};
}

}  // namespace autochroma::planning
