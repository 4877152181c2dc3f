// A colour as a 3-D Gaussian with mutually independent channels (seed 000 eq. 2).
//
// Mean and variance are accumulated incrementally with Welford's update, which
// stays exact to rounding however many frames are folded in (the naive sum of
// squares loses every significant digit on a bright, low-noise colour).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "vision/color_space.hpp"

namespace autochroma::vision {

using Vec3 = std::array<double, 3>;

class GaussianModel {
 public:
  // Variance floor, in squared channel units. A region of one flat colour (a
  // synthetic target, or a saturated patch) has zero spread, which would make the
  // density infinite and the k-sigma gate empty. One unit is the 8-bit rounding
  // limit: no camera resolves spread below it.
  static constexpr double kMinVariance = 1.0;

  GaussianModel() = default;
  // Builds a model from stored parameters (file, telemetry). Variance is floored.
  // A count of 0 is stored as 1, so that the variance survives.
  static GaussianModel fromParameters(const Vec3& mean, const Vec3& variance, uint64_t count);

  void add(Color3 sample);
  void add(std::span<const Color3> samples);

  uint64_t count() const { return count_; }
  const Vec3& mean() const { return mean_; }
  // Maximum-likelihood variance (divides by n, as Algorithm 2 step 1 asks),
  // floored at kMinVariance.
  Vec3 variance() const;
  Vec3 sigma() const;

  // Eq. 2 with the normalising constant of a 3-D density, (2 pi)^(3/2) prod(sigma).
  // The paper prints sqrt(2 pi), the 1-D constant; with it the Gaussians' scores
  // could not be compared with the histograms' in eq. 3, so we use the exact one.
  double logDensity(const Vec3& c) const;
  double density(const Vec3& c) const;
  // log of eq. 2's constant factor: -1.5 log(2 pi) - sum log sigma_i.
  double logNormalizer() const;

  // |c_i - mu_i| / sigma_i for each channel.
  Vec3 sigmaDistance(const Vec3& c) const;
  // sqrt(sum_i ((c_i - mu_i) / sigma_i)^2): the distance the k-sigma gate tests.
  double mahalanobisDistance(const Vec3& c) const;

  // Bytes this model occupies on the robot.
  static constexpr size_t storageBytes() { return sizeof(GaussianModel); }

 private:
  uint64_t count_ = 0;
  Vec3 mean_{};
  Vec3 m2_{};  // Welford: sum of squared deviations from the running mean
};

inline Vec3 toVec3(Color3 c) {
  return Vec3{static_cast<double>(c[0]), static_cast<double>(c[1]), static_cast<double>(c[2])};
}

}  // namespace autochroma::vision
