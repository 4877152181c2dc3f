// The pixels a candidate region is learnt from (Algorithm 1 line 9's samples).
//
// An object's are the still-unlabelled pixels of the box visual feedback
// found. A floor's box is the bounding box of its image, so only the pixels
// that geometry puts on the floor itself count, with a margin for the pose's
// error; and where the walls are the floor's colour (corridor 1's "wall and
// ground", one colour under different light) the walls in view are sampled
// with it, less whatever other standing object stands before them.
#pragma once

#include <span>
#include <vector>

#include "hal/camera.hpp"
#include "hal/frame.hpp"
#include "hal/pose.hpp"
#include "planning/navigation.hpp"
#include "planning/target_pose.hpp"
#include "planning/world_model.hpp"
#include "vision/color_space.hpp"
#include "vision/label_image.hpp"

namespace autochroma::perception {

// One segmented frame and where the robot believes it was taken from.
struct SampledFrame {
  const hal::Frame& frame;
  const vision::LabelImage& labels;         // the colour map's labels
  const vision::LabelImage& search_labels;  // the same, occluders hidden (occluders.hpp)
  hal::Pose2D pose;
  hal::CameraIntrinsics camera;
  hal::CameraPose lens;
};

// What the floor's pixels are told apart by.
struct FloorSampling {
  const planning::WorldModel& world;
  std::span<const planning::CandidateRegion> floor_paint;  // floors and markings
  std::span<const planning::Obstacle> occluders;           // standing objects
  double margin_m = 0.15;                                  // CandidateTrackerParams::floor_margin_m
  double wall_exclusion_grow = 1.5;  // CandidateTrackerParams::wall_sample_exclusion
};

// Replaces `out` with the candidate's pixels inside `box` of `seen`.
void gatherCandidatePixels(const planning::CandidateRegion& candidate,
                           const planning::ImageBox& box, const SampledFrame& seen,
                           const FloorSampling& floor, std::vector<vision::Color3>& out);

}  // namespace autochroma::perception
