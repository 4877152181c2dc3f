// exp(x) for x <= 0, two lanes at a time (simd_lanes.hpp): the inner loop of
// the E-step, one per sample and component, after each sample's largest log
// term is subtracted (em_pass.hpp, log_sum_exp.hpp).
//
// Eigen 3.4's vectorised exp costs about 9 ns a double on SSE2 (its rounding
// is emulated without SSE4.1). Here: x = (64 m + j) ln 2 / 64 + r with
// |r| <= ln 2 / 128, so exp(x) = 2^m 2^(j/64) e^r; 2^(j/64) from a table of
// the 64 correctly rounded values, e^r - 1 from its Taylor series to r^5
// (under 4e-17 relative), and 2^m straight into the exponent bits. Within
// 1 ulp of the correctly rounded exp; about 1.8 ns a double on this machine,
// half the degree-12 polynomial without a table that it replaces.
#pragma once

#include <bit>
#include <cstdint>

#include "freespace/classifier/simd_lanes.hpp"

namespace autochroma::freespace::simd {

// 2^(j/64), j = 0..63, correctly rounded (from 60-digit decimal arithmetic).
alignas(64) inline constexpr double kExp2Sixtyfourths[64] = {
    0x1.0000000000000p+0, 0x1.02c9a3e778061p+0, 0x1.059b0d3158574p+0, 0x1.0874518759bc8p+0,
    0x1.0b5586cf9890fp+0, 0x1.0e3ec32d3d1a2p+0, 0x1.11301d0125b51p+0, 0x1.1429aaea92de0p+0,
    0x1.172b83c7d517bp+0, 0x1.1a35beb6fcb75p+0, 0x1.1d4873168b9aap+0, 0x1.2063b88628cd6p+0,
    0x1.2387a6e756238p+0, 0x1.26b4565e27cddp+0, 0x1.29e9df51fdee1p+0, 0x1.2d285a6e4030bp+0,
    0x1.306fe0a31b715p+0, 0x1.33c08b26416ffp+0, 0x1.371a7373aa9cbp+0, 0x1.3a7db34e59ff7p+0,
    0x1.3dea64c123422p+0, 0x1.4160a21f72e2ap+0, 0x1.44e086061892dp+0, 0x1.486a2b5c13cd0p+0,
    0x1.4bfdad5362a27p+0, 0x1.4f9b2769d2ca7p+0, 0x1.5342b569d4f82p+0, 0x1.56f4736b527dap+0,
    0x1.5ab07dd485429p+0, 0x1.5e76f15ad2148p+0, 0x1.6247eb03a5585p+0, 0x1.6623882552225p+0,
    0x1.6a09e667f3bcdp+0, 0x1.6dfb23c651a2fp+0, 0x1.71f75e8ec5f74p+0, 0x1.75feb564267c9p+0,
    0x1.7a11473eb0187p+0, 0x1.7e2f336cf4e62p+0, 0x1.82589994cce13p+0, 0x1.868d99b4492edp+0,
    0x1.8ace5422aa0dbp+0, 0x1.8f1ae99157736p+0, 0x1.93737b0cdc5e5p+0, 0x1.97d829fde4e50p+0,
    0x1.9c49182a3f090p+0, 0x1.a0c667b5de565p+0, 0x1.a5503b23e255dp+0, 0x1.a9e6b5579fdbfp+0,
    0x1.ae89f995ad3adp+0, 0x1.b33a2b84f15fbp+0, 0x1.b7f76f2fb5e47p+0, 0x1.bcc1e904bc1d2p+0,
    0x1.c199bdd85529cp+0, 0x1.c67f12e57d14bp+0, 0x1.cb720dcef9069p+0, 0x1.d072d4a07897cp+0,
    0x1.d5818dcfba487p+0, 0x1.da9e603db3285p+0, 0x1.dfc97337b9b5fp+0, 0x1.e502ee78b3ff6p+0,
    0x1.ea4afa2a490dap+0, 0x1.efa1bee615a27p+0, 0x1.f50765b6e4540p+0, 0x1.fa7c1819e90d8p+0,
};

// Below -708 (and -inf) it gives 0; NaN stays NaN.
inline Lanes expNonPositive(Lanes x) {
  constexpr double kScale = 92.33248261689366;      // 64 / ln 2
  constexpr double kStepHi = 0.010830424696905538;  // ln 2 / 64 to 32 bits: n kStepHi is exact
  constexpr double kStepLo = -6.563929801064195e-13;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  constexpr double kMin = -708.0;                // exp(-708) is still a normal double
  // All ones in the lanes below kMin (and -inf); NaN compares false and stays NaN.
  const LaneMask below = x < splat(kMin);
  const Lanes xc = select(below, splat(kMin), x);
  const Lanes t = xc * splat(kScale) + splat(kRound);
  const Lanes n = t - splat(kRound);
  const Lanes r = (xc - n * splat(kStepHi)) - n * splat(kStepLo);
  // n = 64 m + j sits in t's low mantissa bits; adding 64 * 1023 (the
  // exponent bias) makes it non-negative for x >= -708, so j is its low six
  // bits and m + 1023 the rest. Unsigned, so a NaN lane wraps harmlessly.
  const LaneBits biased =
      std::bit_cast<LaneBits>(t) - std::bit_cast<LaneBits>(splat(kRound)) + 64U * 1023U;
  const LaneBits j = biased & 63U;
  const Lanes table = {kExp2Sixtyfourths[j[0]], kExp2Sixtyfourths[j[1]]};
  const Lanes scale = std::bit_cast<Lanes>((biased >> 6) << 52);
  const Lanes r2 = r * r;
  const Lanes q =
      r +
      r2 * (splat(0.5) + r * (splat(1.0 / 6.0) + r * (splat(1.0 / 24.0) + r * splat(1.0 / 120.0))));
  const Lanes e = (table + table * q) * scale;
  return std::bit_cast<Lanes>(std::bit_cast<LaneMask>(e) & ~below);
}

}  // namespace autochroma::freespace::simd
