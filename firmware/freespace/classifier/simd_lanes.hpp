// Two doubles processed as one value, through the GCC and Clang vector
// extensions, for the inner loops of EM (log_sum_exp.cpp, em_pass.cpp).
//
// Two lanes, the width of SSE2 and arm64's NEON, which hold them natively
// (GCC lowers wider vectors' comparisons to scalar code without AVX; armhf's
// VFP runs them lane by lane). The lane count fixes the order of every sum,
// so a build gives the same bits on x86-64 with or without AVX. The extensions vectorise at any
// optimisation level, and without -fno-trapping-math, which GCC needs to if-convert selects written
// as branches.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace autochroma::freespace::simd {

inline constexpr int kLanes = 2;
using Lanes = double __attribute__((vector_size(8 * kLanes)));
using LaneBits = uint64_t __attribute__((vector_size(8 * kLanes)));
using LaneMask = int64_t __attribute__((vector_size(8 * kLanes)));  // all ones or zero

inline Lanes splat(double v) {
  return Lanes{v, v};
}

inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}

inline void store(double* p, Lanes v) {
  std::memcpy(p, &v, sizeof v);
}

// mask ? a : b, lane by lane.
inline Lanes select(LaneMask mask, Lanes a, Lanes b) {
  return std::bit_cast<Lanes>((std::bit_cast<LaneMask>(a) & mask) |
                              (std::bit_cast<LaneMask>(b) & ~mask));
}

inline Lanes max(Lanes a, Lanes b) {
  return select(a > b, a, b);
}

// The lanes' sum in a fixed order, the same on every target.
inline double sum(Lanes v) {
  return v[0] + v[1];
}

}  // namespace autochroma::freespace::simd
