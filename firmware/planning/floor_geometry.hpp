// Which pixels of a frame show a given floor rectangle: the pinhole model
// (pinhole.hpp) run backwards, from pixel to the point of the floor plane
// its ray meets.
//
// A floor's predicted box is the bounding box of its image, so its corners
// take in the walls that close the view, and anything standing on the floor
// shows inside it too. Sampled as they are, a patterned carpet's histogram
// learns a share of the wall and claims that colour before the wall is ever
// learnt (corridor2). The paper's "geometric sanity checks, based on the known
// locations of the objects" keep to the pixels whose floor point lies well
// inside the rectangle and whose ray passes no standing object first.
#pragma once

#include <optional>
#include <span>

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/navigation.hpp"
#include "planning/pinhole.hpp"
#include "planning/world_model.hpp"

namespace autochroma::planning {

// Where the ray through the centre of pixel (x, y) meets the floor; nothing for
// a pixel at or above the horizon.
std::optional<FloorPoint> floorPointAt(int x, int y, const hal::Pose2D& robot,
                                       const hal::CameraIntrinsics& camera,
                                       const hal::CameraPose& lens);

// True when the pixel's floor point lies inside `floor` shrunk by margin_m on
// every side (by a quarter of its width at most), outside every smaller floor
// region of another colour grown by margin_m (the lines on a carpet), and its
// ray passes no standing obstacle
// (grown by margin_m) on the way, unless the floor lies under that obstacle.
bool showsFloorRegion(int x, int y, const CandidateRegion& floor,
                      std::span<const CandidateRegion> regions, std::span<const Obstacle> obstacles,
                      const hal::Pose2D& robot, const hal::CameraIntrinsics& camera,
                      const hal::CameraPose& lens, double margin_m);

}  // namespace autochroma::planning
