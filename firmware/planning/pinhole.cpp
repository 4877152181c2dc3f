#include "planning/pinhole.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace autochroma::planning {
namespace {

// Elevations this close to straight up or down have no usable tangent.
constexpr double kMaxElevationRad = std::numbers::pi / 2 - 1e-3;

}  // namespace

base::Status checkIntrinsics(const hal::CameraIntrinsics& camera) {
  if (!(camera.width_px > 0 && camera.height_px > 0))
    return base::Error{"camera: width_px and height_px must be > 0"};
  if (!(camera.fov_horizontal_rad > 0 && camera.fov_horizontal_rad < std::numbers::pi &&
        camera.fov_vertical_rad > 0 && camera.fov_vertical_rad < std::numbers::pi)) {
    return base::Error{"camera: fields of view must be in (0, pi)"};
  }
  return base::Ok{};
}

PinholeCamera::PinholeCamera(const hal::CameraIntrinsics& camera)
    : width_px_(camera.width_px),
      height_px_(camera.height_px),
      focal_h_px_((camera.width_px / 2.0) / std::tan(camera.fov_horizontal_rad / 2)),
      focal_v_px_((camera.height_px / 2.0) / std::tan(camera.fov_vertical_rad / 2)) {}

double PinholeCamera::bearingOfColumn(double x_px) const {
  return std::atan((width_px_ / 2.0 - x_px) / focal_h_px_);
}

double PinholeCamera::columnOfBearing(double camera_bearing_rad) const {
  return width_px_ / 2.0 - focal_h_px_ * std::tan(camera_bearing_rad);
}

double PinholeCamera::elevationOfRow(double y_px, double tilt_rad) const {
  return tilt_rad + std::atan((height_px_ / 2.0 - y_px) / focal_v_px_);
}

double PinholeCamera::rowOfElevation(double elevation_rad, double tilt_rad) const {
  return height_px_ / 2.0 - focal_v_px_ * std::tan(elevation_rad - tilt_rad);
}

double PinholeCamera::distanceFromRows(double y_top_px, double y_bottom_px, double z_top_m,
                                       double z_bottom_m, double tilt_rad) const {
  const double e_top = elevationOfRow(y_top_px, tilt_rad);
  const double e_bottom = elevationOfRow(y_bottom_px, tilt_rad);
  if (std::abs(e_top) > kMaxElevationRad || std::abs(e_bottom) > kMaxElevationRad) return -1.0;
  const double spread = std::tan(e_top) - std::tan(e_bottom);
  if (!(spread > 1e-9) || !(z_top_m > z_bottom_m)) return -1.0;
  return (z_top_m - z_bottom_m) / spread;
}

double PinholeCamera::distanceFromRow(double y_px, double z_m, double lens_height_m,
                                      double tilt_rad) const {
  const double tan_e = std::tan(elevationOfRow(y_px, tilt_rad));
  if (std::abs(tan_e) < 1e-6) return -1.0;
  const double d = (z_m - lens_height_m) / tan_e;
  return d > 0 ? d : -1.0;
}

double PinholeCamera::widthInImagePx(double width_m, double distance_m,
                                     double camera_bearing_rad) const {
  const double half = std::atan(width_m / 2 / distance_m);
  if (std::abs(camera_bearing_rad) + half > kMaxElevationRad) return -1.0;
  return columnOfBearing(camera_bearing_rad - half) - columnOfBearing(camera_bearing_rad + half);
}

ImagePoint PinholeCamera::projectLensPoint(double ahead_m, double left_m, double up_m,
                                           double tilt_rad, double near_m) const {
  const double ct = std::cos(tilt_rad);
  const double st = std::sin(tilt_rad);
  // Tilted: the optical axis leans up by the tilt.
  const double depth = std::max(near_m, ahead_m * ct + up_m * st);
  const double raised = -ahead_m * st + up_m * ct;
  return {width_px_ / 2.0 - focal_h_px_ * left_m / depth,
          height_px_ / 2.0 - focal_v_px_ * raised / depth};
}

std::optional<FloorPoint> PinholeCamera::floorPointAt(double x_px, double y_px,
                                                      const hal::Pose2D& robot,
                                                      const hal::CameraPose& lens) const {
  // Column to bearing, row to the ray's elevation below the horizontal.
  const double bearing = bearingOfColumn(x_px);
  const double elevation = elevationOfRow(y_px, lens.tilt_rad);
  if (elevation >= -1e-6 || lens.height_m <= 0) return std::nullopt;
  const double forward = lens.height_m / std::tan(-elevation);  // along the bearing's axis
  const double dist = forward / std::cos(bearing);
  const double heading = robot.theta_rad + lens.pan_rad + bearing;
  return FloorPoint{robot.x_m + dist * std::cos(heading), robot.y_m + dist * std::sin(heading)};
}

}  // namespace autochroma::planning
