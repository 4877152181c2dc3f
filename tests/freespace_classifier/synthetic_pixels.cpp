#include "synthetic_pixels.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>

namespace autochroma::freespace::testing {

std::vector<Rgb> pixelCloud(Rgb mean, double sigma, size_t n, base::Random& rng) {
  auto channel = [&](uint8_t m) {
    return static_cast<uint8_t>(std::clamp(std::lround(rng.normal(m, sigma)), 0L, 255L));
  };
  std::vector<Rgb> out(n);
  for (Rgb& p : out)
    p = Rgb{channel(mean.r), channel(mean.g), channel(mean.b)};
  return out;
}

SampleMatrix sampleMixture(const std::vector<TrueComponent>& mixture, size_t n, base::Random& rng) {
  std::vector<Eigen::Matrix3d> chol;
  for (const TrueComponent& c : mixture)
    chol.push_back(c.covariance.llt().matrixL());
  SampleMatrix x(3, static_cast<Eigen::Index>(n));
  for (size_t i = 0; i < n; ++i) {
    double u = rng.uniform();
    size_t k = 0;
    while (k + 1 < mixture.size() && u >= mixture[k].weight) {
      u -= mixture[k].weight;
      ++k;
    }
    const Eigen::Vector3d z(rng.normal(), rng.normal(), rng.normal());
    x.col(static_cast<Eigen::Index>(i)) = mixture[k].mean + chol[k] * z;
  }
  return x;
}

std::vector<TrueComponent> threeFloorColours() {
  auto cov = [](double sr, double sg, double sb, double rho) {
    Eigen::Matrix3d c;
    c << sr * sr, rho * sr * sg, rho * sr * sb,  //
        rho * sr * sg, sg * sg, rho * sg * sb,   //
        rho * sr * sb, rho * sg * sb, sb * sb;
    return c;
  };
  return {
      {0.5, Eigen::Vector3d(0.55, 0.45, 0.35), cov(0.04, 0.035, 0.03, 0.8)},   // brown tiles
      {0.3, Eigen::Vector3d(0.25, 0.30, 0.28), cov(0.03, 0.03, 0.03, 0.6)},    // shadow
      {0.2, Eigen::Vector3d(0.80, 0.78, 0.70), cov(0.025, 0.025, 0.03, 0.5)},  // highlight
  };
}

}  // namespace autochroma::freespace::testing
