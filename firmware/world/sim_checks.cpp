#include "world/sim_checks.hpp"

#include <cmath>
#include <map>

#include "world/camera_checks.hpp"
#include "world/geometry.hpp"
#include "world/lighting_checks.hpp"

namespace autochroma::planning::detail {
namespace {

constexpr int kMaxPaletteColours = 16;  // sim::kMaxPalette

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

}  // namespace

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
  checkCameraDefects(w, check);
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
  checkLightingSchedule(w, check);
}

}  // namespace autochroma::planning::detail
