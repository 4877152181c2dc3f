// The likelihood field a scan is matched against: for every cell, how likely
// a laser return there is, given the returns already in the map,
//   F(c) = max over map points m of exp(-|c - m|^2 / (2 sigma^2)),
// so that near the peak the sum of F over a scan's points is, to a constant,
// the log-likelihood of Gaussian range errors of spread sigma. The maximum
// rather than the sum keeps a wall seen by many scans from outweighing one
// seen by few.
//
// Two levels, for the matcher's branch and bound (Olson, "Real-time
// correlative scan matching", 2009): the fine field, and a coarse one holding
// the maximum of the fine field within `coarse_radius_cells` of each cell, so
// that the coarse score of a candidate bounds the fine score of every
// candidate within that many cells of it.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

namespace autochroma::freespace {

// A point in the plane, metres: a laser return in the laser's frame or the
// world's.
struct ScanPoint {
  float x_m = 0.0F;
  float y_m = 0.0F;
};

struct LikelihoodFieldParams {
  double cell_m = 0.02;
  double sigma_m = 0.015;  // the field's spread: range noise and the map's own blur
  double margin_m = 0.3;   // beyond the map's points, so a scan a little outside still scores
  int max_cells = 1200;    // per side: bounds memory and build time (24 m at 2 cm)
  int coarse_radius_cells = 2;
};

class LikelihoodField {
 public:
  // Builds the field of `points` (world frame). With no points the field is
  // empty and every lookup is 0. Points beyond max_cells of the first ones'
  // box are dropped, so a build never costs more than that many cells.
  void build(std::span<const ScanPoint> points, const LikelihoodFieldParams& params);
  // Adds points to a built field without rebuilding it: what falls outside
  // its extent is dropped. Returns how many were dropped.
  size_t add(std::span<const ScanPoint> points);
  // Whether a point lies inside the field's extent.
  bool contains(double x_m, double y_m) const;

  bool empty() const { return n_x_ == 0; }
  size_t points() const { return points_; }
  const LikelihoodFieldParams& params() const { return params_; }

  // The cell of a world point (floor), as integers; may be outside.
  int cellX(double x_m) const;
  int cellY(double y_m) const;
  // Nearest-cell lookups: 0 outside the field.
  float fine(int ix, int iy) const;
  float coarse(int ix, int iy) const;
  // Bilinear between cell centres, with its gradient (per metre): for the
  // Gauss-Newton polish after the lattice search.
  float interpolate(double x_m, double y_m, double& dfdx, double& dfdy) const;

 private:
  // Stamps one point's Gaussian; false if it lies outside. Widens `box`
  // (cells: x0, y0, x1, y1) by the cells it touched.
  bool stamp(const ScanPoint& p, int box[4]);
  void dilate(const int box[4]);

  int radius_ = 0;  // of a stamp, in cells
  static constexpr int kPhases = 32;
  std::vector<float> kernel_;  // [phase][offset]: the 1-D Gaussian at sub-cell phases
  LikelihoodFieldParams params_;
  double x0_m_ = 0.0, y0_m_ = 0.0;  // the corner of cell (0, 0)
  int n_x_ = 0, n_y_ = 0;
  size_t points_ = 0;
  std::vector<float> fine_, coarse_;
};

}  // namespace autochroma::freespace
