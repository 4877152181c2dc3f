// A drive trial on the simulated wheeled robot in a maze (issue 28, item 5):
// one route of the world's tour, driven by a robot that senses with the
// camera and a model, with the laser, or blind (freespace/drive). The robot
// starts at the route's first point, and is given the rest in its own frame;
// it never sees the truth. The simulator records, for the report only: the
// true path, the collisions (contacts begun) and the distance from the body's
// edge to the nearest wall every cycle.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "app/freespace_drive_run.hpp"
#include "base/expected.hpp"
#include "freespace/trainer.hpp"
#include "hal/pose.hpp"
#include "world.pb.h"

namespace autochroma::app {

// A route in the world frame: where the robot starts and what it then visits.
struct MazeRoute {
  int index = 0;
  hal::Pose2D start;  // facing the first waypoint
  std::vector<hal::Pose2D> waypoints;
  double length_m = 0.0;
};

// The world's start and its wheeled.route, split into routes of about
// `legs` legs each (the last takes what is left over). An error when the
// world has no route.
base::Expected<std::vector<MazeRoute>> mazeRoutes(const world::World& world, int legs = 7);

// `waypoints` seen from `start`: the route in the frame of a robot that
// starts there (its dead reckoning begins at the origin).
std::vector<hal::Pose2D> inRobotFrame(const hal::Pose2D& start,
                                      const std::vector<hal::Pose2D>& waypoints);

// How near the true path must pass a waypoint for it to count as visited.
inline constexpr double kVisitedM = 0.5;

struct DriveTrialSpec {
  freespace::drive::Sensing sensing = freespace::drive::Sensing::kCamera;
  uint64_t seed = 1;
  MazeRoute route;
  const freespace::FreeSpaceClassifier* model = nullptr;  // kCamera; not owned
  double max_time_s = 400.0;
  freespace::drive::DriverParams driver;  // sensing is set from above
  std::function<void(const std::string&)> log;
  std::function<bool()> should_stop;
  // After every cycle, with the robot's clock (telemetry watches with it).
  std::function<void(const freespace::drive::FreeSpaceDriver&, const hal::Clock&)> watch;
};

struct DriveTrial {
  std::string world;
  freespace::drive::Sensing sensing = freespace::drive::Sensing::kCamera;
  uint64_t seed = 1;
  int route = 0;
  DriveRun run;
  uint32_t collisions = 0;
  double contact_s = 0.0;        // time spent pressed against something
  double min_clearance_m = 0.0;  // body edge to the nearest wall, truth
  double median_clearance_m = 0.0;
  double travelled_m = 0.0;  // truth
  // Truth: the waypoints the true path came within kVisitedM of, as an
  // observer would judge the drive whatever the robot believed.
  size_t visited = 0;
  std::vector<hal::Pose2D> true_path;
  std::vector<hal::Pose2D> collision_poses;  // true poses where contacts began
  hal::Pose2D start;                         // world frame: where the robot's frame sits
};

base::Expected<DriveTrial> runDriveTrial(const world::World& world, const DriveTrialSpec& spec);

}  // namespace autochroma::app
