#include "freespace/classifier/em_fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "base/random.hpp"
#include "freespace/classifier/em_mstep.hpp"
#include "freespace/classifier/em_pass.hpp"
#include "freespace/classifier/em_restart.hpp"
#include "freespace/classifier/kmeans_init.hpp"

namespace autochroma::freespace {
namespace {

base::Status validate(const SampleMatrix& samples, const EmOptions& o) {
  if (samples.cols() == 0) return base::Error{"samples: no samples to fit"};
  if (samples.rows() < 1 || samples.rows() > GaussianMixture::kMaxDims) {
    return base::Error{"samples: " + std::to_string(samples.rows()) +
                       " rows (dimensions), must be 1..3"};
  }
  // Widened first: Eigen::Index is 32 bits on 32-bit ARM.
  if (static_cast<uint64_t>(samples.cols()) > std::numeric_limits<uint32_t>::max()) {
    return base::Error{"samples: more than 2^32 - 1 samples"};
  }
  if (!samples.allFinite()) return base::Error{"samples: not all finite"};
  if (o.components < 1) {
    return base::Error{"components: " + std::to_string(o.components) + ", must be at least 1"};
  }
  if (o.components > samples.cols()) {
    return base::Error{"components: " + std::to_string(o.components) + " exceeds the " +
                       std::to_string(samples.cols()) + " samples"};
  }
  if (o.restarts < 1) return base::Error{"restarts: must be at least 1"};
  if (o.max_iterations < 1) return base::Error{"max_iterations: must be at least 1"};
  if (o.kmeans_iterations < 0) return base::Error{"kmeans_iterations: must not be negative"};
  if (o.screen_iterations < 0) return base::Error{"screen_iterations: must not be negative"};
  if (!(o.tolerance >= 0.0) || !std::isfinite(o.tolerance)) {
    return base::Error{"tolerance: must be a finite number >= 0"};
  }
  if (!(o.covariance_floor > 0.0) || !std::isfinite(o.covariance_floor)) {
    return base::Error{"covariance_floor: must be a finite number > 0"};
  }
  return base::Ok{};
}

}  // namespace

base::Expected<EmFit> fitGaussianMixture(const SampleMatrix& samples, const EmOptions& options) {
  if (auto ok = validate(samples, options); !ok) return base::Error{ok.error()};
  const Eigen::Index n = samples.cols();
  const int k = options.components;

  const SampleMoments all = sampleMoments(samples);
  EmPass pass(samples, all.mean);

  base::Random rng(options.seed);
  const int restarts = k == 1 ? 1 : options.restarts;
  // Screening: every restart runs `screen_iterations` E-steps, then only the
  // most likely goes on (all of them when 0).
  const int screen = options.screen_iterations > 0 && restarts > 1
                         ? std::min(options.screen_iterations, options.max_iterations)
                         : options.max_iterations;
  std::vector<EmRun> runs;
  runs.reserve(static_cast<size_t>(restarts));
  for (int restart = 0; restart < restarts; ++restart) {
    // K = 1 needs no clustering: every sample is in the one cluster.
    const std::vector<int> labels =
        k == 1 ? std::vector<int>(static_cast<size_t>(n), 0)
               : kmeansPlusPlus(samples, k, options.kmeans_iterations, rng).labels;
    EmRun& run = runs.emplace_back(pass, all, options);
    if (auto ok = run.begin(mStep(pass.hardSums(labels, k), n, options.covariance_floor, all));
        !ok) {
      return base::Error{ok.error()};
    }
    if (auto ok = run.advance(screen); !ok) return base::Error{ok.error()};
  }
  // The most likely, the first on ties.
  size_t best = 0;
  for (size_t r = 1; r < runs.size(); ++r) {
    if (runs[r].meanLogLikelihood() > runs[best].meanLogLikelihood()) best = r;
  }
  if (auto ok = runs[best].advance(options.max_iterations); !ok) return base::Error{ok.error()};
  EmFit fit = runs[best].result(static_cast<int>(best));
  for (const EmRun& run : runs)
    fit.total_iterations += run.eSteps();
  return fit;
}

}  // namespace autochroma::freespace
