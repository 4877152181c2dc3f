// Fitting a Gaussian mixture by EM (seed 001 section 2.2.2: "a number of
// Gaussians is initiated by a K-Mean algorithm ... then an EM algorithm
// optimizes the likelihood ... until convergence of the likelihood").
//
// - Start: k-means++ and Lloyd (kmeans_init.hpp); the hard labels give the
//   first weights, means and covariances.
// - Each iteration is one pass over the samples (em_pass.hpp): the E-step,
//   every component's log-density through its inverse Cholesky factor and
//   the responsibilities by a log-sum-exp, fused with the responsibility-
//   weighted sums of 1, y and y yᵀ (y the samples centred on their mean) that
//   the M-step (em_mstep.hpp) turns into weights, means and full covariances.
// - Covariance floor: `covariance_floor` is added to every covariance's
//   diagonal after each M-step. Identical pixels (a flat synthetic floor, a
//   saturated patch) would otherwise give a singular covariance and an infinite
//   likelihood. 1e-6 in feature units squared (features are in [0, 1]) is a
//   standard deviation of 0.001, a quarter of one 8-bit step, and about the
//   variance of 8-bit quantisation itself, (1/255)^2 / 12: a pixel value stands
//   for its whole step, so a model of one flat colour still accepts the
//   neighbouring values that camera noise gives it. On real data it costs
//   little: the likelihood falls quadratically in the floor, about 5e-6 nats a
//   sample on bench/freespace_bench.cpp's floor colours.
// - Convergence: stop when one EM step gains less than `tolerance` nats of
//   mean log-likelihood per sample, or after `max_iterations` E-steps. Per
//   sample, so the tolerance does not depend on how many pixels were collected.
// - Acceleration: where components overlap, plain EM crawls for hundreds of
//   steps, each gaining a little less than the last. `accelerate` extrapolates
//   along that sequence (SQUAREM, em_extrapolation.hpp) and keeps a jump only
//   if it is at least as likely as the plain step, so the likelihood still
//   never falls. On bench/freespace_bench.cpp's floor at K = 6 it reaches a
//   higher likelihood in about a fifth of the E-steps. The fit still ends on a
//   plain step: the returned mixture is an M-step's, floored.
// - Restarts: EM finds a local optimum (the paper blames k-means starts for
//   its coloured-maze results). `restarts` seedings from one random stream;
//   the fit with the highest final log-likelihood wins (the first on ties).
//   K = 1 has a single optimum, the sample mean and covariance, so it runs once.
// - A component whose responsibilities all vanish is parked (em_mstep.hpp).
#pragma once

#include <cstdint>

#include "base/expected.hpp"
#include "freespace/classifier/gaussian_mixture.hpp"

namespace autochroma::freespace {

struct EmOptions {
  int components = 1;
  int restarts = 3;
  int max_iterations = 200;
  double tolerance = 1e-7;         // nats per sample
  double covariance_floor = 1e-6;  // feature units squared, added to the diagonal
  int kmeans_iterations = 10;      // Lloyd iterations after seeding
  uint64_t seed = 1;
  // false: every restart runs exactly max_iterations E-steps, whatever the
  // gain: a fixed time budget, or a comparison at the same iteration count.
  bool stop_when_converged = true;
  // Squared extrapolation of EM steps (em_extrapolation.hpp).
  bool accelerate = false;
  // Restarts run this many E-steps each; only the most likely goes on to
  // convergence. 0: every restart runs to convergence.
  int screen_iterations = 0;
};

struct EmFit {
  GaussianMixture mixture;
  double mean_log_likelihood = 0.0;  // of `mixture` on the samples, nats per sample
  int iterations = 0;                // E-steps of the winning restart
  bool converged = false;            // its last gain was below the tolerance
  int restart = 0;                   // which restart won
  int total_iterations = 0;          // E-steps of every restart together
};

// `samples`: d x N (gaussian_mixture.hpp), d in 1..3. Errors name the field:
// samples (no samples, bad dimensions, non-finite values), components (< 1 or
// more than N), restarts, max_iterations, tolerance, covariance_floor (must be
// positive: it is what keeps identical pixels finite).
base::Expected<EmFit> fitGaussianMixture(const SampleMatrix& samples, const EmOptions& options);

}  // namespace autochroma::freespace
