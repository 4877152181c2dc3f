#include "vision/gaussian_model.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace autochroma::vision {

GaussianModel GaussianModel::fromParameters(const Vec3& mean, const Vec3& variance,
                                            uint64_t count) {
  GaussianModel model;
  model.count_ = std::max<uint64_t>(count, 1);
  model.mean_ = mean;
  for (size_t i = 0; i < 3; ++i) {
    model.m2_[i] = std::max(variance[i], kMinVariance) * static_cast<double>(model.count_);
  }
  return model;
}

void GaussianModel::add(Color3 sample) {
  ++count_;
  const double n = static_cast<double>(count_);
  for (size_t i = 0; i < 3; ++i) {
    const double x = sample.c[i];
    const double delta = x - mean_[i];
    mean_[i] += delta / n;
    m2_[i] += delta * (x - mean_[i]);
  }
}

void GaussianModel::add(std::span<const Color3> samples) {
  for (const Color3& s : samples)
    add(s);
}

Vec3 GaussianModel::variance() const {
  Vec3 v{kMinVariance, kMinVariance, kMinVariance};
  if (count_ == 0) return v;
  for (size_t i = 0; i < 3; ++i)
    v[i] = std::max(m2_[i] / static_cast<double>(count_), kMinVariance);
  return v;
}

Vec3 GaussianModel::sigma() const {
  Vec3 s = variance();
  for (double& x : s)
    x = std::sqrt(x);
  return s;
}

double GaussianModel::logNormalizer() const {
  const Vec3 var = variance();
  // -1.5 log(2 pi) - 0.5 sum log(var_i) == -log((2 pi)^(3/2) prod sigma_i)
  return -1.5 * std::log(2.0 * std::numbers::pi) -
         0.5 * (std::log(var[0]) + std::log(var[1]) + std::log(var[2]));
}

double GaussianModel::logDensity(const Vec3& c) const {
  const double d = mahalanobisDistance(c);
  return logNormalizer() - 0.5 * d * d;
}

double GaussianModel::density(const Vec3& c) const {
  return std::exp(logDensity(c));
}

Vec3 GaussianModel::sigmaDistance(const Vec3& c) const {
  const Vec3 s = sigma();
  Vec3 d{};
  for (size_t i = 0; i < 3; ++i)
    d[i] = std::abs(c[i] - mean_[i]) / s[i];
  return d;
}

double GaussianModel::mahalanobisDistance(const Vec3& c) const {
  const Vec3 var = variance();
  double sum = 0.0;
  for (size_t i = 0; i < 3; ++i) {
    const double delta = c[i] - mean_[i];
    sum += delta * delta / var[i];
  }
  return std::sqrt(sum);
}

}  // namespace autochroma::vision
