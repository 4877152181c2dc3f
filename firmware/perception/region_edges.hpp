// A region's box as continuous image edges, and the shape tests every
// detector shares (object_detector.cpp and its beacon, goal and ball files).
#pragma once

#include <numbers>

#include "planning/world_model.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception::detail {

// An object whose foot is this low stands on the floor.
inline constexpr double kOnFloorM = 0.01;

inline double fill(const vision::Region& r) {
  return static_cast<double>(r.area_px) / (static_cast<double>(r.width()) * r.height());
}

// Continuous edges of a region's box: pixel i spans [i, i + 1).
inline double left(const vision::Region& r) {
  return r.x_min;
}
inline double right(const vision::Region& r) {
  return r.x_max + 1.0;
}
inline double top(const vision::Region& r) {
  return r.y_min;
}
inline double bottom(const vision::Region& r) {
  return r.y_max + 1.0;
}

// A seen size within `tolerance` times the expected one, either way.
inline bool within(double seen, double expected, double tolerance) {
  return seen <= expected * tolerance && seen * tolerance >= expected;
}

inline vision::Label label(planning::ColorIndex c) {
  return static_cast<vision::Label>(c);
}

}  // namespace autochroma::perception::detail
