// The simulated cameras' sensor noise, shared by the pinhole renderer and the
// omnidirectional one: a standard normal approximated by the sum of four
// uniform bytes (Irwin-Hall). One 64-bit draw gives two values, and a frame
// needs 100k of them, so this sits in a header to be inlined into the
// renderers' pixel loops.
#pragma once

#include <cstdint>

#include "base/random.hpp"

namespace autochroma::sim {

class SensorNoise {
 public:
  explicit SensorNoise(base::Random& rng) : rng_(rng) {}

  // The next standard normal deviate (mean 0, sigma 1, within +-3.45).
  float next() {
    if (left_ == 0) {
      bits_ = rng_.next();
      left_ = 2;
    }
    const uint32_t w = static_cast<uint32_t>(bits_);
    bits_ >>= 32;
    --left_;
    const int sum =
        static_cast<int>((w & 0xFF) + ((w >> 8) & 0xFF) + ((w >> 16) & 0xFF) + (w >> 24));
    constexpr float kInvSigma = 1.0F / 147.80F;  // sqrt(4 * (256^2 - 1) / 12)
    return static_cast<float>(sum - 510) * kInvSigma;
  }

 private:
  base::Random& rng_;
  uint64_t bits_ = 0;
  int left_ = 0;
};

}  // namespace autochroma::sim
