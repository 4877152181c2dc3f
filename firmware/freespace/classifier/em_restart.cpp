#include "freespace/classifier/em_restart.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "freespace/classifier/em_extrapolation.hpp"

namespace autochroma::freespace {

EmRun::EmRun(EmPass& pass, const SampleMoments& all, const EmOptions& options)
    : pass_(pass), all_(all), options_(options) {}

base::Expected<EmRun::Evaluated> EmRun::evaluate(MixtureParameters params) {
  auto model = GaussianMixture::fromParameters(params.weights, params.means, params.covariances);
  if (!model)
    return base::Error{"EM: iteration " + std::to_string(e_steps_) + ": " + model.error()};
  const double ll = pass_.eStep(model.value(), sums_) / static_cast<double>(pass_.samples());
  ++e_steps_;
  if (!std::isfinite(ll)) {
    return base::Error{"EM: the log-likelihood is not finite at iteration " +
                       std::to_string(e_steps_ - 1)};
  }
  MixtureParameters next = mStep(sums_, pass_.samples(), options_.covariance_floor, all_);
  return Evaluated{std::move(params), std::move(model).value(), ll, std::move(next)};
}

base::Status EmRun::begin(MixtureParameters start) {
  auto first = evaluate(std::move(start));
  if (!first) return base::Error{first.error()};
  at_ = std::move(first).value();
  done_ = e_steps_ >= options_.max_iterations;
  return base::Ok{};
}

base::Status EmRun::advance(int limit) {
  while (!done_ && e_steps_ < limit) {
    auto stepped = evaluate(at_->next);
    if (!stepped) return base::Error{stepped.error()};
    Evaluated b = std::move(stepped).value();
    // EM never lowers the likelihood (the floor aside), so a gain below the
    // tolerance, or a loss, means the fit has converged.
    converged_ = b.ll - at_->ll < options_.tolerance;
    if ((converged_ && options_.stop_when_converged) || e_steps_ >= options_.max_iterations) {
      at_ = std::move(b);
      done_ = true;
      break;
    }
    std::optional<Evaluated> jumped;
    if (options_.accelerate) jumped = jump(*at_, b);
    at_ = jumped ? std::move(jumped) : std::move(b);
  }
  return base::Ok{};
}

// The squared extrapolation from a, b = F(a) and F(b) (em_extrapolation.hpp),
// evaluated if the E-steps left leave one for a plain step after it, and
// kept if it is at least as likely as b. A rejected jump costs one E-step.
std::optional<EmRun::Evaluated> EmRun::jump(const Evaluated& a, const Evaluated& b) {
  if (e_steps_ + 2 > options_.max_iterations) return std::nullopt;
  const Eigen::VectorXd t0 = toUnconstrained(a.params);
  const Eigen::VectorXd t1 = toUnconstrained(b.params);
  const Eigen::VectorXd t2 = toUnconstrained(b.next);
  if (t0.size() == 0 || t1.size() == 0 || t2.size() == 0) return std::nullopt;
  const Extrapolation line = extrapolation(t0, t1, t2);
  // SQUAREM's step control: a step is at most step_max_ (in units of the
  // plain step, 1), which grows while the longest steps succeed and shrinks
  // when one fails.
  const double step = std::min(-line.alpha, step_max_);
  if (!(step > 1.0)) return std::nullopt;
  auto c =
      evaluate(fromUnconstrained(line.at(-step), a.params.weights.size(), a.params.means.rows()));
  if (c && c.value().ll >= b.ll) {
    if (step == step_max_) step_max_ *= kStepGrowth;
    return std::move(c).value();
  }
  step_max_ = std::max(kFirstStepMax, step_max_ / kStepGrowth);
  return std::nullopt;
}

EmFit EmRun::result(int restart) const {
  return EmFit{at_->model, at_->ll, e_steps_, converged_, restart};
}

}  // namespace autochroma::freespace
