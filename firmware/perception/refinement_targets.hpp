// Which other objects a colour's histogram is updated from once it is valid
// (Algorithm 1 line 15, "update the color's 3D histogram using the samples").
//
// A histogram covers the shades it was learnt from and little else. Corridor
// 1's yellow, learnt from the goal in a lamp's light, labelled a 1-2 px strip
// of the beacons' yellow bands, 2.5 m on between two lamps. Pink is found only
// as "the band next to the yellow one", so it was never found, and neither
// was the white pole under the bands. The objects worth the walk are those
// whose colour another region needs beside it: there the colour being
// unlabelled stops the next colour from being learnt.
#pragma once

#include <span>
#include <vector>

#include "hal/pose.hpp"
#include "planning/world_model.hpp"

namespace autochroma::perception {

// The regions of `color` that another region stacked with them needs, other
// than those in `tried`, nearest to `robot` first. Floors and faces are
// sampled through their stations (planning/stations.hpp) instead.
std::vector<int> refinementCandidates(const planning::WorldModel& world, planning::ColorIndex color,
                                      std::span<const int> tried, const hal::Pose2D& robot);

}  // namespace autochroma::perception
