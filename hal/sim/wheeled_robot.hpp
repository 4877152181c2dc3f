// The simulated wheeled robot of seed 001: a P2DX-like two-wheeled base
// (hal::Locomotion) that carries the omnidirectional camera and the laser.
//
// Differential drive: the command's forward speed and turn rate become the
// two wheels' speeds (vy is ignored: the base is non-holonomic). Each wheel
// loses a random share of its travel to slippage (mean `slippage`), so the
// body drifts off the arc the encoders report; the encoders add their own
// noise, growing with the square root of the distance. A move that would
// bring the body's disc into a solid or a room wall is not made: the body
// stops (it may still turn on the spot), the wheels spin, the odometry keeps
// counting, and status() says kStalled. Each such contact is counted (a
// collision, for the report) and felt by the bumper ring (SimBumper).
//
// There is no head: the head calls do nothing and its limits are all zero.
// Deterministic: one seeded generator drives the slippage and the encoders.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "base/random.hpp"
#include "hal/bump_sensor.hpp"
#include "hal/joints.hpp"
#include "hal/pose.hpp"
#include "sim/scene.hpp"
#include "world.pb.h"

namespace autochroma::sim {

struct WheeledParams {
  double max_speed_mps = 0.5;
  double max_turn_radps = 1.5708;  // 90 degrees/s
  double odometry_noise = 0.0;     // encoder sigma (m) after 1 m of a wheel's travel
  double slippage = 0.0;           // mean share of each wheel's travel lost, 0..1
  double track_m = 0.33;           // between the wheels (P2DX)
  double body_radius_m = 0.25;     // the collision disc, and the top plate the camera sees
  double body_height_m = 0.25;     // the top plate's height
};

// From a world's `wheeled` section, with the defaults where it leaves 0.
WheeledParams wheeledParams(const world::World& world);

class WheeledRobot final : public hal::Locomotion {
 public:
  WheeledRobot(const Scene& scene, const WheeledParams& params, const hal::Pose2D& start,
               uint64_t seed);

  // hal::Locomotion. No head.
  hal::HeadLimits headLimits() const override { return {0, 0, 0, 0}; }
  hal::HeadAngles head() const override { return {}; }
  void setHead(const hal::HeadAngles& /*angles*/) override {}
  void walk(const hal::WalkCommand& command) override { command_ = command; }
  hal::Odometry readOdometry() override;
  hal::JointStatus status() const override { return status_; }
  void stop() override { command_ = {}; }

  // Moves the world on by dt (in steps of at most 20 ms).
  void advance(double dt_s);
  // Puts the robot somewhere else without telling it; clears the odometry.
  void teleport(const hal::Pose2D& pose);
  // A fault freezes the wheels and reports kFault (fault injection).
  void setFault(bool fault) { fault_ = fault; }

  const hal::Pose2D& truePose() const { return pose_; }
  const WheeledParams& params() const { return params_; }
  bool stalled() const { return stalled_; }
  // How far the body's edge is from the nearest solid or room wall (negative:
  // overlapping), at (x, y).
  double clearance(double x_m, double y_m) const;
  // The nearest point of any solid or room wall to (x, y), on its footprint.
  void nearestObstaclePoint(double x_m, double y_m, double& px_m, double& py_m) const;

  // Contacts: a contact begins when a move is refused after an advance()
  // whose moves all went through, so pushing on against a wall is one.
  uint32_t contacts() const { return contacts_; }
  bool inContact() const { return in_contact_; }
  // Where the last contact touched, robot frame (0 ahead, + left).
  double contactBearing() const { return contact_bearing_rad_; }

 private:
  void step(double dt_s, double v, double w);

  std::vector<Solid> obstacles_;  // the solids the body can touch
  float room_x_min_, room_x_max_, room_y_min_, room_y_max_;
  WheeledParams params_;
  base::Random rng_;
  hal::Pose2D pose_;
  hal::Pose2D odometry_;  // since the last read, in the frame at that read
  hal::WalkCommand command_;
  hal::JointStatus status_ = hal::JointStatus::kOk;
  bool stalled_ = false;
  bool fault_ = false;
  bool in_contact_ = false;
  uint32_t contacts_ = 0;
  double contact_bearing_rad_ = 0.0;
};

// The bumper ring of a WheeledRobot: pressed when the body touched something
// since the last read (a contact latches until read), with the bearing of the
// contact. It knows no more than a real bumper would.
class SimBumper final : public hal::BumpSensor {
 public:
  explicit SimBumper(const WheeledRobot& robot) : robot_(robot) {}
  hal::BumpReading read() override;
  // Called after each advance() (WheeledRobotHal does), to latch contacts.
  void latch();

 private:
  const WheeledRobot& robot_;
  uint32_t read_contacts_ = 0;
  bool latched_ = false;
  double bearing_rad_ = 0.0;
};

// The simulated operator: drives through a route's waypoints in order by
// turning toward the next one and driving at a cruising speed, slowing for
// sharp turns. It reads the true pose (the operator watches the robot).
class RouteOperator {
 public:
  RouteOperator(std::vector<hal::Pose2D> waypoints, double speed_mps, double turn_radps,
                double tolerance_m = 0.15);

  // The command for the robot at `pose`; zero once the route is done.
  hal::WalkCommand command(const hal::Pose2D& pose);
  bool done() const { return next_ >= waypoints_.size(); }
  size_t next() const { return next_; }

 private:
  std::vector<hal::Pose2D> waypoints_;
  double speed_mps_;
  double turn_radps_;
  double tolerance_m_;
  size_t next_ = 0;
};

// The operator of a world's `wheeled.route`, at its route_speed_mps.
RouteOperator routeOperator(const world::World& world, const WheeledParams& params);

}  // namespace autochroma::sim
