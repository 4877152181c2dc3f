#include "freespace/classifier/log_sum_exp.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace autochroma::freespace {
namespace {

// Two doubles in one SIMD register (SSE2, NEON), through the GCC and Clang
// vector extensions: the loop is vectorised whatever the optimisation level,
// and without -fno-trapping-math, which GCC needs to if-convert the selects.
using V2d = double __attribute__((vector_size(16)));
using V2i = int64_t __attribute__((vector_size(16)));
using V2u = uint64_t __attribute__((vector_size(16)));

V2d broadcast(double v) {
  return V2d{v, v};
}

// exp(x) = 2^n e^r, n = round(x / ln 2), |r| <= ln 2 / 2.
V2d expLanes(V2d x) {
  constexpr double kLog2e = 1.4426950408889634;
  constexpr double kLn2Hi = 0.693145751953125;  // 16 bits: n * kLn2Hi is exact
  constexpr double kLn2Lo = 1.42860682030941723212e-6;
  constexpr double kRound = 6755399441055744.0;  // 1.5 * 2^52: adding it rounds to an integer
  constexpr double kMin = -708.0;                // exp(-708) is still a normal double
  // All ones in the lanes below kMin (and -inf); NaN compares false and stays NaN.
  const V2i below = x < broadcast(kMin);
  const V2d xc = std::bit_cast<V2d>((std::bit_cast<V2i>(x) & ~below) |
                                    (std::bit_cast<V2i>(broadcast(kMin)) & below));
  const V2d t = xc * broadcast(kLog2e) + broadcast(kRound);
  const V2d n = t - broadcast(kRound);
  const V2d r = (xc - n * broadcast(kLn2Hi)) - n * broadcast(kLn2Lo);
  // Taylor series of e^r to r^12 / 12!: under 2e-16 relative for |r| <= 0.347.
  constexpr double kCoefficients[] = {
      1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0,
      1.0 / 120.0,      1.0 / 24.0,      1.0 / 6.0,      0.5,           1.0,          1.0};
  V2d p = broadcast(1.0 / 479001600.0);
  for (double c : kCoefficients)
    p = p * r + broadcast(c);
  // 2^n from the integer left in t's low mantissa bits; unsigned, so a NaN
  // lane wraps instead of overflowing a signed shift.
  const V2u round_bits = std::bit_cast<V2u>(broadcast(kRound));
  const V2u biased = std::bit_cast<V2u>(t) - round_bits + V2u{1023U, 1023U};
  const V2d e = p * std::bit_cast<V2d>(biased << 52);
  return std::bit_cast<V2d>(std::bit_cast<V2i>(e) & ~below);
}

// The column maximum in `max`, the exponentials of the differences in
// `log_terms` and their column sums in `sum`.
void expDifferences(SampleBlock log_terms, Eigen::ArrayXd& max, Eigen::ArrayXd& sum) {
  const Eigen::Index k = log_terms.rows();
  const Eigen::Index n = log_terms.cols();
  max = log_terms.row(0).array().transpose();
  for (Eigen::Index i = 1; i < k; ++i)
    max = max.max(log_terms.row(i).array().transpose());
  sum.setZero(n);
  for (Eigen::Index i = 0; i < k; ++i) {
    auto row = log_terms.row(i).array().transpose();
    row -= max;
    expNonPositive(log_terms.row(i).data(), n);
    sum += row;
  }
}

void normalise(SampleBlock log_terms, const Eigen::ArrayXd& sum) {
  const Eigen::ArrayXd inv = sum.inverse();
  for (Eigen::Index i = 0; i < log_terms.rows(); ++i)
    log_terms.row(i).array().transpose() *= inv;
}

}  // namespace

void expNonPositive(double* values, Eigen::Index count) {
  Eigen::Index i = 0;
  // Two registers an iteration: two independent polynomial chains to overlap.
  for (; i + 4 <= count; i += 4) {
    V2d x[2];
    std::memcpy(x, values + i, sizeof x);
    const V2d e[2] = {expLanes(x[0]), expLanes(x[1])};
    std::memcpy(values + i, e, sizeof e);
  }
  for (; i + 2 <= count; i += 2) {
    V2d x;
    std::memcpy(&x, values + i, sizeof x);
    const V2d e = expLanes(x);
    std::memcpy(values + i, &e, sizeof e);
  }
  if (i < count) {
    const V2d e = expLanes(V2d{values[i], 0.0});
    values[i] = e[0];
  }
}

Eigen::ArrayXd logSumExpColumns(SampleBlock log_terms, bool normalise_terms) {
  Eigen::ArrayXd max;
  Eigen::ArrayXd sum;
  expDifferences(log_terms, max, sum);
  if (normalise_terms) normalise(log_terms, sum);
  return max + sum.log();
}

double normaliseColumns(SampleBlock log_terms) {
  Eigen::ArrayXd max;
  Eigen::ArrayXd sum;
  expDifferences(log_terms, max, sum);
  normalise(log_terms, sum);
  // Σ log s_n = log Π s_n over runs short enough that K^run cannot overflow.
  const double k = static_cast<double>(log_terms.rows());
  const auto run = static_cast<Eigen::Index>(
      std::clamp(std::floor(600.0 / std::max(1.0, std::log2(k))), 1.0, 256.0));
  double total = max.sum();
  for (Eigen::Index start = 0; start < sum.size(); start += run) {
    const Eigen::Index end = std::min(sum.size(), start + run);
    double product = 1.0;
    for (Eigen::Index i = start; i < end; ++i)
      product *= sum[i];
    total += std::log(product);
  }
  return total;
}

}  // namespace autochroma::freespace
