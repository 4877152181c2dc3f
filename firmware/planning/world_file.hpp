// World files: protobuf text format (worlds/*.textproto, proto/world.proto).
// A syntax error names file:line:column; a semantic error names the file, the
// field and the object, e.g. "worlds/lab.textproto: objects[3] "ball": color
// "orang" is not one of colors".
#pragma once

#include <string>
#include <string_view>

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/world_model.hpp"
#include "util/expected.hpp"
#include "world.pb.h"

namespace autochroma::planning {

// Parses and validates; `source` names the text in errors.
util::Expected<world::World> parseWorld(std::string_view text, const std::string& source);
util::Expected<world::World> loadWorld(const std::string& path);

// What the robot is told: Colors[] and Regions[][] (objects that are
// candidates), the field, as the planner takes them.
WorldModel toWorldModel(const world::World& w);
hal::Pose2D startPose(const world::World& w);
// The camera, with the Aibo ERS-7 defaults where the file leaves a value 0.
hal::CameraIntrinsics cameraIntrinsics(const world::World& w);
double cameraHeight(const world::World& w);

}  // namespace autochroma::planning
