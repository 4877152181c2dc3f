// The world's own checks (internal to firmware/world): colours, field,
// objects, start pose, camera, localisation colours, test poses and horizon;
// then the sim section (sim_checks.hpp) and the wheeled robot
// (wheeled_checks.hpp). Each problem names the field and the object.
#pragma once

#include <string>

#include "world.pb.h"
#include "world/check.hpp"

namespace autochroma::planning::detail {

// The first semantic problem, or "".
std::string firstProblem(const world::World& w);

// A pose the robot stands at: in the field and not inside an object.
void checkPose(const world::World& w, const std::string& field, const world::Pose2& p,
               Check& check);

}  // namespace autochroma::planning::detail
