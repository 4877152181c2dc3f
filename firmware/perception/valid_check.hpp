// Valid() of Algorithm 1 (line 12): does the colour just learnt segment its
// candidate object, and nothing else?
//
// Seed 000 checks that "a suitable object is found" with the new colour. On
// its own that accepts a model of the wall behind the object, or of the
// object's neighbour, which labels the object too. So the region must also be
// shaped like the object, the colour may not spill far beyond it, and an
// object's colour may not paint the room above everything the world model has.
#pragma once

#include <vector>

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/target_pose.hpp"
#include "planning/world_model.hpp"
#include "vision/label_image.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception {

struct ValidParams {
  // A region of the colour near the prediction covers at least this share of
  // the predicted box (a ball fills 79 % of its box; shading and the 3-sigma
  // gate take some more).
  double min_fraction = 0.3;
  // Pixels of the colour outside the grown box may number at most this many
  // times those inside, plus this share of the pixels outside: a model that
  // labels the wall too is no model of the object.
  double max_spill_ratio = 2.0;
  double max_spill_fraction = 0.02;
  // An object's colour may cover at most this share of the room (the pixels
  // above every standing object in view, boxes grown by room_object_grow for
  // the pose's error), plus a few pixels. Blue learnt from the room wall
  // beside the blue goal, after a 4 m walk with no landmark in view, showed
  // the goal in every later frame.
  double max_room_fraction = 0.05;
  int room_slack_px = 50;
  double room_object_grow = 2.0;
};

// Pixels of `label` inside `box`.
int countInBox(const vision::LabelImage& labels, const planning::ImageBox& box,
               vision::Label label);

// "A suitable object is found": a connected region of `label` centred in
// `grown` (slippage puts the object off the prediction `box`), about as large
// as `view` says the object looks (within `size_tolerance`), with little of
// the colour elsewhere. Floors are not checked for shape.
bool showsOnlyAt(const vision::LabelImage& labels, const vision::RegionExtractor& regions,
                 vision::Label label, const planning::ImageBox& box,
                 const planning::ImageBox& grown, const planning::ExpectedView& view, bool on_floor,
                 double size_tolerance, const ValidParams& params);

// Whether `color`, an object's colour, covers more of the room than allowed:
// the pixels above the boxes of every standing object `world` puts in view
// from `pose`. A floor's colour may rightly cover the walls (corridor 1's
// "wall and ground"): never for it. `top` is scratch, one entry a column.
bool paintsTheRoom(const vision::LabelImage& labels, const planning::WorldModel& world,
                   planning::ColorIndex color, const hal::Pose2D& pose,
                   const hal::CameraIntrinsics& camera, const hal::CameraPose& lens,
                   const ValidParams& params, std::vector<int>& top);

}  // namespace autochroma::perception
