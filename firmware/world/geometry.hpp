// The world's geometry as the checks see it (internal to firmware/world): the
// field and room bounds, and each object's footprint on the floor and its
// vertical extent.
#pragma once

#include <numbers>

#include "world.pb.h"

namespace autochroma::planning::detail {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kEps = 1e-9;

struct Bounds {
  double x_min, x_max, y_min, y_max;
  bool contains(double x, double y) const {
    return x >= x_min - kEps && x <= x_max + kEps && y >= y_min - kEps && y <= y_max + kEps;
  }
};

Bounds fieldBounds(const world::World& w);
// sim.room_bounds, or the field grown by 1 m.
Bounds roomBounds(const world::World& w);
// sim.room_height_m, or 2.5 m.
double roomHeight(const world::World& w);

// Half sizes of an object's footprint along its local x and y, or its radius
// (round footprints) in both.
struct Footprint {
  bool round = false;
  double half_x = 0.0;
  double half_y = 0.0;
};

Footprint footprint(const world::Object& o);
// Heights of the object's lowest and highest points (0 for a PLANE).
double bottom(const world::Object& o);
double top(const world::Object& o);
// The footprint's axis-aligned extent in the world.
Bounds extent(const world::Object& o);
// (x, y) strictly inside the footprint.
bool inside(const world::Object& o, double x, double y);
// Distance from (x, y) to an object's footprint (0 inside).
double footprintDistance(const world::Object& o, double x, double y);
// The first object (not a PLANE, reaching below `height`) within `radius` of
// any point of the segment a-b, or -1.
int obstacleNear(const world::World& w, double ax, double ay, double bx, double by, double radius,
                 double height);

}  // namespace autochroma::planning::detail
