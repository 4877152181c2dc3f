#include "app/freespace_drive_run.hpp"

#include <chrono>
#include <cstdio>
#include <utility>

namespace autochroma::app {

base::Expected<DriveRun> runFreeSpaceDrive(hal::RobotHal& robot, hal::BumpSensor* bumper,
                                           const freespace::FreeSpaceClassifier* model,
                                           const DriveRunOptions& options) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto driver = freespace::drive::FreeSpaceDriver::create(robot.locomotion(), robot.omniCamera(),
                                                          robot.rangeSensor(), bumper, model,
                                                          options.route, options.driver);
  if (!driver) return base::Error{driver.error()};
  DriveRun run;
  run.waypoints = options.route.size();
  freespace::drive::FreeSpaceDriver& d = *driver.value();
  const hal::Clock& clock = robot.clock();
  const double start_s = clock.nowUs() * 1e-6;
  size_t reached = 0, given_up = 0;
  while (!d.done() && clock.nowUs() * 1e-6 - start_s < options.max_time_s) {
    if (options.should_stop && options.should_stop()) {
      run.stopped = true;
      break;
    }
    const double now_s = clock.nowUs() * 1e-6 - start_s;
    d.step(now_s, options.control_period_s);
    run.believed_path.push_back(d.pose());
    if (options.on_cycle) options.on_cycle(d);
    if (options.log && (d.route().reached() != reached || d.route().givenUp() != given_up)) {
      const bool gave_up = d.route().givenUp() != given_up;
      reached = d.route().reached();
      given_up = d.route().givenUp();
      char line[160];
      std::snprintf(line, sizeof line, "%7.1f s  waypoint %zu of %zu %s", now_s, d.route().next(),
                    run.waypoints, gave_up ? "given up (its time ran out)" : "reached");
      options.log(line);
    }
    robot.endCycle(options.control_period_s);
  }
  robot.locomotion().stop();
  run.reached = d.route().reached();
  run.given_up = d.route().givenUp();
  run.reached_blocked = d.route().reachedBlocked();
  run.stats = d.stats();
  run.completed = d.done() && run.given_up == 0;
  run.time_s = clock.nowUs() * 1e-6 - start_s;
  run.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  run.driver = std::move(driver).value();
  return run;
}

}  // namespace autochroma::app
