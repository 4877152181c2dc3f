#include "app/sim/sim_freespace_drive.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "sim/wheeled_robot_hal.hpp"
#include "world/world_file.hpp"

namespace autochroma::app {

base::Expected<std::vector<MazeRoute>> mazeRoutes(const world::World& world, int legs) {
  if (!world.has_wheeled() || world.wheeled().route_size() == 0)
    return base::Error{world.name() + ": wheeled.route is empty: there is no route to drive"};
  std::vector<hal::Pose2D> points{{world.start().x_m(), world.start().y_m(), 0.0}};
  for (const auto& p : world.wheeled().route())
    points.push_back({p.x_m(), p.y_m(), 0.0});
  const int total_legs = static_cast<int>(points.size()) - 1;
  legs = std::max(1, legs);
  const int count = std::max(1, total_legs / legs);
  std::vector<MazeRoute> routes;
  for (int k = 0; k < count; ++k) {
    const int first = k * legs;
    const int last = k + 1 == count ? total_legs : first + legs;
    MazeRoute r;
    r.index = k;
    const hal::Pose2D& a = points[static_cast<size_t>(first)];
    const hal::Pose2D& b = points[static_cast<size_t>(first) + 1];
    r.start = {a.x_m, a.y_m, std::atan2(b.y_m - a.y_m, b.x_m - a.x_m)};
    for (int i = first + 1; i <= last; ++i) {
      const hal::Pose2D& p = points[static_cast<size_t>(i)];
      const hal::Pose2D& q = points[static_cast<size_t>(i) - 1];
      r.waypoints.push_back(p);
      r.length_m += std::hypot(p.x_m - q.x_m, p.y_m - q.y_m);
    }
    routes.push_back(std::move(r));
  }
  return routes;
}

std::vector<hal::Pose2D> inRobotFrame(const hal::Pose2D& start,
                                      const std::vector<hal::Pose2D>& waypoints) {
  const double c = std::cos(start.theta_rad);
  const double s = std::sin(start.theta_rad);
  std::vector<hal::Pose2D> out;
  for (const hal::Pose2D& w : waypoints) {
    const double dx = w.x_m - start.x_m;
    const double dy = w.y_m - start.y_m;
    out.push_back(
        {c * dx + s * dy, -s * dx + c * dy, hal::wrapAngle(w.theta_rad - start.theta_rad)});
  }
  return out;
}

base::Expected<DriveTrial> runDriveTrial(const world::World& world, const DriveTrialSpec& spec) {
  sim::WheeledRobotSetup setup{planning::omniIntrinsics(world), spec.seed};
  setup.laser = spec.sensing == freespace::drive::Sensing::kLaser;
  setup.start = spec.route.start;
  auto built = sim::WheeledRobotHal::build(world, setup);
  if (!built) return base::Error{built.error()};
  sim::WheeledRobotHal& robot = *built.value();

  DriveTrial trial;
  trial.world = world.name();
  trial.sensing = spec.sensing;
  trial.seed = spec.seed;
  trial.route = spec.route.index;
  trial.start = spec.route.start;
  std::vector<double> clearance;
  hal::Pose2D last = robot.robot().truePose();
  DriveRunOptions options;
  options.driver = spec.driver;
  options.driver.sensing = spec.sensing;
  options.driver.laser_mount = {robot.laserParams().mount_x_m, 0.0, 0.0};
  options.driver.planner.body_radius_m = robot.wheeledParams().body_radius_m;
  options.driver.navigation.body_radius_m = robot.wheeledParams().body_radius_m;
  options.route = inRobotFrame(spec.route.start, spec.route.waypoints);
  options.max_time_s = spec.max_time_s;
  options.log = spec.log;
  options.should_stop = spec.should_stop;
  const double period = options.control_period_s;
  options.on_cycle = [&](const freespace::drive::FreeSpaceDriver& driver) {
    if (spec.watch) spec.watch(driver, robot.clock());
    const hal::Pose2D& p = robot.robot().truePose();
    trial.true_path.push_back(p);
    trial.travelled_m += std::hypot(p.x_m - last.x_m, p.y_m - last.y_m);
    last = p;
    clearance.push_back(robot.robot().clearance(p.x_m, p.y_m));
    if (robot.robot().inContact()) trial.contact_s += period;
    if (robot.robot().contacts() > trial.collisions) {
      trial.collisions = robot.robot().contacts();
      trial.collision_poses.push_back(p);
    }
  };
  auto run = runFreeSpaceDrive(robot, &robot.bumper(), spec.model, options);
  if (!run) return base::Error{run.error()};
  trial.run = std::move(run).value();
  trial.collisions = robot.robot().contacts();
  for (const hal::Pose2D& w : spec.route.waypoints) {
    const bool seen =
        std::any_of(trial.true_path.begin(), trial.true_path.end(), [&](const hal::Pose2D& at) {
          return std::hypot(at.x_m - w.x_m, at.y_m - w.y_m) < kVisitedM;
        });
    if (seen) ++trial.visited;
  }
  if (!clearance.empty()) {
    trial.min_clearance_m = *std::min_element(clearance.begin(), clearance.end());
    std::nth_element(clearance.begin(),
                     clearance.begin() + static_cast<std::ptrdiff_t>(clearance.size() / 2),
                     clearance.end());
    trial.median_clearance_m = clearance[clearance.size() / 2];
  }
  return trial;
}

}  // namespace autochroma::app
