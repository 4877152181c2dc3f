#include "freespace/drive/free_space_driver.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hal/frontends.hpp"

namespace autochroma::freespace::drive {
namespace {

// The grid of a robot without a laser: one cell, never used.
OccupancyGridParams oneCell() {
  OccupancyGridParams p;
  p.size_m = p.cell_m;
  return p;
}

}  // namespace

const char* toString(Sensing sensing) {
  switch (sensing) {
    case Sensing::kCamera:
      return "camera";
    case Sensing::kLaser:
      return "laser";
    case Sensing::kBlind:
      return "blind";
  }
  return "?";
}

base::Expected<Sensing> parseSensing(const std::string& text) {
  if (text == "camera") return Sensing::kCamera;
  if (text == "laser") return Sensing::kLaser;
  if (text == "blind") return Sensing::kBlind;
  return base::Error{"'" + text + "' is not camera, laser or blind"};
}

base::Expected<std::unique_ptr<FreeSpaceDriver>> FreeSpaceDriver::create(
    hal::Locomotion& wheels, hal::OmniCamera* camera, hal::RangeSensor* laser,
    hal::BumpSensor* bumper, const FreeSpaceClassifier* model, std::vector<hal::Pose2D> route,
    const DriverParams& params) {
  switch (params.sensing) {
    case Sensing::kCamera:
      if (camera == nullptr)
        return base::Error{
            "driving by camera needs an omnidirectional camera: this robot has none"};
      if (model == nullptr || !model->trained())
        return base::Error{"driving by camera needs a trained free-space model"};
      break;
    case Sensing::kLaser:
      if (laser == nullptr)
        return base::Error{"driving by laser needs a range sensor: this robot has none"};
      break;
    case Sensing::kBlind:
      if (bumper == nullptr)
        return base::Error{"driving blind needs a bumper: this robot has none"};
      break;
  }
  if (route.empty()) return base::Error{"the route has no waypoints"};
  return std::unique_ptr<FreeSpaceDriver>(
      new FreeSpaceDriver(wheels, camera, laser, bumper, model, std::move(route), params));
}

FreeSpaceDriver::FreeSpaceDriver(hal::Locomotion& wheels, hal::OmniCamera* camera,
                                 hal::RangeSensor* laser, hal::BumpSensor* bumper,
                                 const FreeSpaceClassifier* model, std::vector<hal::Pose2D> route,
                                 const DriverParams& params)
    : wheels_(wheels),
      camera_(camera),
      laser_(laser),
      bumper_(bumper),
      model_(model),
      params_(params),
      fused_(params.fused),
      laser_grid_(params.sensing == Sensing::kLaser ? params.laser_grid : oneCell()),
      route_(std::move(route), params.route),
      planner_(params.planner),
      bump_driver_(params.bump) {
  if (params_.sensing == Sensing::kCamera)
    bird_eye_ = std::make_unique<BirdEyeView>(camera_->intrinsics(), params_.bird_eye);
}

bool FreeSpaceDriver::sense() {
  pose_ = hal::compose(pose_, wheels_.readOdometry());
  bool changed = false;
  switch (params_.sensing) {
    case Sensing::kCamera:
      // The camera gives a frame when one is due; classify and fuse it at
      // the pose it was taken from.
      if (now_s_ - last_view_s_ < params_.view_interval_s - 1e-9) break;
      if (auto frame = camera_->grab()) {
        last_view_s_ = now_s_;
        bird_eye_->remap(*frame, view_);
        model_->classify(view_, bird_eye_->validMask(), classes_);
        fused_.integrate(classes_, bird_eye_->validMask(), pose_, bird_eye_->metresPerPixel());
        ++stats_.views_fused;
        changed = true;
      }
      break;
    case Sensing::kLaser: {
      hal::RangeScan scan;
      const hal::Odometry mount{params_.laser_mount.x_m, params_.laser_mount.y_m,
                                params_.laser_mount.theta_rad};
      while (laser_->read(scan)) {
        if (!hal::validateScan(scan).empty()) continue;
        laser_grid_.integrate(scan, hal::compose(pose_, mount));
        ++stats_.scans_used;
        changed = true;
      }
      break;
    }
    case Sensing::kBlind:
      bump_ = bumper_->read();
      if (bump_.pressed) ++stats_.bumps_felt;
      break;
  }
  return changed;
}

hal::WalkCommand FreeSpaceDriver::plan(double now_s, bool map_changed) {
  const bool stale = now_s - last_plan_s_ >= params_.replan_s;
  if ((map_changed && stale) || !have_raster_ || route_.next() != planned_for_) {
    if (!map_changed && !have_raster_) return {};  // nothing seen yet: wait for it
    raster_ = params_.sensing == Sensing::kCamera
                  ? rasterOf(fused_, pose_.x_m, pose_.y_m, params_.raster)
                  : rasterOf(laser_grid_, pose_.x_m, pose_.y_m, params_.raster);
    field_.compute(raster_, route_.goal().x_m, route_.goal().y_m, params_.navigation);
    have_raster_ = true;
    last_plan_s_ = now_s;
    planned_for_ = route_.next();
  }
  choice_ = planner_.choose(pose_, raster_, field_);
  if (!choice_.admissible) {
    // A turn on the spot, once begun, keeps its direction until an arc opens
    // up: the way down the field alone can flip from cycle to cycle and leave
    // the robot dithering where it stands.
    if (turn_sign_ != 0.0)
      choice_.command.omega_radps =
          turn_sign_ * std::max(std::abs(choice_.command.omega_radps), params_.sweep_radps);
    else
      turn_sign_ = choice_.command.omega_radps >= 0 ? 1.0 : -1.0;
    ++stats_.cycles_turning;
  } else {
    turn_sign_ = 0.0;
  }
  return choice_.command;
}

void FreeSpaceDriver::step(double now_s, double dt_s) {
  now_s_ = now_s;
  const bool changed = sense();
  ++stats_.cycles;
  // By the map the planner last used: the body fits where its edge keeps the
  // safety margin.
  const auto fits = [this](double x, double y) {
    return !have_raster_ ||
           raster_.clearanceAt(x, y) >= params_.planner.body_radius_m + params_.planner.safety_m;
  };
  if (params_.sensing == Sensing::kBlind)
    route_.update(pose_, now_s);
  else
    route_.update(pose_, now_s, fits);
  if (route_.done()) {
    wheels_.stop();
    return;
  }
  if (params_.sensing == Sensing::kBlind) {
    wheels_.walk(bump_driver_.command(pose_, route_.goal(), bump_, dt_s));
    return;
  }
  wheels_.walk(plan(now_s, changed));
}

}  // namespace autochroma::freespace::drive
