// Planar poses and motion in SI units: metres, radians, seconds.
#pragma once

#include <cmath>
#include <numbers>

namespace autochroma::hal {

struct Pose2D {
  double x_m = 0.0;
  double y_m = 0.0;
  double theta_rad = 0.0;  // heading, counter-clockwise from +x
};

// A displacement in the robot's frame at the start of the motion.
struct Odometry {
  double dx_m = 0.0;  // forward
  double dy_m = 0.0;  // left
  double dtheta_rad = 0.0;
};

inline double wrapAngle(double a) {
  a = std::fmod(a + std::numbers::pi, 2.0 * std::numbers::pi);
  if (a < 0) a += 2.0 * std::numbers::pi;
  return a - std::numbers::pi;
}

// `pose` moved by `odometry` expressed in the pose's own frame.
inline Pose2D compose(const Pose2D& pose, const Odometry& odometry) {
  const double c = std::cos(pose.theta_rad);
  const double s = std::sin(pose.theta_rad);
  return Pose2D{pose.x_m + c * odometry.dx_m - s * odometry.dy_m,
                pose.y_m + s * odometry.dx_m + c * odometry.dy_m,
                wrapAngle(pose.theta_rad + odometry.dtheta_rad)};
}

}  // namespace autochroma::hal
