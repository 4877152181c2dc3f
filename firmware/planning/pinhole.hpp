// The camera's pinhole projection, one model for everything that turns image
// coordinates into directions or floor points and back: the object detector
// (bearings and distances of what it sees), expectedView() (where an object
// should show) and the floor's pixels (floor_geometry.hpp).
//
// Conventions: x and y are continuous image coordinates, pixel i spanning
// [i, i + 1). The column depends on the bearing alone (x = W/2 - f_h tan
// bearing, left positive, in the camera's frame: the head's pan is the
// caller's), the row on the elevation from the lens alone (y = H/2 - f_v
// tan(elevation - tilt), up positive). The focal lengths come from the fields
// of view: f_h = (W/2) / tan(fov_h / 2), f_v likewise.
#pragma once

#include <optional>

#include "base/expected.hpp"
#include "hal/camera.hpp"
#include "hal/pose.hpp"

namespace autochroma::planning {

// A point of the floor plane, in the field frame.
struct FloorPoint {
  double x_m = 0.0;
  double y_m = 0.0;
};

// Continuous image coordinates.
struct ImagePoint {
  double x_px = 0.0;
  double y_px = 0.0;
};

// Whether `camera` can be a pinhole camera: a positive size and fields of
// view in (0, pi). PinholeCamera computes with any intrinsics; what it gives
// for others (infinite or negative focal lengths) means nothing.
base::Status checkIntrinsics(const hal::CameraIntrinsics& camera);

class PinholeCamera {
 public:
  explicit PinholeCamera(const hal::CameraIntrinsics& camera);

  double focalHorizontalPx() const { return focal_h_px_; }
  double focalVerticalPx() const { return focal_v_px_; }
  int width() const { return width_px_; }
  int height() const { return height_px_; }

  // Bearing in the camera frame (left positive) of column x, and back.
  double bearingOfColumn(double x_px) const;
  double columnOfBearing(double camera_bearing_rad) const;
  // Elevation from the lens (up positive) of row y with the head tilted, and back.
  double elevationOfRow(double y_px, double tilt_rad) const;
  double rowOfElevation(double elevation_rad, double tilt_rad) const;
  // The row of the lens height: what lies above the lens is above it.
  double horizonRow(double tilt_rad) const { return rowOfElevation(0.0, tilt_rad); }

  // Horizontal distance at which a vertical segment from z_bottom_m to z_top_m
  // spans rows y_top_px to y_bottom_px: (z_top - z_bottom) / (tan e_top -
  // tan e_bottom). Negative when the rows cannot show the segment.
  double distanceFromRows(double y_top_px, double y_bottom_px, double z_top_m, double z_bottom_m,
                          double tilt_rad) const;
  // Horizontal distance at which a point z_m above the floor shows at row
  // y_px, seen from a lens lens_height_m high: negative when it cannot.
  double distanceFromRow(double y_px, double z_m, double lens_height_m, double tilt_rad) const;
  // The columns an object width_m wide spans at distance_m and bearing
  // camera_bearing_rad (camera frame): negative when it would reach past the
  // lens's side.
  double widthInImagePx(double width_m, double distance_m, double camera_bearing_rad) const;

  // Where a point shows that lies ahead_m along the level heading of the
  // lens, left_m to its left and up_m above it, with the head tilted by
  // tilt_rad (the optical axis leans up by it). A point nearer than near_m
  // along the optical axis is taken at near_m: the caller cuts off what lies
  // behind the lens.
  ImagePoint projectLensPoint(double ahead_m, double left_m, double up_m, double tilt_rad,
                              double near_m) const;

  // Where the ray through image point (x, y) meets the floor, seen from
  // `robot` with the lens at `lens`; nothing at or above the horizon.
  std::optional<FloorPoint> floorPointAt(double x_px, double y_px, const hal::Pose2D& robot,
                                         const hal::CameraPose& lens) const;

 private:
  int width_px_;
  int height_px_;
  double focal_h_px_;
  double focal_v_px_;
};

}  // namespace autochroma::planning
