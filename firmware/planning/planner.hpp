// Which colour to learn next and from which object (seed 000, eqs. 5-7).
//
// For each colour-object pair (c, i) the robot computes
//   w1 = f_d(d(c, i)),  w2 = f_s(s(c, i)),  w3 = f_u(o(c, i))          (eq. 5)
// and learns first the colour c maximising max_i (w1 + w2 + w3)       (eq. 6)
// from the object i maximising w1 + w2 + w3                           (eq. 7).
// (Eqs. 6 and 7 print f_s(d(c, i)); the text defines f_s on the size s.)
//
// d(c, i) is "the amount of motion (distance) required to place the robot in
// a location suitable to learn the color": from the robot to the region's
// BestTargetPose, not to the region. A border segment the robot stands by is
// seen from 2.4 m back, and one across the field may need less walking.
//
// The functions, each scaled by its weight:
//   f_d(d) = w_d exp(-d / d0)      smaller for larger distances (d0 = distance_scale_m)
//   f_s(s) = w_s (1 - exp(-s / s0)) larger for larger objects, saturating (s0 = size_scale_m2)
//   f_u(o) = w_u if every colour in o.needs is known, else 0: "unique", learnable
//            without waiting for another colour.
// The defaults make f_u dominate, so that a colour whose regions all need an
// unknown colour waits (pink after yellow or blue) unless nothing else is left,
// and then distance before size, as the paper's "minimal motion" first.
#pragma once

#include <optional>
#include <span>
#include <vector>

#include "hal/camera.hpp"
#include "hal/pose.hpp"
#include "planning/target_pose.hpp"
#include "planning/world_model.hpp"

namespace autochroma::planning {

struct PlannerWeights {
  double distance = 1.0;          // w_d
  double size = 0.5;              // w_s
  double unique = 2.0;            // w_u
  double distance_scale_m = 2.0;  // d0
  double size_scale_m2 = 0.05;    // s0
};

double fDistance(double distance_m, const PlannerWeights& w);
double fSize(double area_m2, const PlannerWeights& w);
// The area eq. 5's size factor weighs: a face's area, or for a floor marking
// the square of its narrow side (see planner.cpp).
double seenArea(const CandidateRegion& region);
double fUnique(const CandidateRegion& region, std::span<const bool> known, const PlannerWeights& w);

struct Choice {
  ColorIndex color = -1;
  int region = -1;  // index into WorldModel::regions
  double score = 0.0;
  bool waits_for_others = false;  // chosen although it needs an unknown colour
};

class Planner {
 public:
  // `camera` and `view` place each region's target pose, whose distance is d.
  Planner(const WorldModel& world, PlannerWeights weights = {},
          const hal::CameraIntrinsics& camera = {}, const ViewParams& view = {})
      : world_(world), weights_(weights), camera_(camera), view_(view) {}

  // w1 + w2 + w3 of eq. 5 for one region, seen from `robot`.
  double score(int region, const hal::Pose2D& robot, std::span<const bool> known) const;
  // Eq. 7: the best candidate region of `color`, or -1 if it has none.
  int bestRegion(ColorIndex color, const hal::Pose2D& robot, std::span<const bool> known) const;
  // Eq. 6 over the colours still to learn (`pending`); nothing if none is left.
  std::optional<Choice> bestColorToLearn(const hal::Pose2D& robot, std::span<const bool> known,
                                         std::span<const bool> pending) const;

  const WorldModel& world() const { return world_; }
  const PlannerWeights& weights() const { return weights_; }

 private:
  const WorldModel& world_;
  PlannerWeights weights_;
  hal::CameraIntrinsics camera_;
  ViewParams view_;
};

}  // namespace autochroma::planning
