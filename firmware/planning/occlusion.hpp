// What the world model's standing objects hide of a candidate region.
//
// A target pose straight in front of a goal is no use when two robots stand
// between it and the goal: the robot samples whatever is unlabelled where the
// goal should be, and learns the robots' uniforms as the goal's colour. The
// world model knows where every object stands and how tall it is, so the
// planner can test lines of sight before it walks (seed 000: Regions[][]
// "dynamically modified by the robot, based on its pose and geometric
// principles").
//
// The test is a 3 x 3 grid of points on the region's seen face, each joined to
// the lens by a straight ray. A standing object blocks a ray that passes
// through its footprint (a disc of its width; a face's segment) at a height
// between its foot and its top. Parts of the region's own object (a beacon's
// other band and pole, stacked on one spot) and objects of its own colour (the
// next border segment) do not count: seeing them instead is harmless.
#pragma once

#include <span>

#include "hal/pose.hpp"
#include "planning/world_model.hpp"

namespace autochroma::planning {

// Whether two regions are parts of one object stacked on one spot: a
// beacon's bands and pole share their centre, a robot's body and legs lie
// within its width. Faces are never stacked.
bool stackedTogether(const CandidateRegion& a, const CandidateRegion& b);

// The share (0 to 1) of the grid's rays from a lens `lens_height_m` above
// `from` to `region` that one of `objects` blocks. Floor regions, the region
// itself and the excluded objects above are skipped among `objects`.
double occludedFraction(const CandidateRegion& region, const hal::Pose2D& from,
                        double lens_height_m, std::span<const CandidateRegion> objects);

// Whether a robot body of `body_radius_m` at `at` would stand inside one of
// `objects` that is no face and no floor: a target pose among robots.
bool collides(const hal::Pose2D& at, double body_radius_m,
              std::span<const CandidateRegion> objects);

}  // namespace autochroma::planning
