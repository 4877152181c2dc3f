// BestTargetPose (Algorithm 1 line 5) and the geometric checks on what the
// camera should see from there.
//
// The robot should stand where "the entire candidate object would be in its
// field of view": far enough that the object's width fits the horizontal FOV
// and its height the vertical FOV (each with a margin), on the line from the
// robot to the object, facing it, and inside the field.
#pragma once

#include <span>

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/world_model.hpp"

namespace autochroma::planning {

struct ViewParams {
  double fill = 0.6;              // the object may fill at most this fraction of either FOV
  double camera_height_m = 0.18;  // lens above the floor (ERS-7 standing: about 18 cm)
  double min_distance_m = 0.3;    // closer, legged robots bump into things
  double max_distance_m = 2.5;    // farther, regions are too few pixels to learn from
  // Objects in the way: the line of sight turns about the region by this
  // much, up to this many times each way, until at most this share of the
  // region is hidden (planning/occlusion.hpp).
  double occlusion_turn_rad = 0.349;  // 20 degrees
  int occlusion_turns = 3;
  double max_occluded_fraction = 0.25;
  double body_radius_m = 0.15;  // a target pose keeps this clear of standing objects
};

// The distance from which `region` fills `fill` of the camera's view: its width
// of the horizontal FOV, and the angle from its foot to its top, seen from the
// camera's height (the head tilts to centre it), of the vertical FOV.
double viewingDistance(const CandidateRegion& region, const hal::CameraIntrinsics& camera,
                       const ViewParams& params);

// Whether the robot stands well inside the floor rectangle `region`.
bool onFloorRegion(const CandidateRegion& region, const hal::Pose2D& robot);

// BestTargetPose(): the pose from which `region` fills `fill` of the view, on
// the line from the region to the robot (a face: along its normal); for a
// floor the robot stands on, where it stands, facing the floor's centre.
// Given the world's `objects`, a pose from which they hide the region, or
// that stands on one of them, gives way to the nearest clear turn of the line
// of sight about the region.
hal::Pose2D bestTargetPose(const CandidateRegion& region, const hal::Pose2D& robot,
                           const hal::CameraIntrinsics& camera, const FieldBounds& bounds,
                           const ViewParams& params = {},
                           std::span<const CandidateRegion> objects = {});

// Where and how large `region` should appear in the image from `robot`:
// centre column and expected width and height in pixels. Nothing if it is
// behind the camera or wholly outside the horizontal FOV; an object partly in
// view has its centre column outside the image.
struct ExpectedView {
  bool visible = false;
  double center_x_px = 0.0;
  double center_y_px = 0.0;  // from the lens height and tilt
  double width_px = 0.0;
  double height_px = 0.0;
  // Where samples are taken: the wider of an elongated box's two faces in
  // view (one face, not two lit differently); width_px for any other
  // object; 0 for floors and faces. innerBox() centres a box this wide on it.
  double face_width_px = 0.0;
  // The width a region of the object's colour should show: its face width
  // where there is one, else its width.
  double sampleWidthPx() const { return face_width_px > 0 ? face_width_px : width_px; }
  double distance_m = 0.0;
  double bearing_rad = 0.0;  // robot frame, positive left
  // The largest upright box wholly inside the object's image and the image
  // itself, in image coordinates. A face seen at a slant is a
  // trapezoid whose bounding box takes in floor below its near end and room
  // above its far end; this box holds the face's pixels alone. Set for faces
  // only (has_inner); for anything else innerBox() gives the bounding box.
  bool has_inner = false;
  double inner_x0_px = 0.0;
  double inner_y0_px = 0.0;
  double inner_x1_px = 0.0;
  double inner_y1_px = 0.0;
  // The face's height at the inner box's columns before the image cuts it.
  double inner_full_height_px = 0.0;
};
ExpectedView expectedView(const CandidateRegion& region, const hal::Pose2D& robot,
                          const hal::CameraIntrinsics& camera, const hal::CameraPose& lens = {});

// The expected view as a pixel box [x0, x1) x [y0, y1), clipped to the image:
// where the candidate's pixels should be. Empty if it is not visible.
struct ImageBox {
  int x0 = 0;
  int y0 = 0;
  int x1 = 0;
  int y1 = 0;
  bool empty() const { return x1 <= x0 || y1 <= y0; }
  int area() const { return empty() ? 0 : (x1 - x0) * (y1 - y0); }
};
ImageBox clippedBox(const ExpectedView& view, const hal::CameraIntrinsics& camera,
                    double grow = 1.0);
// The inner box (above), moved by (dx, dy) pixels and clipped to the image:
// where only the candidate's pixels should be.
ImageBox innerBox(const ExpectedView& view, const hal::CameraIntrinsics& camera, double dx_px = 0,
                  double dy_px = 0);

// The geometric sanity check: does an image region of this size and centre
// column plausibly show `region` from `robot`? Width and height within a factor
// `size_tolerance` of the expected ones, and the centre within
// `bearing_tolerance_px` of the expected column (localisation and slippage
// make the pose uncertain, so these are generous).
struct RegionCheckParams {
  double size_tolerance = 2.0;
  double bearing_tolerance_px = 40.0;
};
// Whether a seen size is within `tolerance` times the expected one, either way.
inline bool sizeFits(double seen, double want, double tolerance) {
  return seen <= want * tolerance && seen * tolerance >= want;
}
bool plausibleRegion(const ExpectedView& expected, double center_x_px, double width_px,
                     double height_px, const RegionCheckParams& params = {});

}  // namespace autochroma::planning
