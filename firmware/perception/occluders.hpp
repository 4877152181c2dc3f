// What the world model stands before a candidate is no part of it.
//
// Two robots in front of the yellow goal were the most uniform unlabelled
// placement near its prediction, and yellow was learnt from the dark-blue
// uniform (robots_block_yellow_goal). The boxes of standing objects nearer
// than the candidate, grown for the pose's error, are therefore marked as
// labelled for the candidate search and the samples.
#pragma once

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/target_pose.hpp"
#include "planning/world_model.hpp"
#include "vision/color_map.hpp"
#include "vision/label_image.hpp"

namespace autochroma::perception {

// The label hidden pixels get: no colour has it.
inline constexpr vision::Label kHidden = vision::kMaxColors;

// Marks kHidden in `labels` the boxes (grown by `grow`) of the standing
// objects of other colours that stand nearer the lens than `candidate` (seen
// as `view` from `pose`) by more than their half depths plus `margin_m`.
// Walls stand behind everything, parts of the candidate's own stack are no
// occluders, and a floor's pixels are picked by geometry: for a floor
// nothing is marked.
void hideObjectsBefore(const planning::WorldModel& world,
                       const planning::CandidateRegion& candidate,
                       const planning::ExpectedView& view, const hal::Pose2D& pose,
                       const hal::CameraIntrinsics& camera, const hal::CameraPose& lens,
                       double margin_m, double grow, vision::LabelImage& labels);

}  // namespace autochroma::perception
