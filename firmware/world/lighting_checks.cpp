#include "world/lighting_checks.hpp"

#include <string>
#include <vector>

namespace autochroma::planning::detail {
namespace {

// Factors on the world's own light: 0 is off; 10 matches illuminant_gain's
// range, far beyond any lamp a room is made for.
constexpr double kMaxFactor = 10.0;

void checkChannels(const std::string& field, const world::ChannelFactors& f, Check& check) {
  if (f.has_r()) check.inRange(field + ".r", f.r(), 0, kMaxFactor);
  if (f.has_g()) check.inRange(field + ".g", f.g(), 0, kMaxFactor);
  if (f.has_b()) check.inRange(field + ".b", f.b(), 0, kMaxFactor);
}

// Each light's last event so far, to refuse one listed before it in time:
// evaluation does not need the order, people reading the schedule do.
struct Latest {
  int event = -1;
  double at_s = 0.0;
};

void inOrder(const std::string& light, Latest& latest, int i, double at_s, Check& check) {
  if (check.failed()) return;
  if (latest.event >= 0 && at_s < latest.at_s) {
    return check.fail(at("sim.lighting_schedule", i) + ".at_s: " + fmt(at_s) + " s is before " +
                      at("sim.lighting_schedule", latest.event) + " (" + fmt(latest.at_s) +
                      " s) for " + light + "; list each light's events in time order");
  }
  latest = {i, at_s};
}

}  // namespace

void checkLightingSchedule(const world::World& w, Check& check) {
  const world::Sim& s = w.sim();
  std::vector<Latest> lamps(static_cast<size_t>(s.lights_size()));
  Latest ambient;
  Latest colour;
  for (int i = 0; i < s.lighting_schedule_size() && !check.failed(); ++i) {
    const world::LightingEvent& e = s.lighting_schedule(i);
    const std::string field = at("sim.lighting_schedule", i);
    check.atLeast(field + ".at_s", e.at_s(), 0);
    check.atLeast(field + ".ramp_s", e.ramp_s(), 0);
    if (e.has_factor()) check.inRange(field + ".factor", e.factor(), 0, kMaxFactor);
    checkChannels(field + ".illuminant_gain", e.illuminant_gain(), check);
    if (check.failed()) return;
    if (!world::LightingTarget_IsValid(e.target())) {
      return check.fail(field + ".target: " + std::to_string(e.target()) + " is unknown");
    }
    const bool has_target = e.target() != world::LIGHTING_TARGET_UNSPECIFIED;
    if (e.has_factor() && !has_target) {
      return check.fail(field +
                        ".target: a factor needs a target (LAMP, ALL_LAMPS, AMBIENT, ALL_LIGHT)");
    }
    if (has_target && !e.has_factor()) {
      return check.fail(field +
                        ".factor: missing; the target's intensity needs one (1 is the "
                        "world's own)");
    }
    if (!e.has_factor() && !e.has_illuminant_gain()) {
      return check.fail(field +
                        ": changes nothing; give a target and a factor, or an "
                        "illuminant_gain");
    }
    if (e.target() == world::LAMP && (e.lamp() < 0 || e.lamp() >= s.lights_size())) {
      return check.fail(field + ".lamp: " + std::to_string(e.lamp()) +
                        " is not a lamp (sim.lights has " + std::to_string(s.lights_size()) + ")");
    }
    if (e.target() != world::LAMP && e.lamp() != 0) {
      return check.fail(field + ".lamp: only a LAMP target names a lamp");
    }
    if (e.target() == world::LAMP) {
      inOrder(at("sim.lights", e.lamp()), lamps[static_cast<size_t>(e.lamp())], i, e.at_s(), check);
    }
    if (e.target() == world::ALL_LAMPS || e.target() == world::ALL_LIGHT) {
      for (int l = 0; l < s.lights_size(); ++l)
        inOrder(at("sim.lights", l), lamps[static_cast<size_t>(l)], i, e.at_s(), check);
    }
    if (e.target() == world::AMBIENT || e.target() == world::ALL_LIGHT) {
      inOrder("sim.ambient", ambient, i, e.at_s(), check);
    }
    if (e.has_illuminant_gain()) inOrder("sim.illuminant_gain", colour, i, e.at_s(), check);
  }
}

}  // namespace autochroma::planning::detail
