// Sampling stations: the parts of a long wall that are learnt from separate
// poses.
//
// Seed 000's corridors have "a series of overhead fluorescent lamps placed a
// constant distance apart", so a wall's colour changes along its length. From
// one pose the robot sees a stretch about as wide as its view, and a histogram
// learnt there recognised 18 % of corridor 2's wall pixels in the test views.
// A face much longer than the view is split into stretches, each sampled from
// in front of it, into the one Observed set Algorithm 2 then tests.
#pragma once

#include <vector>

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/target_pose.hpp"
#include "planning/world_model.hpp"

namespace autochroma::planning {

struct StationParams {
  // A face shorter than this is one station: the lab's 1.5 m border segments
  // are lit alike from end to end, and walking along them costs time.
  double min_width_m = 3.0;
  int max_stations = 3;
  // A station is sampled only from within this distance of its target pose:
  // seen from the previous station the wall is still in view.
  double reach_m = 0.5;
  // Stations stand at most this far from the face: stood off as far as the
  // field allows, the robot walks from one to the next along the opposite
  // wall, among the beacons there.
  double max_distance_m = 1.8;
};

// The view parameters for a station: closer than `view`'s when the region
// has several.
ViewParams stationView(const ViewParams& view, bool several, const StationParams& params);

// The stretches of `region` to sample, each a region of its own (centre and
// width along the face), in walking order from the end nearest `robot`.
// Only the part of the face in front of the field counts: a corridor's wall
// runs past the field's ends. Anything but a long face is one station, itself.
std::vector<CandidateRegion> samplingStations(const CandidateRegion& region,
                                              const hal::Pose2D& robot,
                                              const hal::CameraIntrinsics& camera,
                                              const FieldBounds& bounds, const ViewParams& view,
                                              const StationParams& params = {});

}  // namespace autochroma::planning
