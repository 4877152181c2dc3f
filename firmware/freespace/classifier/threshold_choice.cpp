#include "freespace/classifier/threshold_choice.hpp"

#include <string>

#include "base/random.hpp"

namespace autochroma::freespace {
namespace {

base::Status checkSizes(const LabelledPixels& p, const char* what) {
  if (p.pixels.size() != p.free.size()) {
    return base::Error{std::string(what) + ".free: " + std::to_string(p.free.size()) +
                       " labels for " + std::to_string(p.pixels.size()) + " pixels"};
  }
  return base::Ok{};
}

}  // namespace

std::vector<Rgb> LabelledPixels::freePixels() const {
  std::vector<Rgb> out;
  for (size_t i = 0; i < pixels.size() && i < free.size(); ++i) {
    if (free[i] != 0) out.push_back(pixels[i]);
  }
  return out;
}

base::Expected<HeldOutSplit> splitHeldOut(const LabelledPixels& all, double held_out_fraction,
                                          uint64_t seed) {
  if (auto ok = checkSizes(all, "all"); !ok) return base::Error{ok.error()};
  if (!(held_out_fraction > 0.0 && held_out_fraction < 1.0)) {
    return base::Error{"held_out_fraction: " + std::to_string(held_out_fraction) +
                       " is outside (0, 1)"};
  }
  base::Random rng(seed);
  HeldOutSplit split;
  for (size_t i = 0; i < all.pixels.size(); ++i) {
    LabelledPixels& part = rng.uniform() < held_out_fraction ? split.held_out : split.train;
    part.pixels.push_back(all.pixels[i]);
    part.free.push_back(all.free[i]);
  }
  if (split.train.pixels.empty() || split.held_out.pixels.empty()) {
    return base::Error{"all: " + std::to_string(all.pixels.size()) +
                       " pixels are too few to hold some out"};
  }
  return split;
}

base::Expected<ThresholdChoice> chooseThreshold(std::span<const float> probability,
                                                std::span<const uint8_t> truth,
                                                std::span<const double> thetas) {
  auto sweep = sweepThresholds(probability, truth, {}, thetas);
  if (!sweep) return base::Error{sweep.error()};
  const std::vector<SweepPoint>& points = sweep.value();
  size_t best = 0;
  for (size_t i = 1; i < points.size(); ++i) {
    const double f = points[i].f();
    const double best_f = points[best].f();
    if (f > best_f || (f == best_f && points[i].theta < points[best].theta)) best = i;
  }
  ThresholdChoice choice;
  choice.theta = points[best].theta;
  choice.counts = points[best].counts;
  choice.sweep = std::move(sweep).value();
  return choice;
}

base::Expected<ThresholdChoice> chooseThreshold(const PixelClassifier& classifier,
                                                const LabelledPixels& held_out,
                                                std::span<const double> thetas) {
  if (auto ok = checkSizes(held_out, "held_out"); !ok) return base::Error{ok.error()};
  std::vector<float> p(held_out.pixels.size());
  for (size_t i = 0; i < p.size(); ++i)
    p[i] = static_cast<float>(probability(classifier, held_out.pixels[i]));
  return chooseThreshold(p, held_out.free, thetas);
}

}  // namespace autochroma::freespace
