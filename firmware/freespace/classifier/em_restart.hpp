// One run of EM from one start (em_fit.hpp): plain EM steps, each one pass
// over the samples (em_pass.hpp) and an M-step (em_mstep.hpp), with squared
// extrapolation between them when asked (em_extrapolation.hpp). A run can be
// advanced a few E-steps at a time, so that fitGaussianMixture can screen its
// restarts and carry on with the most likely.
#pragma once

#include <optional>

#include "base/expected.hpp"
#include "freespace/classifier/em_fit.hpp"
#include "freespace/classifier/em_mstep.hpp"
#include "freespace/classifier/em_pass.hpp"

namespace autochroma::freespace {

class EmRun {
 public:
  // `pass`, `all` and `options` must outlive the run.
  EmRun(EmPass& pass, const SampleMoments& all, const EmOptions& options);

  // The first E-step, of `start` (the M-step after k-means).
  base::Status begin(MixtureParameters start);

  // Steps until the run is done or has spent `limit` E-steps (it may spend
  // one more, to finish a jump with its plain step).
  base::Status advance(int limit);

  // Converged (when stopping on convergence) or out of E-steps.
  bool done() const { return done_; }
  int eSteps() const { return e_steps_; }
  // The mean log-likelihood of the point the run is at.
  double meanLogLikelihood() const { return at_->ll; }

  // Once done: the last plain EM point, an M-step's output whose likelihood
  // was evaluated.
  EmFit result(int restart) const;

 private:
  // One E-step of `params` and the M-step after it.
  struct Evaluated {
    MixtureParameters params;  // θ
    GaussianMixture model;     // built from θ
    double ll = 0.0;           // its mean log-likelihood
    MixtureParameters next;    // F(θ)
  };

  base::Expected<Evaluated> evaluate(MixtureParameters params);
  std::optional<Evaluated> jump(const Evaluated& a, const Evaluated& b);

  // SQUAREM's defaults (its step.max0 and mstep) would start at 1, a plain
  // step; 4 lets the first jumps count.
  static constexpr double kFirstStepMax = 4.0;
  static constexpr double kStepGrowth = 4.0;

  EmPass& pass_;
  const SampleMoments& all_;
  const EmOptions& options_;
  Eigen::MatrixXd sums_;
  std::optional<Evaluated> at_;  // the last point evaluated and kept
  int e_steps_ = 0;
  bool converged_ = false;
  bool done_ = false;
  double step_max_ = kFirstStepMax;
};

}  // namespace autochroma::freespace
