// Choosing Θ automatically, beyond the paper (which reports the best Θ on its
// test set, figures 5-6): train on one part of the laser-labelled training
// pixels and take the Θ of highest F on the other, held-out part, so the test
// set is never looked at.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "base/expected.hpp"
#include "freespace/classifier/feature_space.hpp"
#include "freespace/classifier/pixel_classifier.hpp"
#include "freespace/classifier/threshold_sweep.hpp"

namespace autochroma::freespace {

// Pixels with the laser's verdict (non-zero = free).
struct LabelledPixels {
  std::vector<Rgb> pixels;
  std::vector<uint8_t> free;
  // The free ones, which the classifiers train on.
  std::vector<Rgb> freePixels() const;
};

struct HeldOutSplit {
  LabelledPixels train;
  LabelledPixels held_out;
};

// Puts each pixel in `held_out` with probability `held_out_fraction`, from a
// seeded base::Random: the same split on every machine. Errors: sizes differ,
// the fraction outside (0, 1), or either part empty.
base::Expected<HeldOutSplit> splitHeldOut(const LabelledPixels& all, double held_out_fraction,
                                          uint64_t seed);

struct ThresholdChoice {
  double theta = 0.0;
  Confusion counts;               // on the held-out pixels, at theta
  std::vector<SweepPoint> sweep;  // every Θ tried, in the order given
  double f() const { return counts.f(); }
};

// The Θ of highest F; ties go to the smallest such Θ (keeping recall).
base::Expected<ThresholdChoice> chooseThreshold(std::span<const float> probability,
                                                std::span<const uint8_t> truth,
                                                std::span<const double> thetas);
// The same on the classifier's probabilities of labelled held-out pixels.
base::Expected<ThresholdChoice> chooseThreshold(const PixelClassifier& classifier,
                                                const LabelledPixels& held_out,
                                                std::span<const double> thetas);

}  // namespace autochroma::freespace
