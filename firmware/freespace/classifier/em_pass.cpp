#include "freespace/classifier/em_pass.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "freespace/classifier/simd_exp.hpp"
#include "freespace/classifier/simd_lanes.hpp"

namespace autochroma::freespace {
namespace {

using simd::kLanes;
using simd::Lanes;
using simd::load;
using simd::splat;
using simd::store;

Eigen::Index roundUpToLanes(Eigen::Index n) {
  return (n + kLanes - 1) / kLanes * kLanes;
}

// One component's log-term in centred coordinates:
// l(y) = log_norm - ½ Σ_i (Σ_j a_ij y_j - b_i)², b = L⁻¹(μ - c).
struct CentredTerms {
  std::array<double, 6> a{};  // lower triangle of L⁻¹, row by row: a00; a10 a11; a20 a21 a22
  std::array<double, 3> b{};
  double log_norm = 0.0;
};

std::vector<CentredTerms> centredTerms(const GaussianMixture& model, const Eigen::VectorXd& c) {
  const int d = model.dims();
  std::vector<CentredTerms> out;
  out.reserve(model.densityTerms().size());
  for (const GaussianMixture::DensityTerms& t : model.densityTerms()) {
    CentredTerms ct;
    size_t a = 0;
    for (int i = 0; i < d; ++i) {
      double b = 0.0;
      for (int j = 0; j <= i; ++j) {
        const double aij = t.inv_chol[static_cast<size_t>(i * GaussianMixture::kMaxDims + j)];
        ct.a[a++] = aij;
        b += aij * (t.mean[static_cast<size_t>(j)] - c[j]);
      }
      ct.b[static_cast<size_t>(i)] = b;
    }
    ct.log_norm = t.log_norm;
    out.push_back(ct);
  }
  return out;
}

// Samples whose s_n (each in [1, K]) are multiplied, a lane's share each,
// before one log: K^run must stay far from overflow. Whole lanes.
Eigen::Index productRun(int k) {
  const double run =
      std::clamp(std::floor(600.0 / std::max(1.0, std::log2(static_cast<double>(k)))), 1.0,
                 static_cast<double>(kPassBlock));
  return std::max<Eigen::Index>(kLanes, static_cast<Eigen::Index>(run) / kLanes * kLanes);
}

template <int D>
struct Block {
  static constexpr int kMoments = 1 + D + D * (D + 1) / 2;

  const std::vector<CentredTerms>& comps;
  std::array<const double*, D> y;  // the block's first sample in each centred row
  Eigen::Index valid;              // samples in the block
  Eigen::Index count;              // rounded up to whole lanes
  double* terms;                   // K x kPassBlock
  double* max;                     // kPassBlock: the column maxima
  double* inv;                     // kPassBlock: 1 / s_n, 0 in the padding

  // l_kn for every component, one pass each over the block.
  void logTerms() const {
    for (size_t k = 0; k < comps.size(); ++k) {
      const CentredTerms& c = comps[k];
      double* t = terms + static_cast<Eigen::Index>(k) * kPassBlock;
      for (Eigen::Index i = 0; i < count; i += kLanes) {
        const Lanes y0 = load(y[0] + i);
        const Lanes u0 = splat(c.a[0]) * y0 - splat(c.b[0]);
        Lanes q = u0 * u0;
        if constexpr (D >= 2) {
          const Lanes y1 = load(y[1] + i);
          const Lanes u1 = splat(c.a[1]) * y0 + splat(c.a[2]) * y1 - splat(c.b[1]);
          q += u1 * u1;
          if constexpr (D >= 3) {
            const Lanes y2 = load(y[2] + i);
            const Lanes u2 =
                splat(c.a[3]) * y0 + splat(c.a[4]) * y1 + splat(c.a[5]) * y2 - splat(c.b[2]);
            q += u2 * u2;
          }
        }
        store(t + i, splat(c.log_norm) - splat(0.5) * q);
      }
    }
  }

  // e_kn = exp(l_kn - m_n) in place and returns Σ_n log p(x_n) of the valid
  // samples; leaves 1 / s_n in `inv` (0 in the padding).
  double normalise(Eigen::Index run) const {
    const auto k = static_cast<Eigen::Index>(comps.size());
    for (Eigen::Index i = 0; i < count; i += kLanes) {
      Lanes m = load(terms + i);
      for (Eigen::Index c = 1; c < k; ++c)
        m = simd::max(m, load(terms + c * kPassBlock + i));
      Lanes s = splat(0.0);
      for (Eigen::Index c = 0; c < k; ++c) {
        double* t = terms + c * kPassBlock + i;
        const Lanes e = simd::expNonPositive(load(t) - m);
        store(t, e);
        s += e;
      }
      store(max + i, m);
      store(inv + i, s);  // s_n for now
    }
    // The padding (less than one set of lanes) counts for nothing: s = 1 and
    // m = 0 in the sums, and 1 / s = 0 in the responsibilities.
    for (Eigen::Index i = valid; i < count; ++i) {
      max[i] = 0.0;
      inv[i] = 1.0;
    }
    // Σ m_n + Σ log s_n, the logs as logs of each lane's product over `run`.
    Lanes sum_max = splat(0.0);
    double ll = 0.0;
    for (Eigen::Index start = 0; start < count; start += run) {
      const Eigen::Index end = std::min(count, start + run);
      Lanes product = splat(1.0);
      for (Eigen::Index i = start; i < end; i += kLanes) {
        sum_max += load(max + i);
        product *= load(inv + i);
      }
      ll += std::log(product[0]) + std::log(product[1]);
    }
    ll += simd::sum(sum_max);
    for (Eigen::Index i = 0; i < count; i += kLanes)
      store(inv + i, splat(1.0) / load(inv + i));
    for (Eigen::Index i = valid; i < count; ++i)
      inv[i] = 0.0;
    return ll;
  }

