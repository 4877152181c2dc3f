// Visual feedback from a known neighbour: a beacon's pink band is found where
// its yellow band, already learnt, shows.
//
// The candidate search looks for the candidate within a quarter of the image
// of where the pose puts it. A heading error of 6 degrees, or 18 cm of
// position error half a metre from a beacon, puts a band 30-65 px off, beyond
// that reach: the search then takes a uniform patch of the room wall beside
// it as the band. But the neighbour's colour is known by then (the region
// "needs" it), and the two bands stand one on the other. Where the neighbour
// shows is where the pose's error has moved both; the candidate's prediction
// moves with it.
#pragma once

#include <optional>

#include "hal/camera.hpp"
#include "planning/target_pose.hpp"
#include "vision/regions.hpp"

namespace autochroma::perception {

struct AnchorParams {
  // The neighbour is looked for this share of the image width either side of
  // its prediction, and this share of the height above and below.
  double reach_x_fraction = 0.4;
  double reach_y_fraction = 0.25;
  // Its region's width and height each within this factor of the prediction,
  // unless the image border cuts that side.
  double size_tolerance = 2.0;
  int min_area_px = 12;
};

struct ImageOffset {
  double dx_px = 0.0;
  double dy_px = 0.0;
};

// From where `neighbour` should show (its expected view) to the centre of the
// nearest region of `color` of about its size within reach; nothing if no
// such region is in the frame.
std::optional<ImageOffset> neighbourOffset(const vision::RegionExtractor& regions,
                                           vision::Label color,
                                           const planning::ExpectedView& neighbour,
                                           const hal::CameraIntrinsics& camera,
                                           const AnchorParams& params = {});

}  // namespace autochroma::perception
