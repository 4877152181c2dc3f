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
  // A floor the robot stands on is sampled from where it stands: facing into
  // it, then turned floor_view_step_rad either side floor_turns times, then
  // facing into it again (floorViewHeading). One view of the lab's carpet
  // from a corner showed too few of its shades, Algorithm 2 took them for a
  // Gaussian, and its 4-sigma gate left a third of the carpet in
  // crowded_centre's test views unlabelled (70.9 %). A turned view counts
  // only within floor_view_tolerance_rad of its heading.
  int floor_turns = 2;
  double floor_view_step_rad = 0.7853981633974483;  // 45 degrees
  double floor_view_tolerance_rad = 0.15;
};

// The view parameters for a station: closer than `view`'s when the region
// has several.
ViewParams stationView(const ViewParams& view, bool several, const StationParams& params);

// The stretches of `region` to sample, each a region of its own (centre and
// width along the face), in walking order from the end nearest `robot`.
// Only the part of the face in front of the field counts: a corridor's wall
// runs past the field's ends. A floor `robot` stands on is floor_turns + 2
// stations, each the whole floor, seen in the headings floorViewHeading()
// gives. Anything else is one station, itself.
std::vector<CandidateRegion> samplingStations(const CandidateRegion& region,
                                              const hal::Pose2D& robot,
                                              const hal::CameraIntrinsics& camera,
                                              const FieldBounds& bounds, const ViewParams& view,
                                              const StationParams& params = {});

// The heading of view k of a floor's `views`, from the heading that faces into
// it: facing it first (from inside a goal the floor shows only that way, once
// the robot has walked out), then one step left, one right, two left, ...,
// and facing it again last, so that Valid() looks where the floor shows most
// (from a corridor's end, 45 degrees off its axis, the wall of the floor's
// colour filled the view and spilled past the floor's box).
double floorViewHeading(double facing_rad, size_t k, size_t views,
                        const StationParams& params = {});

}  // namespace autochroma::planning
