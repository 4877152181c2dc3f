// The map-health monitor's evidence (learning/map_health.hpp): the pixels of
// one frame where the world model says each colour's objects are, seen from
// the robot's believed pose.
//
// Only pixels the robot can be sure of are taken, because a wrong pixel here
// reads as a broken colour model:
//   - the object's inner box (planning::innerBox), shrunk to its centre, so
//     that a few centimetres of pose error keep it on the object;
//   - objects near enough to be more than a sliver, wholly enough in view;
//   - standing objects of other colours nearer the lens hide what is behind
//     them (perception/occluders.hpp), floors keep only the pixels whose
//     floor points lie inside the floor region by a margin;
//   - nothing while the pose estimate is too uncertain: the caller passes
//     the estimate's particle spread and the bound.
// What is taken is the raw pixel values (YCbCr), not labels: the monitor
// itself labels them with the map it checks.
#pragma once

#include <cstddef>
#include <vector>

#include "hal/camera.hpp"
#include "hal/frame.hpp"
#include "hal/pose.hpp"
#include "planning/world_model.hpp"
#include "vision/color_space.hpp"

namespace autochroma::perception {

struct ExpectedPixelParams {
  double shrink = 0.5;          // the central share of the inner box's width and height
  double max_distance_m = 3.0;  // objects farther are too small to trust
  double min_in_view_fraction = 0.8;
  int min_box_px = 40;  // a shrunk box smaller than this gives nothing
  // Floors: points this far inside the region (or the pose's spread, if more).
  double floor_margin_m = 0.2;
  double occluder_margin_m = 0.1;  // occluders.hpp's margin and growth
  double occluder_grow = 1.3;
  // Above: the pose is too uncertain, nothing. Below it, the boxes keep
  // clear of the spread (pose_error_m). The filter's spread while the robot
  // patrols with a good map is 0.09-0.16 m in the lab; 0.15 cut the evidence
  // off just as a fading light made localisation worse, and the fade went
  // unseen.
  double max_pose_spread_m = 0.3;
  // The pose error an object's box must survive: across, the box keeps this
  // far from the object's sides (heading error, and the larger of this
  // position error and the spread, at the object's range).
  double pose_error_rad = 0.025;
  double pose_error_m = 0.025;
  size_t max_pixels_per_color = 2000;  // a uniform subsample above this
  // A floor is probed on a grid of at most about this many pixels: each
  // probe runs planning::showsFloorRegion (a ray to the floor against every
  // marking and obstacle, 0.35 us), and 2000 probes cost 0.6 ms a frame.
  // 256 give corridor 1's floor about 170 pixels a frame (128 gave 87, too
  // near min_frame_pixels) and the lab's carpet about 130.
  size_t max_floor_probes = 256;
};

struct ColorEvidence {
  int color = -1;
  int objects = 0;  // objects of the colour that gave pixels
  std::vector<vision::Color3> pixels;
};

// Appends to `out` one ColorEvidence per colour with pixels in `frame`
// (clears it first). `pose_spread_m` is the localiser's RMS particle spread
// (negative when unknown: taken as certain, as with dead reckoning).
void expectedPixels(const planning::WorldModel& world, const hal::Pose2D& pose,
                    double pose_spread_m, const hal::CameraIntrinsics& camera,
                    const hal::CameraPose& lens, const hal::FrameView& frame,
                    const ExpectedPixelParams& params, std::vector<ColorEvidence>& out);

}  // namespace autochroma::perception
