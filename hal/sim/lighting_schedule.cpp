#include "sim/lighting_schedule.hpp"

#include <algorithm>
#include <cstddef>

namespace autochroma::sim {
namespace {

double channel(const world::ChannelFactors& f, size_t c) {
  switch (c) {
    case 0:
      return f.has_r() ? f.r() : 1.0;
    case 1:
      return f.has_g() ? f.g() : 1.0;
    default:
      return f.has_b() ? f.b() : 1.0;
  }
}

}  // namespace

LightingSchedule::LightingSchedule(const world::World& world) {
  const world::Sim& sim = world.sim();
  lamps_.resize(static_cast<size_t>(sim.lights_size()));
  for (const world::LightingEvent& e : sim.lighting_schedule()) {
    const double ramp = std::max(0.0, e.ramp_s());
    if (e.has_factor()) {
      const Change change{e.at_s(), ramp, e.factor()};
      const bool all_lamps = e.target() == world::ALL_LAMPS || e.target() == world::ALL_LIGHT;
      if (all_lamps) {
        for (Track& lamp : lamps_)
          lamp.push_back(change);
      }
      if (e.target() == world::LAMP && e.lamp() >= 0 && e.lamp() < sim.lights_size()) {
        lamps_[static_cast<size_t>(e.lamp())].push_back(change);
      }
      if (e.target() == world::AMBIENT || e.target() == world::ALL_LIGHT) {
        ambient_.push_back(change);
      }
      empty_ = false;
    }
    if (e.has_illuminant_gain()) {
      for (size_t c = 0; c < 3; ++c)
        illuminant_[c].push_back({e.at_s(), ramp, channel(e.illuminant_gain(), c)});
      empty_ = false;
    }
  }
  // A checked world lists each light's changes in time order already; a
  // stable sort keeps the file's order among equal times either way.
  const auto by_time = [](const Change& a, const Change& b) { return a.at_s < b.at_s; };
  for (Track& lamp : lamps_)
    std::stable_sort(lamp.begin(), lamp.end(), by_time);
  std::stable_sort(ambient_.begin(), ambient_.end(), by_time);
  for (Track& c : illuminant_)
    std::stable_sort(c.begin(), c.end(), by_time);
}

double LightingSchedule::valueAt(const Track& track, double t_s) {
  // Where a change has got to at t, starting from `from` at its at_s.
  const auto along = [](const Change& c, double from, double t) {
    if (!(c.ramp_s > 0) || t >= c.at_s + c.ramp_s) return c.to;
    return from + (c.to - from) * ((t - c.at_s) / c.ramp_s);
  };
  // The value in force at each change is where the one before had got to.
  double from = 1.0;
  const Change* current = nullptr;
  for (const Change& c : track) {
    if (c.at_s > t_s) break;
    if (current != nullptr) from = along(*current, from, c.at_s);
    current = &c;
  }
  return current == nullptr ? 1.0 : along(*current, from, t_s);
}

LightingSchedule::Factors LightingSchedule::factorsAt(double t_s) const {
  Factors f;
  f.lamps.reserve(lamps_.size());
  for (const Track& lamp : lamps_)
    f.lamps.push_back(valueAt(lamp, t_s));
  f.ambient = valueAt(ambient_, t_s);
  for (size_t c = 0; c < 3; ++c)
    f.illuminant[c] = valueAt(illuminant_[c], t_s);
  return f;
}

LightingState LightingSchedule::at(double t_s) const {
  const Factors f = factorsAt(t_s);
  LightingState s;
  s.lamps.reserve(f.lamps.size());
  for (double v : f.lamps)
    s.lamps.push_back(static_cast<float>(v));
  s.ambient = static_cast<float>(f.ambient);
  for (size_t c = 0; c < 3; ++c)
    s.illuminant[c] = static_cast<float>(f.illuminant[c]);
  return s;
}

LightingState lightingStateAt(const world::World& world, double t_s) {
  return LightingSchedule(world).at(t_s);
}

world::World lightingAt(const world::World& world, double t_s) {
  const LightingSchedule::Factors f = LightingSchedule(world).factorsAt(t_s);
  world::World out = world;
  world::Sim& sim = *out.mutable_sim();
  sim.clear_lighting_schedule();
  for (int i = 0; i < sim.lights_size(); ++i) {
    const double factor = f.lamps[static_cast<size_t>(i)];
    if (factor != 1.0) sim.mutable_lights(i)->set_intensity(sim.lights(i).intensity() * factor);
  }
  if (f.ambient != 1.0) sim.set_ambient(sim.ambient() * f.ambient);
  // Only the channels that changed are written, so that a world under its
  // own light keeps an absent illuminant_gain absent.
  world::ChannelFactors& gain = *sim.mutable_illuminant_gain();
  if (f.illuminant[0] != 1.0) gain.set_r(channel(gain, 0) * f.illuminant[0]);
  if (f.illuminant[1] != 1.0) gain.set_g(channel(gain, 1) * f.illuminant[1]);
  if (f.illuminant[2] != 1.0) gain.set_b(channel(gain, 2) * f.illuminant[2]);
  if (!world.sim().has_illuminant_gain() && !gain.has_r() && !gain.has_g() && !gain.has_b()) {
    sim.clear_illuminant_gain();
  }
  return out;
}

std::optional<double> scheduleStart(const world::World& world) {
  std::optional<double> start;
  for (const world::LightingEvent& e : world.sim().lighting_schedule())
    start = start ? std::min(*start, e.at_s()) : e.at_s();
  return start;
}

world::World withScheduleShifted(const world::World& world, double offset_s) {
  world::World out = world;
  for (world::LightingEvent& e : *out.mutable_sim()->mutable_lighting_schedule())
    e.set_at_s(e.at_s() + offset_s);
  return out;
}

world::World withScheduleStartingAt(const world::World& world, double start_s) {
  const std::optional<double> start = scheduleStart(world);
  return start ? withScheduleShifted(world, start_s - *start) : world;
}

}  // namespace autochroma::sim
