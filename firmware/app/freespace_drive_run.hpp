// A drive run (issue 28, item 5) on any robot's HAL: the FreeSpaceDriver's
// control loop until the route is done or the time is up. The robot is a
// hal::RobotHal (its camera, its laser if it has one, its wheels) and a
// bumper beside it, since RobotHal has none yet; the simulated robot, its
// routes and its truth are sim_freespace_drive.hpp's.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "freespace/drive/free_space_driver.hpp"
#include "freespace/trainer.hpp"
#include "hal/bump_sensor.hpp"
#include "hal/robot.hpp"

namespace autochroma::app {

struct DriveRunOptions {
  freespace::drive::DriverParams driver;
  std::vector<hal::Pose2D> route;  // in the robot's dead-reckoning frame
  double max_time_s = 600.0;       // on the robot's clock
  double control_period_s = 0.05;
  std::function<void(const std::string&)> log;
  // After every cycle, for whoever watches from outside (the simulator's truth).
  std::function<void(const freespace::drive::FreeSpaceDriver&)> on_cycle;
  // Polled once a cycle: true ends the run where it is (a stop signal).
  std::function<bool()> should_stop;
};

struct DriveRun {
  bool completed = false;  // every waypoint reached
  bool stopped = false;    // should_stop ended it
  size_t waypoints = 0;
  size_t reached = 0;
  size_t given_up = 0;
  size_t reached_blocked = 0;  // of `reached`: where the map said the body did not fit
  double time_s = 0.0;         // robot clock
  double wall_time_s = 0.0;
  std::vector<hal::Pose2D> believed_path;  // odometry, one a cycle
  freespace::drive::DriverStats stats;
  std::unique_ptr<freespace::drive::FreeSpaceDriver> driver;  // its maps, for pictures
};

base::Expected<DriveRun> runFreeSpaceDrive(hal::RobotHal& robot, hal::BumpSensor* bumper,
                                           const freespace::FreeSpaceClassifier* model,
                                           const DriveRunOptions& options);

}  // namespace autochroma::app
