// A correlative scan matcher (Olson, "Real-time correlative scan matching",
// ICRA 2009): the pose of a scan, near where odometry predicts it, that best
// fits a likelihood field of the map so far.
//
// 1. Search: every pose on a lattice of x, y (the field's cells) and theta
//    within a window around the prediction, scored by the sum of the field at
//    the scan's points. Branch and bound over two resolutions: a coarse
//    candidate's score (the field dilated) bounds the fine scores of the
//    cells around it, so most of the lattice is never scored, and the result
//    is the exhaustive search's.
// 2. Covariance: the lattice poses weighted by exp(score - best score), the
//    likelihood of Gaussian range errors of the field's spread; every pose
//    within `ambiguity_nats` of the best is found by the same search.
// 3. Polish: Gauss-Newton on the bilinear field, from the best lattice pose,
//    for a pose finer than the lattice.
// 4. Refusal: along a direction where the spread is wider than
//    `unconstrained_sigma_m` (a featureless corridor, along it; two equally
//    good fits) the match is not trusted and the prediction is kept; so too
//    theta past `unconstrained_sigma_rad`. A scan with too few points, a
//    map with too few, or a best fit whose mean field value is under
//    `min_quality` gives no correction at all.
//
// The cost is bounded: at most the whole lattice, (2 search_xy / cell + 1)^2
// x (2 search_theta / theta_step + 1) poses of at most max_points points.
#pragma once

#include <array>
#include <span>
#include <string>
#include <vector>

#include "freespace/scan_match_field.hpp"
#include "hal/pose.hpp"
#include "hal/range_sensor.hpp"

namespace autochroma::freespace {

struct ScanMatchParams {
  double search_xy_m = 0.08;         // half-width of the window around the prediction
  double search_theta_rad = 0.0436;  // 2.5 degrees
  double theta_step_rad = 0.00436;   // 0.25 degrees
  int min_points = 20;               // of the scan, and of the map
  size_t max_points = 400;           // the scan is thinned evenly to at most this many
  double min_quality = 0.35;         // mean field value at the best pose
  double ambiguity_nats = 4.6;       // poses within this of the best count (weight >= 1 %)
  double unconstrained_sigma_m = 0.015;
  double unconstrained_sigma_rad = 0.0087;  // 0.5 degrees
  int polish_iterations = 8;
};

enum class MatchStatus : uint8_t {
  kMatched,  // all three of x, y, theta corrected
  kPartial,  // some direction was unconstrained: the prediction kept along it
  kRefused,  // no correction: `reason` says why
};

struct ScanMatch {
  MatchStatus status = MatchStatus::kRefused;
  std::string reason;                  // for kRefused and kPartial
  hal::Pose2D pose;                    // corrected; the prediction when refused
  hal::Pose2D best;                    // the best fit before the refusal of any direction
  std::array<double, 9> covariance{};  // of (x, y, theta) at the best fit, row-major
  double quality = 0.0;                // mean field value of the points at `pose`, 0..1
  double sigma_major_m = 0.0;          // the translation's spread, widest and narrowest direction
  double sigma_minor_m = 0.0;
  double sigma_theta_rad = 0.0;
  int points = 0;        // scan points used
  int poses_scored = 0;  // fine lattice poses scored (the cost)

  bool corrected() const { return status != MatchStatus::kRefused; }
};

// The returns of a scan as points in the laser's frame: beams that hit
// something (under max range), with a finite range above min_range_m.
std::vector<ScanPoint> scanPoints(const hal::RangeScan& scan, double min_range_m = 0.05);

// Where `points` (laser frame) fit `field` best near `predicted` (the laser's
// pose in the field's frame).
ScanMatch matchScan(const LikelihoodField& field, std::span<const ScanPoint> points,
                    const hal::Pose2D& predicted, const ScanMatchParams& params);

}  // namespace autochroma::freespace
