#include "freespace/classifier/log_sum_exp.hpp"

#include <algorithm>
#include <cmath>

#include "freespace/classifier/simd_exp.hpp"
#include "freespace/classifier/simd_lanes.hpp"

namespace autochroma::freespace {
namespace {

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
  for (; i + simd::kLanes <= count; i += simd::kLanes)
    simd::store(values + i, simd::expNonPositive(simd::load(values + i)));
  if (i < count) {
    double tail[simd::kLanes] = {};
    std::copy(values + i, values + count, tail);
    simd::store(tail, simd::expNonPositive(simd::load(tail)));
    std::copy(tail, tail + (count - i), values + i);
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
