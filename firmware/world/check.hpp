// The world checks' vocabulary (internal to firmware/world): a collector that
// keeps the first problem, and the field names errors are written with
// ("objects[3] \"ball\"", "sim.lights[2]").
#pragma once

#include <cmath>
#include <string>

#include "world.pb.h"

namespace autochroma::planning::detail {

// Shortest text that reads back as `v` ("0.6", "1e-09"), or "?".
std::string fmt(double v);
// "field[i]".
std::string at(const std::string& field, int i);
// A colour or config name: 1 to 63 of [a-z0-9_-].
bool validName(const std::string& s);
// "objects[i] \"label\"".
std::string objectName(int i, const world::Object& o);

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

}  // namespace autochroma::planning::detail
