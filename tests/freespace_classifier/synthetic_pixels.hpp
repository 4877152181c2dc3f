// Seeded synthetic data for the classifier tests: pixel clouds around a colour
// and samples from a known Gaussian mixture.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <vector>

#include "base/random.hpp"
#include "freespace/classifier/feature_space.hpp"
#include "freespace/classifier/gaussian_mixture.hpp"

namespace autochroma::freespace::testing {

// n pixels, each channel N(mean, sigma) rounded and clamped to 0..255.
std::vector<Rgb> pixelCloud(Rgb mean, double sigma, size_t n, base::Random& rng);

struct TrueComponent {
  double weight;
  Eigen::Vector3d mean;
  Eigen::Matrix3d covariance;
};

// n samples (3 x n) from the mixture, component drawn by weight.
SampleMatrix sampleMixture(const std::vector<TrueComponent>& mixture, size_t n, base::Random& rng);

// Three well-separated, correlated components in [0, 1]^3, like three floor
// colours under one light.
std::vector<TrueComponent> threeFloorColours();

}  // namespace autochroma::freespace::testing
