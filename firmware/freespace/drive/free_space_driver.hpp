// A wheeled robot that drives a route with what it senses (issue 28, item 5).
// Three ways of sensing, one planner:
//   kCamera  the omnidirectional camera through a free-space model learnt by
//            another robot: each frame's bird-eye view is classified and fused
//            into a FusedMap, on which the local planner avoids obstacles;
//   kLaser   the laser's occupancy grid instead, the same planner on it;
//   kBlind   no map: straight at each waypoint, stopped and turned by bumps.
// The pose is dead reckoning and the route is in its frame. Nothing here
// knows where the robot really is or what the world holds.
#pragma once

#include <cstdint>
#include <memory>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "base/expected.hpp"
#include "freespace/bird_eye.hpp"
#include "freespace/drive/bump_driver.hpp"
#include "freespace/drive/local_planner.hpp"
#include "freespace/drive/navigation_field.hpp"
#include "freespace/drive/obstacle_raster.hpp"
#include "freespace/drive/route_follower.hpp"
#include "freespace/fused_map.hpp"
#include "freespace/occupancy_grid.hpp"
#include "freespace/trainer.hpp"
#include "hal/bump_sensor.hpp"
#include "hal/joints.hpp"
#include "hal/omni_camera.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace::drive {

enum class Sensing : uint8_t { kCamera, kLaser, kBlind };
const char* toString(Sensing sensing);
base::Expected<Sensing> parseSensing(const std::string& text);

// The laser robot's grid: 20 m round its frame's origin at 2 cm, as
// learning's, and a beam through a cell lowers it by 0.15 rather than 0.4.
// Both keep an obstacle's faces against the beams that graze past them to hit
// the face further on (a wall's thin end, a crate's side seen along it): with
// learning's settings those faces cleared and the robot drove into them. The
// raster takes a 4 cm cell occupied if any of its 2 cm cells is.
inline OccupancyGridParams driveLaserGrid() {
  OccupancyGridParams p;
  p.x_min_m = -10.0;
  p.y_min_m = -10.0;
  p.size_m = 20.0;
  p.cell_m = 0.02;
  p.log_odds_free = -0.15;
  return p;
}

struct DriverParams {
  Sensing sensing = Sensing::kCamera;
  // Views for driving need not reach as far as training's: 6 m across.
  BirdEyeParams bird_eye{376, 0.016};
  FusedMapParams fused;
  OccupancyGridParams laser_grid = driveLaserGrid();
  hal::Pose2D laser_mount{0.14, 0.0, 0.0};  // robot frame
  RasterParams raster;
  NavigationParams navigation;
  PlannerParams planner;
  RouteParams route;
  BumpDriverParams bump;
  double replan_s = 0.25;  // the raster and the field at most this often
  // A view is fused at most this often: one every 7 cm at cruising speed is
  // plenty for the map, and each costs a frame (grabbing, classifying).
  double view_interval_s = 0.2;
  // Turning on the spot with no arc open, at least this fast (rad/s).
  double sweep_radps = 0.6;
};

// What the robot knows of its own drive, for its report.
struct DriverStats {
  int views_fused = 0;
  int scans_used = 0;
  int cycles = 0;
  int cycles_turning = 0;  // no admissible arc: turning on the spot
  int bumps_felt = 0;
};

class FreeSpaceDriver {
 public:
  // Checks that the robot has what `params.sensing` needs (and the model,
  // for kCamera, which must outlive the driver); the error names the
  // missing device.
  static base::Expected<std::unique_ptr<FreeSpaceDriver>> create(
      hal::Locomotion& wheels, hal::OmniCamera* camera, hal::RangeSensor* laser,
      hal::BumpSensor* bumper, const FreeSpaceClassifier* model, std::vector<hal::Pose2D> route,
      const DriverParams& params);

  // One control cycle at `now_s`, `dt_s` after the last: sense, decide, command.
  void step(double now_s, double dt_s);
  bool done() const { return route_.done(); }

  const hal::Pose2D& pose() const { return pose_; }
  const RouteFollower& route() const { return route_; }
  const FusedMap& fusedMap() const { return fused_; }
  const OccupancyGrid& laserGrid() const { return laser_grid_; }
  const DriverStats& stats() const { return stats_; }
  const PlanChoice& lastChoice() const { return choice_; }
  const DriverParams& params() const { return params_; }

 private:
  FreeSpaceDriver(hal::Locomotion& wheels, hal::OmniCamera* camera, hal::RangeSensor* laser,
                  hal::BumpSensor* bumper, const FreeSpaceClassifier* model,
                  std::vector<hal::Pose2D> route, const DriverParams& params);
  bool sense();  // true when the map changed
  hal::WalkCommand plan(double now_s, bool map_changed);

  hal::Locomotion& wheels_;
  hal::OmniCamera* camera_;
  hal::RangeSensor* laser_;
  hal::BumpSensor* bumper_;
  const FreeSpaceClassifier* model_;  // not owned
  DriverParams params_;
  std::unique_ptr<BirdEyeView> bird_eye_;
  FusedMap fused_;
  OccupancyGrid laser_grid_;
  RouteFollower route_;
  LocalPlanner planner_;
  BumpDriver bump_driver_;
  NavigationField field_;
  ObstacleRaster raster_;
  bool have_raster_ = false;
  double last_plan_s_ = -1e9;
  double last_view_s_ = -1e9;
  double now_s_ = 0.0;
  size_t planned_for_ = static_cast<size_t>(-1);  // the waypoint the field leads to
  hal::Pose2D pose_;
  hal::BumpReading bump_;
  PlanChoice choice_;
  double turn_sign_ = 0.0;  // of the turn on the spot under way, 0: none
  DriverStats stats_;
  cv::Mat view_, classes_;
};

}  // namespace autochroma::freespace::drive
