// What the robot is told, from a world file: the planner's world model, the
// start pose, and the cameras' and laser's intrinsics and mounts, with the
// defaults where the file leaves a value 0. The robot never reads `sim`.
#pragma once

#include <vector>

#include "hal/camera.hpp"
#include "hal/omni_camera.hpp"
#include "hal/pose.hpp"
#include "planning/world_model.hpp"
#include "world.pb.h"

namespace autochroma::planning {

// What the robot is told: Colors[] and Regions[][] (objects that are
// candidates), the field, as the planner takes them.
WorldModel toWorldModel(const world::World& w);
hal::Pose2D startPose(const world::World& w);
// The world's test points (localisation's test, the patrol after learning),
// or, when it lists none, five spread over the field.
std::vector<hal::Pose2D> testPoints(const world::World& w);
// The camera, with the Aibo ERS-7 defaults where the file leaves a value 0
// (or, for the lens's distortion, absent).
hal::CameraIntrinsics cameraIntrinsics(const world::World& w);
double cameraHeight(const world::World& w);
// Pixels of surfaces higher than this are not scored (0 in the file: 0.6 m).
double horizonHeight(const world::World& w);
// The wheeled robot's omnidirectional camera (`wheeled.omni`), with
// hal::OmniIntrinsics' defaults where the file leaves a value 0 (the centre:
// the image's middle).
hal::OmniIntrinsics omniIntrinsics(const world::World& w);
// Where the laser sits on the wheeled robot, in the robot's frame
// (`wheeled.laser.mount_x_m` forward, facing forward).
hal::Pose2D laserMount(const world::World& w);

}  // namespace autochroma::planning
