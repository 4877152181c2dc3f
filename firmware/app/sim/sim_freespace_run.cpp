#include "app/sim/sim_freespace_run.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

#include "freespace/laser_labeler.hpp"
#include "hil/hil_robot.hpp"
#include "linux/driver_configs.hpp"
#include "sim/wheeled_robot_hal.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {
namespace {

// The route's operator as the machine sees it: it can start over, and it
// says how long the drive is so frames can be spaced along it.
class SimOperator final : public free_space::Operator {
 public:
  SimOperator(const world::World& world, const sim::WheeledParams& params,
              const sim::WheeledRobot& robot)
      : robot_(robot),
        speed_mps_(world.wheeled().route_speed_mps() > 0 ? world.wheeled().route_speed_mps()
                                                         : 0.35),
        turn_radps_(params.max_turn_radps),
        route_(sim::routeOperator(world, params)) {
    forward_.push_back({world.start().x_m(), world.start().y_m(), 0.0});
    for (const auto& p : world.wheeled().route()) {
      length_ += std::hypot(p.x_m() - forward_.back().x_m, p.y_m() - forward_.back().y_m);
      forward_.push_back({p.x_m(), p.y_m(), 0.0});
    }
  }
  void restart(bool reversed) override {
    std::vector<hal::Pose2D> way(forward_.begin() + 1, forward_.end());
    if (reversed) way.assign(forward_.rbegin() + 1, forward_.rend());
    route_ = sim::RouteOperator(way, speed_mps_, turn_radps_);
  }
  hal::WalkCommand command() override { return route_.command(robot_.truePose()); }
  bool finished() const override { return route_.done(); }
  double routeLength() const override { return length_; }

 private:
  const sim::WheeledRobot& robot_;
  double speed_mps_;
  double turn_radps_;
  std::vector<hal::Pose2D> forward_;  // start, then the route's waypoints
  sim::RouteOperator route_;
  double length_ = 0.0;
};

}  // namespace

base::Expected<FreeSpaceRun> runFreeSpace(const world::World& world,
                                          const FreeSpaceRunOptions& options,
                                          const robot::Robot* hil) {
  if (!world.has_wheeled())
    return base::Error{world.name() + ": no `wheeled` section: not a free-space world"};
  if (world.wheeled().route_size() == 0)
    return base::Error{world.name() + ": wheeled.route is empty: the robot has nowhere to drive"};
  auto built = sim::WheeledRobotHal::build(world, {planning::omniIntrinsics(world), options.seed});
  if (!built) return base::Error{built.error()};
  sim::WheeledRobotHal& robot = *built.value();
  SimOperator op(world, robot.wheeledParams(), robot.robot());

  FreeSpaceRunOptions with_truth = options;
  with_truth.truth = [&robot](cv::Mat& truth) {
    const sim::OmniView& view = robot.omni().lastView();
    truth.create(view.frame.height_px, view.frame.width_px, CV_8UC1);
    for (size_t i = 0; i < view.truth.size(); ++i) {
      const auto c = static_cast<sim::OmniClass>(view.truth[i]);
      truth.data[i] = c == sim::OmniClass::kFloor      ? freespace::kFree
                      : c == sim::OmniClass::kObstacle ? freespace::kObstacle
                                                       : freespace::kUnknown;
    }
  };
  with_truth.true_pose = [&robot] { return robot.robot().truePose(); };
  std::unique_ptr<hal::hil::HilRobot> in_loop;
  if (hil != nullptr) {
    if (!hil->has_range_sensor())
      return base::Error{"freespace --robot: " + hil->name() +
                         " has no range_sensor to label with"};
    if (!hil->joints().dynamixel().has_base())
      return base::Error{"freespace --robot: " + hil->name() +
                         " has no joints.dynamixel.base to drive"};
    hal::hil::HilBody body{robot, robot.locomotion(), [&robot] { return robot.robot().truePose(); },
                           robot.scene(), options.seed};
    auto built_hil = hal::hil::HilRobot::build(body, *hil);
    if (!built_hil) return base::Error{built_hil.error()};
    in_loop = std::move(built_hil).value();
  }
  // The scan's angles are in the robot's frame already (its mount's yaw
  // included): only the mount's position moves the labels' origin.
  hal::Pose2D laser_mount{robot.laserParams().mount_x_m, 0.0, 0.0};
  if (hil != nullptr) {
    laser_mount = hal::linux_robot::mountPose(hil->range_sensor().mount());
    laser_mount.theta_rad = 0.0;
  }
  hal::RobotHal& firmware_robot = in_loop ? static_cast<hal::RobotHal&>(*in_loop) : robot;
  auto run = runFreeSpace(firmware_robot, op, laser_mount, with_truth);
  if (!run) return run;
  if (in_loop) std::printf("%s\n", in_loop->summary().c_str());
  run.value().world = world.name();
  run.value().stalled_s = robot.stalledSeconds();
  run.value().last_omni = robot.omni().lastView().frame;
  return run;
}

}  // namespace autochroma::app