  // Adds each component's responsibility-weighted sums of 1, y and y yᵀ to
  // its column of `sums`.
  void accumulate(Eigen::MatrixXd& sums) const {
    for (size_t k = 0; k < comps.size(); ++k) {
      const double* e = terms + static_cast<Eigen::Index>(k) * kPassBlock;
      std::array<Lanes, kMoments> acc;
      acc.fill(splat(0.0));
      for (Eigen::Index i = 0; i < count; i += kLanes) {
        const Lanes r = load(e + i) * load(inv + i);
        std::array<Lanes, D> yi;
        std::array<Lanes, D> ry;
        for (int a = 0; a < D; ++a) {
          yi[static_cast<size_t>(a)] = load(y[static_cast<size_t>(a)] + i);
          ry[static_cast<size_t>(a)] = r * yi[static_cast<size_t>(a)];
        }
        acc[0] += r;
        size_t m = 1 + D;
        for (size_t a = 0; a < D; ++a) {
          acc[1 + a] += ry[a];
          for (size_t b = a; b < D; ++b)
            acc[m++] += ry[a] * yi[b];
        }
      }
      const auto col = static_cast<Eigen::Index>(k);
      for (int m = 0; m < kMoments; ++m)
        sums(m, col) += simd::sum(acc[static_cast<size_t>(m)]);
    }
  }
};

template <int D>
double eStepBlocks(const std::vector<CentredTerms>& comps, const SampleMatrix& y, Eigen::Index n,
                   std::vector<double>& terms, Eigen::MatrixXd& sums) {
  alignas(32) std::array<double, kPassBlock> max;
  alignas(32) std::array<double, kPassBlock> inv;
  const Eigen::Index run = productRun(static_cast<int>(comps.size()));
  double ll = 0.0;
  for (Eigen::Index start = 0; start < n; start += kPassBlock) {
    Block<D> block{comps,      {},        std::min(kPassBlock, n - start), 0, terms.data(),
                   max.data(), inv.data()};
    block.count = roundUpToLanes(block.valid);
    for (int i = 0; i < D; ++i)
      block.y[static_cast<size_t>(i)] = y.row(i).data() + start;
    block.logTerms();
    ll += block.normalise(run);
    block.accumulate(sums);
  }
  return ll;
}

}  // namespace

EmPass::EmPass(const SampleMatrix& samples, const Eigen::VectorXd& centre)
    : samples_(samples.cols()),
      centre_(centre),
      centred_(SampleMatrix::Zero(samples.rows(), roundUpToLanes(samples.cols()))) {
  for (Eigen::Index i = 0; i < samples.rows(); ++i)
    centred_.row(i).head(samples_) = samples.row(i).array() - centre[i];
}

double EmPass::eStep(const GaussianMixture& model, Eigen::MatrixXd& sums) {
  const std::vector<CentredTerms> comps = centredTerms(model, centre_);
  sums.setZero(momentRows(dims()), model.components());
  terms_.resize(comps.size() * static_cast<size_t>(kPassBlock));
  switch (dims()) {
    case 1:
      return eStepBlocks<1>(comps, centred_, samples_, terms_, sums);
    case 2:
      return eStepBlocks<2>(comps, centred_, samples_, terms_, sums);
    default:
      return eStepBlocks<3>(comps, centred_, samples_, terms_, sums);
  }
}

Eigen::MatrixXd EmPass::hardSums(const std::vector<int>& labels, int k) const {
  const Eigen::Index d = dims();
  Eigen::MatrixXd sums = Eigen::MatrixXd::Zero(momentRows(d), k);
  for (Eigen::Index n = 0; n < samples_; ++n) {
    const Eigen::Index c = labels[static_cast<size_t>(n)];
    sums(0, c) += 1.0;
    Eigen::Index m = 1 + d;
    for (Eigen::Index a = 0; a < d; ++a) {
      const double ya = centred_(a, n);
      sums(1 + a, c) += ya;
      for (Eigen::Index b = a; b < d; ++b)
        sums(m++, c) += ya * centred_(b, n);
    }
  }
  return sums;
}

}  // namespace autochroma::freespace
