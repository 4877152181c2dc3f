// Lighting that changes over time (issue 27): a world's sim.lighting_schedule
// (proto/world.proto, LightingEvent) evaluated at a time of the simulator's
// clock, in seconds since the run began.
//
// Each light is a track: every lamp of sim.lights, the ambient light, and the
// illuminant's three channels. An event sets its targets' tracks (an
// ALL_LIGHT event every lamp's and the ambient's; an event with an
// illuminant_gain the colour's too) moving from the value in force at at_s
// to its factor: at once, or linearly over ramp_s. Before a track's first
// event its factor is 1, the world as written. Pure functions of the world
// and the time: the simulated robots relight their renderer from them every
// frame, and the lab's experiments build the world "under the light in force
// at t" with lightingAt to make its ground-truth map and score test views.
//
// The world is a checked one (firmware/world: sim.lighting_schedule's
// checks); a lamp index out of range is ignored here rather than trusted.
#pragma once

#include <array>
#include <optional>
#include <vector>

#include "sim/lighting_state.hpp"
#include "world.pb.h"

namespace autochroma::sim {

// A world's schedule, sorted into tracks once, evaluated as often as needed.
class LightingSchedule {
 public:
  LightingSchedule() = default;
  explicit LightingSchedule(const world::World& world);

  bool empty() const { return empty_; }
  // The factors in force at t_s (every lamp of the world, in order).
  LightingState at(double t_s) const;

  // The same in double precision, for lightingAt.
  struct Factors {
    std::vector<double> lamps;
    double ambient = 1.0;
    std::array<double, 3> illuminant{1.0, 1.0, 1.0};
  };
  Factors factorsAt(double t_s) const;

 private:
  // From at_s on, the track moves from the value in force then to `to`.
  struct Change {
    double at_s = 0.0;
    double ramp_s = 0.0;
    double to = 1.0;
  };
  using Track = std::vector<Change>;  // in the order the changes apply
  static double valueAt(const Track& track, double t_s);

  std::vector<Track> lamps_;
  Track ambient_;
  std::array<Track, 3> illuminant_;
  bool empty_ = true;
};

// The factors of `world`'s schedule at t_s (LightingSchedule(world).at(t_s)).
LightingState lightingStateAt(const world::World& world, double t_s);

// `world` under the light in force at t_s, with no schedule: each lamp's
// intensity, the ambient light and illuminant_gain are the world's times the
// factors then. A renderer built from it draws what a renderer of `world`
// relit with lightingStateAt(world, t_s) draws, within float rounding. Where
// every factor is 1 the values are the world's, bit for bit.
world::World lightingAt(const world::World& world, double t_s);

// The earliest at_s of the schedule; none for an empty one.
std::optional<double> scheduleStart(const world::World& world);

// `world` with every event offset_s later (earlier if negative). The
// result is not re-checked: an event moved before 0 is in force from the
// start of the run (and refused if the world is loaded from a file).
world::World withScheduleShifted(const world::World& world, double offset_s);

// `world` with its schedule shifted so that the earliest event is at
// start_s, the others keeping their distance from it: an experiment puts a
// world file's change at "learning's end + X s", however long learning took.
// A world without a schedule is returned as it is.
world::World withScheduleStartingAt(const world::World& world, double start_s);

}  // namespace autochroma::sim
