// World files: protobuf text format (worlds/*.textproto, proto/world.proto),
// and planning configurations (worlds/configs/*.textproto): a base world with
// some objects moved and another start pose. See docs/worlds.md.
//
// Errors are one line naming the file. A syntax error names file:line:column;
// a semantic error names the field and the object, e.g.
//   worlds/lab.textproto: objects[3] "ball": color "orang" is not one of colors
//   worlds/lab.textproto: sim.lights[2].intensity: must be >= 0
//   worlds/maze-normal.textproto: wheeled.laser.max_range_m: must be >= 0
#pragma once

#include <string>
#include <string_view>

#include "base/expected.hpp"
#include "hal/camera.hpp"
#include "hal/omni_camera.hpp"
#include "hal/pose.hpp"
#include "planning/world_model.hpp"
#include "world.pb.h"

namespace autochroma::planning {

// Parses and validates; `source` names the text in errors.
base::Expected<world::World> parseWorld(std::string_view text, const std::string& source);
base::Expected<world::World> loadWorld(const std::string& path);

// A Config's own checks (name, base, placement labels present); `source`
// names the text in errors.
base::Expected<world::Config> parseConfig(std::string_view text, const std::string& source);
// `base` with the config's start and placements applied, re-validated and
// named after the config. A placement moves an object and its parts
// (Object.part_of) rigidly. Errors name `source` and the placement index.
base::Expected<world::World> applyConfig(world::World base, const world::Config& config,
                                         const std::string& source);
// Parses the config at `path`, loads its base relative to the config's
// directory and applies it.
base::Expected<world::World> loadConfig(const std::string& path);
// A world file, or a config (one with a top-level `base:`) applied to its base.
base::Expected<world::World> loadWorldOrConfig(const std::string& path);

// What the robot is told: Colors[] and Regions[][] (objects that are
// candidates), the field, as the planner takes them.
WorldModel toWorldModel(const world::World& w);
hal::Pose2D startPose(const world::World& w);
// The camera, with the Aibo ERS-7 defaults where the file leaves a value 0.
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
